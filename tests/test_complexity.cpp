// The complexity gate: the book's Theorems 6.2.1 and 6.3.1 on deterministic cost counters
// (darts and tree nodes a policy steps over), never on time. One chord (or handle) is
// inserted and deleted on a two-sided s-gon for s = 2^4 … 2^16, and the counters are fitted.
// The same for the native-operator benchmark's rounds (bench/native_rounds.hpp): program
// lengths and visits per composite operator on large faces and at high-valence vertices.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "fixtures.hpp"
#include "native_rounds.hpp"
#include "test_helpers.hpp"
#include "topofuzz/oracles/canonical.hpp"
#include "topofuzz/schemes/schemes.hpp"

namespace topofuzz {
namespace {

/// Visits per operator of one insert + delete pair, between corners chosen by `corners`.
template <class P, class Corners>
double visits(Index s, Corners corners) {
  Mesh<P> m{bench::two_sided_polygon(s)};
  const auto [c1, c2] = corners(m.rotations());
  m.reset_cost_counters_if_any();
  const InsertResult r = m.insert_edge(c1, c2);
  m.delete_edge(r.edge);
  if constexpr (requires { m.faces().counters(); }) {
    const CostCounters& c = m.faces().counters();
    return static_cast<double>(c.darts_visited + c.tree_nodes_visited) / 2.0;
  } else {
    return 0.0;
  }
}

/// Least-squares slope of log(y) against log(s): 1 for linear growth, 0 for flat.
double loglog_slope(const std::vector<double>& s, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < s.size(); ++i) mx += std::log(s[i]), my += std::log(y[i]);
  mx /= static_cast<double>(s.size());
  my /= static_cast<double>(s.size());
  double num = 0, den = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    num += (std::log(s[i]) - mx) * (std::log(y[i]) - my);
    den += (std::log(s[i]) - mx) * (std::log(s[i]) - mx);
  }
  return num / den;
}

/// Least-squares fit y = a + b log2(s); returns the largest relative residual.
double log_fit_residual(const std::vector<double>& s, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < s.size(); ++i) mx += std::log2(s[i]), my += y[i];
  mx /= static_cast<double>(s.size());
  my /= static_cast<double>(s.size());
  double num = 0, den = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    num += (std::log2(s[i]) - mx) * (y[i] - my);
    den += (std::log2(s[i]) - mx) * (std::log2(s[i]) - mx);
  }
  const double b = num / den, a = my - b * mx;
  double worst = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    worst = std::max(worst, std::abs(y[i] - (a + b * std::log2(s[i]))) / y[i]);
  return worst;
}

struct Sweep {
  std::vector<double> s, y;
};

template <class P, class Corners>
Sweep sweep(Corners corners, int from = 4, int to = 16) {
  Sweep w;
  for (int k = from; k <= to; ++k) {
    w.s.push_back(std::ldexp(1.0, k));
    w.y.push_back(visits<P>(Index{1} << k, corners));
  }
  return w;
}

const auto chord = [](const RotationSystem& rs) { return bench::chord_corners(rs); };
const auto handle = [](const RotationSystem& rs) { return bench::handle_corners(rs); };
/// A chord that cuts off 8 darts, whatever s is: min(s1, s2) stays 8.
const auto short_chord = [](const RotationSystem& rs) {
  const Dart x = Dart::plus(EdgeId{0});
  Dart y = x;
  for (int k = 0; k < 8; ++k) y = rs.phi(y);
  return std::pair{bench::corner_before(rs, x), bench::corner_before(rs, y)};
};

TEST(ComplexityGate, ImplicitPolicyWalksNoFace) {
  for (const Sweep& w : {sweep<ImplicitFaces>(chord), sweep<ImplicitFaces>(handle)})
    for (double y : w.y) EXPECT_EQ(y, 0.0);
}

TEST(ComplexityGate, LinearPolicyGrowsLikeMinOfTheSides) {
  const Sweep half = sweep<LinearFaces>(chord);  // min(s1, s2) = s/2 + 1
  const double slope = loglog_slope(half.s, half.y);
  EXPECT_GT(slope, 0.9);
  EXPECT_LT(slope, 1.1);
  const Sweep small = sweep<LinearFaces>(short_chord);  // min(s1, s2) = 9 for every s
  EXPECT_LT(std::abs(loglog_slope(small.s, small.y)), 0.05);
  for (double y : small.y) EXPECT_LE(y, 40.0);
  const Sweep merge = sweep<LinearFaces>(handle);  // relabels a whole s-gon
  EXPECT_GT(loglog_slope(merge.s, merge.y), 0.9);
}

