// ops_fuzzer: bytes decoded as statements (every input is a valid sequence), applied in
// lockstep to every face policy and the adjacency model. A statement is a minimal operator
// (gen::ByteDecoder) or, one in eight, a composite statement of the catalog
// (docs/composites.md) drawn with composite/draw.hpp and run as its program, each face policy
// carrying its own hole flags. Each operator is checked by its postconditions and inverse, a
// composite also by its own postcondition; the O(V + E) whole-mesh oracles run every 8
// statements and on the final state. A disagreement prints the sequence as .ops text and
// aborts.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "topofuzz/composite/draw.hpp"
#include "topofuzz/fuzz/byte_decoder.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/composite_check.hpp"

namespace {

constexpr int kMaxStatements = 64;
constexpr int kCheckEvery = 8;
constexpr topofuzz::Index kMaxVertices = 16, kMaxEdges = 48;

[[noreturn]] void report(const std::vector<std::string>& lines, bool composites, const char* what) {
  std::fprintf(stderr, "ops_fuzzer: %s\nreproducer (.ops):\ntopofuzz-ops %d\n", what,
               composites ? 2 : 1);
  for (const std::string& line : lines) std::fprintf(stderr, "%s\n", line.c_str());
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
  HoleFlags holes_i, holes_l, holes_b, holes_h;
  gen::ByteDecoder in(data, size);
  std::vector<std::string> lines;
  bool composites = false;
  for (int i = 0; i < kMaxStatements && !in.empty(); ++i) {
    const RotationSystem& rs = linear.mesh().rotations();
    std::optional<CompositeOp> composite;
    if (in.byte() % 8 == 7) {  // a composite statement, when one applies here
      const CompositeKind kind = composite_catalog()[in.byte() % kCompositeKinds].kind;
      std::mt19937_64 rng(in.word() | (std::uint64_t{in.word()} << 16));
      composite = draw_applicable(rng, rs, holes_l, kind, kMaxVertices, kMaxEdges);
    }
    const Op op = composite ? Op{} : in.next_op(rs, kMaxVertices, kMaxEdges);
    lines.push_back(composite ? to_string(*composite) : to_string(op));
    composites = composites || composite.has_value();
    try {
      auto run = [&](auto& mesh, HoleFlags& holes) {
        if (composite)
          (void)apply_composite(mesh, *composite, holes);
        else
          holes.apply(mesh, op);
      };
      run(implicit, holes_i);
      run(linear, holes_l);
      run(balanced, holes_b);
      run(hybrid, holes_h);
      if ((i + 1) % kCheckEvery == 0) {
        implicit.check_now();
        linear.check_now();
        balanced.check_now();
        hybrid.check_now();
      }
      const auto snap = snapshot(implicit.mesh().rotations());
      if (!(snap == snapshot(linear.mesh().rotations())) ||
          !(snap == snapshot(balanced.mesh().rotations())) ||
          !(snap == snapshot(hybrid.mesh().rotations())))
        report(lines, composites, "the face policies disagree on the rotations");
      if (holes_i.per_dart() != holes_l.per_dart() || holes_b.per_dart() != holes_l.per_dart() ||
          holes_h.per_dart() != holes_l.per_dart())
        report(lines, composites, "the face policies disagree on the hole flags");
    } catch (const TopologyError& e) {
      report(lines, composites, e.what());  // the decoder only makes valid statements
    } catch (const OracleFailure& e) {
      report(lines, composites, e.what());
    }
  }
  try {
    implicit.check_now();
    linear.check_now();
  } catch (const OracleFailure& e) {
    report(lines, composites, e.what());
  }
  return 0;
}
