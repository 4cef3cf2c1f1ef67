// The workloads of the native-operator benchmark (bench_native.cpp) and of its complexity gate
// (tests/test_complexity.cpp): rounds of two catalog composites that give the surface back up to
// a renaming, as minimal-operator programs the reference policies replay, and the darts of the
// first round for the libraries' own functions (Adapter::native_round).
//   split_collapse     on the two-sided s-gon: split_edge, then collapse_edge of the new vertex
//                      (large faces: every operator touches two faces of s darts)
//   split_vertex_join  at the apex of the bipyramid over a k-gon: split_vertex (half of its k
//                      darts to a new vertex), then collapse_edge of the new vertex back
//   flip_flip          at that apex: flip_edge of an edge there, then of the flipped edge
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "topofuzz/composite/composite.hpp"

namespace topofuzz::bench {

/// The bipyramid over a k-gon: equator vertices 0…k-1, apexes k (north) and k+1 (south), 2k
/// triangles; each apex has valence k, each equator vertex valence 4.
inline RotationSystem bipyramid(Index k) {
  std::vector<std::vector<Index>> faces;
  for (Index i = 0; i < k; ++i) {
    const Index j = (i + 1) % k;
    faces.push_back({i, j, k});
    faces.push_back({j, i, k + 1});
  }
  return from_target(rotations_from_polygons(k + 2, faces));
}

struct NativeWorkload {
  RotationSystem mesh;
  Dart a, b;                   ///< the darts of the first round (Adapter::native_round)
  std::vector<Script> rounds;  ///< per round, the two composites' programs, in order
};

inline constexpr const char* kNativeWorkloads[] = {"split_collapse", "split_vertex_join",
                                                   "flip_flip"};

/// `rounds` rounds of `workload` at size `size` (s or k), computed on the implicit kernel with
/// the catalog's expand(), so every policy replays the same operators.
inline NativeWorkload native_workload(const std::string& workload, Index size, std::size_t rounds) {
  NativeWorkload w;
  const bool polygon = workload == "split_collapse";
  if (!polygon && workload != "split_vertex_join" && workload != "flip_flip")
    throw std::invalid_argument("no native workload " + workload);
  w.mesh = polygon ? two_sided_polygon(size) : bipyramid(size);
  ImplicitMesh m{RotationSystem(w.mesh)};
  const RotationSystem& rs = m.rotations();
  const VertexId anchor{polygon ? 0 : size};  // vertex 0, or the north apex
  auto run = [&](CompositeKind kind, Operand x, Operand y, Script& into) {
    const Script program = expand(rs, CompositeOp{kind, {x, y, Operand{}}});
    for (const Op& o : program) {
      apply_op(m, o);
      into.push_back(o);
    }
  };
  for (std::size_t r = 0; r < rounds; ++r) {
    Script s;
    const Dart x = rs.first_dart(anchor);
    if (workload == "split_collapse") {
      if (r == 0) w.a = x;
      run(CompositeKind::split_edge, Operand::edge(x.edge()), Operand{}, s);
      const VertexId made{rs.vertex_id_bound() - 1};
      run(CompositeKind::collapse_edge, Operand::dart(rs.first_dart(made).rev()), Operand{}, s);
    } else if (workload == "split_vertex_join") {
      std::vector<Dart> out;
      rs.for_each_dart_at(anchor, [&](Dart y) { out.push_back(y); });
      const Dart d1 = out.front().rev(), d2 = out[out.size() / 2].rev();
      if (r == 0) w.a = d1, w.b = d2;
      run(CompositeKind::split_vertex, Operand::dart(d1), Operand::dart(d2), s);
      const VertexId made{rs.vertex_id_bound() - 1};
      Dart back;  // from the anchor to the new vertex: collapse_edge removes its target
      rs.for_each_dart_at(made, [&](Dart y) {
        if (rs.target(y) == anchor) back = y.rev();
      });
      run(CompositeKind::collapse_edge, Operand::dart(back), Operand{}, s);
    } else {
      if (r == 0) w.a = x;
      run(CompositeKind::flip_edge, Operand::edge(x.edge()), Operand{}, s);
      run(CompositeKind::flip_edge, Operand::edge(EdgeId{rs.edge_id_bound() - 1}), Operand{}, s);
    }
    w.rounds.push_back(std::move(s));
  }
  return w;
}

}  // namespace topofuzz::bench
