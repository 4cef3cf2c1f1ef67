// Canonical form of a rotation system up to orientation-preserving isomorphism: a code that
// does not depend on how vertices, edges and darts are numbered, the size of each component's
// automorphism group, an isomorphism test and a stable digest (docs/exhaust.md).
//
// A connected component is coded from a root dart by a breadth-first relabelling that follows
// next (the rotation) and rev; the code lists, for each dart in label order, the labels of its
// next and its rev, and its hole flag. Two roots give the same code exactly when an
// automorphism (a bijection of darts commuting with next and rev) carries one to the other, so
// the least code over the roots is canonical and the number of roots reaching it is the size
// of the automorphism group (which acts freely on the darts of a connected map). The mirror
// image (next reversed) is a different map unless the map is reflexible.
//
// Cost: all roots of a component, O(m^2) for m darts (with early abandon of a code that is
// already larger), when m <= kAllRootsUpTo; above that, roots are first narrowed to one class
// of an isomorphism-invariant colour refinement (valence, face degree, hole flag, refined
// through next and rev until stable), O(m log m) per round, which leaves a few roots on an
// irregular mesh and every dart of a dart-transitive one (a regular torus: O(m^2) again).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "topofuzz/kernel/holes.hpp"
#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz {

/// One connected component: its code and its automorphism count. A point-sphere has the code
/// {0} and one automorphism.
struct ComponentForm {
  std::vector<std::uint32_t> code;  ///< dart count m, then (next, rev, hole) per dart
  std::uint64_t automorphisms = 1;
  [[nodiscard]] std::uint32_t darts() const { return code.empty() ? 0 : code.front(); }
  auto operator<=>(const ComponentForm&) const = default;
};

/// The canonical form of a whole rotation system: its components' forms, sorted.
struct CanonicalForm {
  std::vector<ComponentForm> components;
  /// 32 hex digits of a 128-bit hash of the sorted codes (automorphism counts left out: they
  /// follow from the codes). Stable across runs, platforms and versions of topofuzz; not a
  /// cryptographic hash.
  [[nodiscard]] std::string digest() const;
  bool operator==(const CanonicalForm&) const = default;
};

/// Components with at most this many darts try every root.
inline constexpr std::size_t kAllRootsUpTo = 256;

/// The canonical form of `rs`; hole flags are part of the code (a surface with a hole is not
/// isomorphic to the closed one). `roots_tried`, when given, receives the number of roots coded.
CanonicalForm canonical_form(const RotationSystem& rs, const HoleFlags& holes = HoleFlags{},
                             std::uint64_t* roots_tried = nullptr);

/// The form of the component containing `root`'s darts only (a live dart): what the
/// enumeration of connected maps keys on.
ComponentForm canonical_component(const RotationSystem& rs, Dart root,
                                  const HoleFlags& holes = HoleFlags{});

/// Whether `a` and `b` are the same up to an orientation-preserving relabelling (hole flags
/// included).
bool isomorphic(const RotationSystem& a, const RotationSystem& b,
                const HoleFlags& holes_a = HoleFlags{}, const HoleFlags& holes_b = HoleFlags{});

}  // namespace topofuzz
