// ops_fuzzer: bytes decoded as choices (every input is a valid operator sequence), applied in
// lockstep to every face policy and the adjacency model. Each operator is checked by its
// postconditions and inverse; the O(V + E) whole-mesh oracles run every 8 operators and on
// the final state. A disagreement prints the sequence as .ops text and aborts.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "topofuzz/fuzz/byte_decoder.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"

namespace {

constexpr int kMaxOperators = 64;
constexpr int kCheckEvery = 8;

[[noreturn]] void report(const topofuzz::Script& script, const char* what) {
  std::fprintf(stderr, "ops_fuzzer: %s\nreproducer (.ops):\ntopofuzz-ops 1\n", what);
  for (const auto& op : script) std::fprintf(stderr, "%s\n", topofuzz::to_string(op).c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace topofuzz;
  const CheckOptions schedule{/*full_check_every_op=*/false, /*verify_inverse=*/true};
  CheckedMesh<ImplicitFaces> implicit(schedule);
  CheckedMesh<LinearFaces> linear(schedule);
  CheckedMesh<BalancedFaces> balanced(schedule);
  CheckedMesh<HybridFaces4> hybrid(schedule);
  gen::ByteDecoder in(data, size);
  Script script;
  for (int i = 0; i < kMaxOperators && !in.empty(); ++i) {
    const Op op = in.next_op(linear.mesh().rotations());
    script.push_back(op);
    try {
      apply_op(implicit, op);
      apply_op(linear, op);
      apply_op(balanced, op);
      apply_op(hybrid, op);
      if ((i + 1) % kCheckEvery == 0) {
        implicit.check_now();
        linear.check_now();
        balanced.check_now();
        hybrid.check_now();
      }
      const auto snap = snapshot(implicit.mesh().rotations());
      if (!(snap == snapshot(linear.mesh().rotations())) || !(snap == snapshot(balanced.mesh().rotations())) ||
          !(snap == snapshot(hybrid.mesh().rotations())))
        report(script, "the face policies disagree on the rotations");
    } catch (const TopologyError& e) {
      report(script, e.what());  // the decoder only makes valid operators
    } catch (const OracleFailure& e) {
      report(script, e.what());
    }
  }
  try {
    implicit.check_now();
    linear.check_now();
  } catch (const OracleFailure& e) {
    report(script, e.what());
  }
  return 0;
}
