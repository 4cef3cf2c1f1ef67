// Step guards for the kernel's walks (face boundaries, tree paths). A walk on a valid
// structure ends within dart_id_bound() steps; one that takes more never will (a corrupted
// rotation system or tree, or a mutant). In debug, sanitizer and mutation builds the guard
// aborts with a message naming the walk, so that a loop is a crash with a reason instead of
// a hang; in plain release builds it only bounds the walk, which stops silently and leaves
// the damage to the oracles.
#pragma once

#include <cstddef>
#include <cstdio>
#include <cstdlib>

#if !defined(NDEBUG) || defined(TOPOFUZZ_SANITIZE) || defined(TOPOFUZZ_MUTATION) || \
    defined(__SANITIZE_ADDRESS__)
#define TOPOFUZZ_WALK_GUARD 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define TOPOFUZZ_WALK_GUARD 1
#endif
#endif

namespace topofuzz::detail {

#ifdef TOPOFUZZ_WALK_GUARD
inline constexpr bool kWalkGuard = true;
#else
inline constexpr bool kWalkGuard = false;
#endif

/// A walk took more than `bound` steps: aborts naming it when the guard is active; otherwise
/// returns, and the caller stops the walk.
[[gnu::cold]] inline void walk_overrun(const char* walk, std::size_t bound) {
  if constexpr (kWalkGuard) {
    std::fprintf(stderr,
                 "topofuzz: kernel walk %s did not end within %zu steps (a corrupted rotation "
                 "system, tree or face record)\n",
                 walk, bound);
    std::abort();
  }
}

/// Counts the steps of one walk: step() is true for the first `bound` steps, then reports the
/// overrun (walk_overrun) and is false.
class WalkGuard {
 public:
  WalkGuard(const char* walk, std::size_t bound) noexcept
      : walk_(walk), bound_(bound), left_(bound) {}
  bool step() noexcept {
    if (left_ > 0) {
      --left_;
      return true;
    }
    walk_overrun(walk_, bound_);
    return false;
  }

 private:
  const char* walk_;
  std::size_t bound_, left_;
};

}  // namespace topofuzz::detail