TEST(ComplexityGate, BalancedPolicyGrowsLikeLogS) {
  for (const Sweep& w : {sweep<BalancedFaces>(chord), sweep<BalancedFaces>(handle)}) {
    const double slope = loglog_slope(w.s, w.y);
    EXPECT_LT(slope, 0.45) << "grows like a power of s, not like log s";
    EXPECT_GT(w.y.back(), w.y.front()) << "a tree operation must cost something";
    // y = a + b log2 s within 35% at every point (treap depths vary with the priorities)
    EXPECT_LT(log_fit_residual(w.s, w.y), 0.35);
    // from 2^10 to 2^16 a linear cost grows 64x; log s grows 1.6x
    EXPECT_LT(w.y.back() / w.y[6], 2.5);
  }
}

TEST(ComplexityGate, HybridPolicyIsLinearBelowItsThresholdAndLogarithmicAbove) {
  const Sweep below = sweep<HybridFaces>(chord, 2, 4);  // faces of at most 16 + 1 darts
  const Sweep linear = sweep<LinearFaces>(chord, 2, 4);
  EXPECT_EQ(below.y, linear.y);  // plain cycles: the very same work as LinearFaces
  const Sweep above = sweep<HybridFaces>(chord, 8, 16);
  EXPECT_LT(loglog_slope(above.s, above.y), 0.45);
}

/// Per composite operator of `rounds` rounds of a native workload at `size`, replayed on P
/// after a first round: {minimal operators, visits}.
template <class P>
std::pair<double, double> per_composite(const std::string& workload, Index size,
                                        std::size_t rounds = 4) {
  const bench::NativeWorkload w = bench::native_workload(workload, size, rounds);
  Mesh<P> m{RotationSystem(w.mesh)};
  for (const Op& o : w.rounds[0]) apply_op(m, o);
  m.reset_cost_counters_if_any();
  double ops = 0;
  for (std::size_t r = 1; r < rounds; ++r) {
    for (const Op& o : w.rounds[r]) apply_op(m, o);
    ops += static_cast<double>(w.rounds[r].size());
  }
  const double visits = bench::visits_of(m);
  const double composites = 2.0 * static_cast<double>(rounds - 1);
  return {ops / composites, visits / composites};
}

template <class P>
Sweep native_sweep(const std::string& workload, int from, int to, bool visits) {
  Sweep w;
  for (int k = from; k <= to; ++k) {
    w.s.push_back(std::ldexp(1.0, k));
    const auto [ops, v] = per_composite<P>(workload, Index{1} << k);
    w.y.push_back(visits ? v : ops);
  }
  return w;
}

// split_edge + collapse_edge on the two-sided s-gon: a program of constant length whose every
// face split or merge has a side of at most two darts (the new vertex's), so that a linear face
// policy, which relabels the smaller side, does constant work whatever s is; the implicit one
// none; the hybrid one its trees' log s above its threshold.
TEST(ComplexityGate, SplitAndCollapseOnLargeFacesCostNoWalkAroundTheFace) {
  const Sweep ops = native_sweep<ImplicitFaces>("split_collapse", 4, 12, false);
  for (double y : ops.y) EXPECT_EQ(y, ops.y.front());
  EXPECT_LE(ops.y.front(), 6.0);
  for (double y : native_sweep<ImplicitFaces>("split_collapse", 4, 12, true).y) EXPECT_EQ(y, 0.0);
  const Sweep linear = native_sweep<LinearFaces>("split_collapse", 4, 12, true);
  for (double y : linear.y) EXPECT_EQ(y, linear.y.front());
  EXPECT_LE(linear.y.front(), 16.0);
  const Sweep hybrid = native_sweep<HybridFaces>("split_collapse", 8, 12, true);
  EXPECT_LT(loglog_slope(hybrid.s, hybrid.y), 0.45);
  EXPECT_GT(hybrid.y.back(), linear.y.back());  // the trees cost, where a plain cycle does not
}

