// A seeded random generator of operators for the current state of a mesh: corners drawn from
// isolated vertices and every dart gap, with same-gap pairs and same-face pairs on purpose,
// and occasionally an invalid call. A plain seeded PRNG: used by the random-sequence tests
// and `topofuzz demo`; the coverage-guided engines come with the fuzzing issue.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "topofuzz/kernel/kernel.hpp"

namespace topofuzz::gen {

struct RandomOpsLimits {
  Index max_vertices = 10;
  Index max_edges = 24;
};

class RandomOps {
 public:
  explicit RandomOps(std::uint64_t seed, RandomOpsLimits limits = {}) : rng_(seed), limits_(limits) {}

  /// The next operator for `rs`. Sets `*invalid` when it is meant to be rejected.
  Op next(const RotationSystem& rs, bool* invalid) {
    *invalid = false;
    const int roll = pick(100);
    if (roll < 4) {
      *invalid = true;
      return invalid_op(rs);
    }
    if (roll < 14 && rs.vertex_count() < limits_.max_vertices) return Op::create_vertex();
    if (roll < 20) {
      if (auto v = random_vertex(rs, /*isolated_only=*/true); v.valid()) return Op::delete_vertex(v);
    }
    if (rs.vertex_count() == 0) return Op::create_vertex();
    if (roll < 62 && rs.edge_count() < limits_.max_edges) return random_insert(rs);
    if (rs.edge_count() > 0) return Op::delete_edge(random_edge(rs));
    return Op::create_vertex();
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  VertexId random_vertex(const RotationSystem& rs, bool isolated_only) {
    std::vector<VertexId> vs;
    for (Index i = 0; i < rs.vertex_id_bound(); ++i)
      if (rs.has_vertex(VertexId{i}) && (!isolated_only || rs.is_isolated(VertexId{i})))
        vs.push_back(VertexId{i});
    return vs.empty() ? VertexId{} : vs[static_cast<std::size_t>(pick(static_cast<int>(vs.size())))];
  }

  EdgeId random_edge(const RotationSystem& rs) {
    std::vector<EdgeId> es;
    for (Index i = 0; i < rs.edge_id_bound(); ++i)
      if (rs.has_edge(EdgeId{i})) es.push_back(EdgeId{i});
    return es[static_cast<std::size_t>(pick(static_cast<int>(es.size())))];
  }

  Corner random_corner(const RotationSystem& rs) {
    const VertexId v = random_vertex(rs, false);
    if (rs.is_isolated(v)) return Corner::at_vertex(v);
    Dart d = rs.first_dart(v);
    for (int k = pick(static_cast<int>(rs.valence(v))); k > 0; --k) d = rs.next(d);
    return Corner::after(d);
  }

  /// A corner on the same face as `c`, some steps along its boundary.
  Corner corner_on_same_face(const RotationSystem& rs, Corner c) {
    if (c.is_vertex()) return c;
    Dart x = rs.next(c.dart());  // on c's face
    for (int k = pick(8); k > 0; --k) x = rs.phi(x);
    return Corner::after(rs.prev(x));  // the corner before x lies on x's face
  }

  Op random_insert(const RotationSystem& rs) {
    const Corner c1 = random_corner(rs);
    const int how = pick(4);
    if (how == 0) return Op::insert_edge(c1, c1);
    if (how == 1) return Op::insert_edge(c1, corner_on_same_face(rs, c1));
    return Op::insert_edge(c1, random_corner(rs));
  }

  Op invalid_op(const RotationSystem& rs) {
    switch (pick(5)) {
      case 0: {
        for (Index i = 0; i < rs.vertex_id_bound(); ++i)
          if (rs.has_vertex(VertexId{i}) && !rs.is_isolated(VertexId{i}))
            return Op::delete_vertex(VertexId{i});
        return Op::delete_vertex(VertexId{rs.vertex_id_bound() + 3});
      }
      case 1: return Op::delete_edge(EdgeId{rs.edge_id_bound() + static_cast<Index>(pick(3))});
      case 2: {
        for (Index i = 0; i < rs.vertex_id_bound(); ++i)
          if (rs.has_vertex(VertexId{i}) && !rs.is_isolated(VertexId{i}))
            return Op::insert_edge(Corner::at_vertex(VertexId{i}), Corner::at_vertex(VertexId{i}));
        return Op::insert_edge(Corner::at_vertex(VertexId{kNoIndex}), Corner::at_vertex(VertexId{0}));
      }
      case 3:
        for (Index i = 0; i < rs.edge_id_bound(); ++i)
          if (!rs.has_edge(EdgeId{i})) return Op::delete_edge(EdgeId{i});
        return Op::delete_vertex(VertexId{kNoIndex});
      default:
        return Op::insert_edge(Corner::after(Dart::minus(EdgeId{rs.edge_id_bound()})),
                               Corner::at_vertex(VertexId{0}));
    }
  }

  std::mt19937_64 rng_;
  RandomOpsLimits limits_;
};

}  // namespace topofuzz::gen