// split_vertex + collapse_edge at a vertex of valence k: the program moves half of the k darts
// and back (linear in k), each minimal operator on triangles and quadrilaterals (constant
// visits per operator); flip_edge at that vertex: two minimal operators whatever k is.
TEST(ComplexityGate, VertexSplitsGrowWithTheValenceFlipsDoNot) {
  const Sweep ops = native_sweep<LinearFaces>("split_vertex_join", 3, 9, false);
  const double slope = loglog_slope(ops.s, ops.y);
  EXPECT_GT(slope, 0.9);
  EXPECT_LT(slope, 1.1);
  const Sweep visits = native_sweep<LinearFaces>("split_vertex_join", 3, 9, true);
  for (std::size_t i = 0; i < visits.y.size(); ++i) EXPECT_LE(visits.y[i] / ops.y[i], 8.0);
  const Sweep flips = native_sweep<LinearFaces>("flip_flip", 3, 9, false);
  for (double y : flips.y) EXPECT_EQ(y, 2.0);
  const Sweep flip_visits = native_sweep<LinearFaces>("flip_flip", 3, 9, true);
  for (double y : flip_visits.y) EXPECT_EQ(y, flip_visits.y.front());
}

/// A mesh that counts the minimal operators run on it.
template <class P>
struct CountingMesh {
  Mesh<P> inner;
  std::uint64_t operators = 0;
  VertexId create_vertex() { return ++operators, inner.create_vertex(); }
  void delete_vertex(VertexId v) { ++operators, inner.delete_vertex(v); }
  InsertResult insert_edge(Corner a, Corner b) { return ++operators, inner.insert_edge(a, b); }
  DeleteResult delete_edge(EdgeId e) { return ++operators, inner.delete_edge(e); }
  [[nodiscard]] const Mesh<P>& mesh() const { return inner; }
};

// Every scheme is O(E): on quad and triangle tori from 10^2 to 10^5 faces (10^6 outside the
// sanitizers), the minimal operators of the implicit-policy program and the darts the linear
// policy steps over both grow linearly in the output's darts (log-log slope 1 +- 0.05, and no
// size more than 10% off the first size's cost per output dart).
TEST(ComplexityGate, EverySchemeCostsLinearInItsOutput) {
  std::vector<Index> sides{10, 32, 100, 316};
  if (!test_scale::kSanitized) sides.push_back(1000);
  for (const SchemeSpec& spec : scheme_catalog()) {
    std::vector<double> out, ops, visits;
    for (Index n : sides) {
      const RotationSystem t = bench::torus_direct(n, spec.triangles_only);
      CountingMesh<ImplicitFaces> implicit{ImplicitMesh(t)};
      apply_scheme(implicit, spec.kind);
      out.push_back(static_cast<double>(implicit.inner.rotations().dart_count()));
      ops.push_back(static_cast<double>(implicit.operators));
      if (n <= 316) {  // the linear policy's relabelling on the smaller sizes (its cost counters)
        LinearMesh linear(t);
        linear.reset_cost_counters();
        apply_scheme(linear, spec.kind);
        visits.push_back(bench::visits_of(linear));
      }
    }
    const double slope = loglog_slope(out, ops);
    EXPECT_NEAR(slope, 1.0, 0.05) << spec.name << ": operators against output darts";
    for (std::size_t i = 0; i < out.size(); ++i)
      EXPECT_NEAR(ops[i] / out[i], ops[0] / out[0], 0.1 * ops[0] / out[0])
          << spec.name << " n=" << sides[i];
    std::vector<double> small(out.begin(),
                              out.begin() + static_cast<std::ptrdiff_t>(visits.size()));
    EXPECT_NEAR(loglog_slope(small, visits), 1.0, 0.05) << spec.name << ": linear policy's visits";
  }
}

// The direct tori are the polygon-built ones up to isomorphism (the gate and the scheme
// benchmark use them).
TEST(ComplexityGate, DirectToriAreThePolygonTori) {
  for (bool triangles : {false, true})
    for (Index n : {3u, 4u, 7u}) {
      const RotationSystem a = bench::torus_direct(n, triangles), b = bench::torus(n, triangles);
      EXPECT_EQ(count_faces(a), count_faces(b));
      EXPECT_EQ(genus(a), 1u);
      EXPECT_TRUE(isomorphic(a, b)) << n << (triangles ? " triangles" : " quads");
    }
}

}  // namespace
}  // namespace topofuzz
