// The kernel's semantics, pinned to contracts.md: dart naming, corner placement, the
// same-gap rule, the worked examples, left corners of DELETEEDGE, and the queries.
#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include <vector>

#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"

namespace topofuzz {
namespace {

using namespace test_names;

/// The rotation at `v` starting from `start`.
std::vector<Dart> rotation_from(const RotationSystem& rs, Dart start) {
  std::vector<Dart> r{start};
  for (Dart d = rs.next(start); d != start; d = rs.next(d)) r.push_back(d);
  return r;
}

template <class P>
class KernelTest : public ::testing::Test {};
using Policies = ::testing::Types<ImplicitFaces, LinearFaces, BalancedFaces, HybridFaces, HybridFaces4>;
TYPED_TEST_SUITE(KernelTest, Policies);

TEST(Handles, DartNaming) {
  EXPECT_EQ(P(5).value, 10u);
  EXPECT_EQ(M(5).value, 11u);
  EXPECT_EQ(P(5).rev(), M(5));
  EXPECT_EQ(M(5).rev(), P(5));
  EXPECT_EQ(M(5).edge(), EdgeId{5});
  EXPECT_TRUE(P(0).is_plus());
  EXPECT_FALSE(M(0).is_plus());
  EXPECT_EQ(to_string(P(3)), "3+");
  EXPECT_EQ(to_string(M(3)), "3-");
  EXPECT_EQ(to_string(at(4)), "v4");
  EXPECT_EQ(to_string(after(M(7))), "7-");
  EXPECT_FALSE(Dart{}.valid());
  EXPECT_EQ(to_string(VertexId{}), "v?");
}

TYPED_TEST(KernelTest, IdsAreSequentialAndNeverReused) {
  Mesh<TypeParam> m;
  EXPECT_EQ(m.create_vertex(), VertexId{0});
  EXPECT_EQ(m.create_vertex(), VertexId{1});
  m.delete_vertex(VertexId{1});
  EXPECT_EQ(m.create_vertex(), VertexId{2});
  EXPECT_EQ(m.insert_edge(at(0), at(2)).edge, EdgeId{0});
  m.delete_edge(EdgeId{0});
  EXPECT_EQ(m.insert_edge(at(0), at(2)).edge, EdgeId{1});
  EXPECT_FALSE(m.rotations().has_edge(EdgeId{0}));
  EXPECT_FALSE(m.rotations().has_vertex(VertexId{1}));
  EXPECT_EQ(m.vertex_count(), 2u);
  EXPECT_EQ(m.edge_count(), 1u);
}

TYPED_TEST(KernelTest, SelfLoopExample) {
  // docs/examples/self-loop.ops: rotation at v0 reads 0+, 0-; two 1-gons
  Mesh<TypeParam> m;
  m.create_vertex();
  EXPECT_EQ(m.face_count(), 1u);
  m.insert_edge(at(0), at(0));
  const auto& rs = m.rotations();
  EXPECT_EQ(rotation_from(rs, P(0)), (std::vector<Dart>{P(0), M(0)}));
  EXPECT_EQ(rs.valence(VertexId{0}), 2u);
  EXPECT_EQ(m.face_count(), 2u);
  EXPECT_EQ(rs.face_degree_by_tracing(P(0)), 1u);
  EXPECT_EQ(rs.face_degree_by_tracing(M(0)), 1u);
  EXPECT_EQ(genus(rs), 0u);
}

TYPED_TEST(KernelTest, SameGapExample) {
  // docs/examples/same-gap.ops: rotation at v0 reads 0+, 1+, 1-; a 1-gon splits off
  Mesh<TypeParam> m;
  m.create_vertex();
  m.create_vertex();
  m.insert_edge(at(0), at(1));
  EXPECT_EQ(m.face_count(), 1u);
  m.insert_edge(after(P(0)), after(P(0)));
  const auto& rs = m.rotations();
  EXPECT_EQ(rotation_from(rs, P(0)), (std::vector<Dart>{P(0), P(1), M(1)}));
  EXPECT_EQ(m.face_count(), 2u);
  EXPECT_EQ(rs.face_degree_by_tracing(M(1)), 1u);  // the 1-gon
  EXPECT_EQ(rs.face_degree_by_tracing(P(1)), 3u);  // 1+ 0+ 0-… around the line
  EXPECT_EQ(m.component_count(), 1u);
  EXPECT_EQ(genus(rs), 0u);
}

TYPED_TEST(KernelTest, TriangleThenHandleExample) {
  // docs/examples/triangle-then-handle.ops, every `?` line
  CheckedMesh<TypeParam> m;
  auto expect = [&](long long V, long long E, long long F, long long C, long long G) {
    EXPECT_EQ(counts_of(m.mesh().rotations()), (Counts{V, E, F, C, G}));
  };
  for (int i = 0; i < 3; ++i) m.create_vertex();
  m.insert_edge(at(0), at(1));
  m.insert_edge(after(M(0)), at(2));
  m.insert_edge(after(M(1)), after(P(0)));
  expect(3, 3, 2, 1, 0);
  for (int i = 0; i < 3; ++i) m.create_vertex();
  m.insert_edge(at(3), at(4));
  m.insert_edge(after(M(3)), at(5));
  m.insert_edge(after(M(4)), after(P(3)));
  expect(6, 6, 4, 2, 0);
  m.insert_edge(after(P(0)), after(P(3)));
  expect(6, 7, 3, 1, 0);
  m.insert_edge(after(M(0)), after(M(3)));
  expect(6, 8, 2, 1, 1);
  m.delete_edge(EdgeId{7});
  expect(6, 7, 3, 1, 0);
}

TYPED_TEST(KernelTest, NewDartsGoRightAfterTheNamedDarts) {
  Mesh<TypeParam> m;
  for (int i = 0; i < 4; ++i) m.create_vertex();
  m.insert_edge(at(0), at(1));                // e0
  m.insert_edge(after(P(0)), at(2));          // e1: 1+ after 0+ at v0
  m.insert_edge(after(P(0)), at(3));          // e2: 2+ after 0+ at v0 (before 1+)
  m.insert_edge(after(P(1)), after(M(0)));    // e3: 3+ after 1+ at v0, 3- after 0- at v1
  const auto& rs = m.rotations();
  EXPECT_EQ(rotation_from(rs, P(0)), (std::vector<Dart>{P(0), P(2), P(1), P(3)}));
  EXPECT_EQ(rotation_from(rs, M(0)), (std::vector<Dart>{M(0), M(3)}));
  EXPECT_EQ(rs.origin(P(3)), VertexId{0});
  EXPECT_EQ(rs.target(P(3)), VertexId{1});
  EXPECT_EQ(rs.prev(P(0)), P(3));
  EXPECT_EQ(rs.phi(P(3)), rs.next(M(3)));
  EXPECT_EQ(rs.phi_inverse(rs.phi(P(3))), P(3));
}

TYPED_TEST(KernelTest, CornerLiesOnTheFaceOfItsSuccessor) {
  // Two corners at v0 of a triangle lie on different faces: an edge between a corner of
  // each merges them (a handle), an edge within one face splits it.
  Mesh<TypeParam> m;
  for (int i = 0; i < 3; ++i) m.create_vertex();
  m.insert_edge(at(0), at(1));
  m.insert_edge(after(M(0)), at(2));
  m.insert_edge(after(M(1)), after(P(0)));  // triangle manifold, two faces
  const auto& rs = m.rotations();
  bool same = false;
  const Dart a = rs.next(P(0)), b = rs.next(M(2));  // corners after 0+ and after 2-
  rs.for_each_dart_of_face(a, [&](Dart d) { same = same || d == b; });
  const auto before = m.face_count();
  m.insert_edge(after(P(0)), after(M(2)));
  EXPECT_EQ(m.face_count(), same ? before + 1 : before - 1);
  EXPECT_EQ(genus(rs), same ? 0u : 1u);
}

TYPED_TEST(KernelTest, FacesThatRepeatVerticesAndEdges) {
  // The line (V2 E1): one face holding both darts of its edge, visiting each vertex.
  Mesh<TypeParam> m;
  m.create_vertex();
  m.create_vertex();
  m.insert_edge(at(0), at(1));
  const auto& rs = m.rotations();
  std::vector<Dart> walk;
  rs.for_each_dart_of_face(P(0), [&](Dart d) { walk.push_back(d); });
  EXPECT_EQ(walk, (std::vector<Dart>{P(0), M(0)}));
  // A star: v0 joined to three leaves; its only face visits v0 three times.
  m.create_vertex();
  m.create_vertex();
  m.insert_edge(after(P(0)), at(2));
  m.insert_edge(after(P(1)), at(3));
  EXPECT_EQ(m.face_count(), 1u);
  std::size_t at_center = 0;
  rs.for_each_dart_of_face(P(0), [&](Dart d) { at_center += rs.origin(d) == VertexId{0}; });
  EXPECT_EQ(at_center, 3u);
  EXPECT_EQ(rs.face_degree_by_tracing(P(0)), 6u);
}

TYPED_TEST(KernelTest, DeleteLeavesCornersThatRestore) {
  CheckedMesh<TypeParam> m;  // verifies insert/delete inverses after every operator
  for (int i = 0; i < 3; ++i) m.create_vertex();
  m.insert_edge(at(0), at(1));
  m.insert_edge(after(M(0)), at(2));
  m.insert_edge(after(M(1)), after(P(0)));
  m.insert_edge(after(P(0)), after(P(0)));  // a self-loop with k+, k- side by side
  const auto left = m.delete_edge(EdgeId{3});
  EXPECT_EQ(left.left_plus, after(P(0)));
  EXPECT_EQ(left.left_minus, after(P(0)));
  const auto r = m.insert_edge(left.left_plus, left.left_minus);
  EXPECT_EQ(rotation_from(m.mesh().rotations(), P(0)),
            (std::vector<Dart>{P(0), P(r.edge.value), M(r.edge.value), M(2)}));
  // deleting the only edge at a vertex leaves its vertex corner
  m.create_vertex();
  const EdgeId pendant = m.insert_edge(after(M(0)), at(3)).edge;
  const auto leaf = m.delete_edge(pendant);
  EXPECT_EQ(leaf.left_minus, at(3));
  EXPECT_EQ(leaf.left_plus, after(M(0)));
  EXPECT_TRUE(m.mesh().rotations().is_isolated(VertexId{3}));
}

TYPED_TEST(KernelTest, ReversedSelfLoopComesBackReversed) {
  // rotation 0+ 1- 1+ 0- … at v0: the loop 1 sits as k-, k+ among other darts; re-inserting
  // at its corners gives the same surface with the loop reversed (documented in mesh.hpp).
  Mesh<TypeParam> m;
  m.create_vertex();
  m.create_vertex();
  m.insert_edge(at(0), at(1));
  m.insert_edge(after(P(0)), after(P(0)));  // 0+ 1+ 1-
  m.insert_edge(after(M(1)), after(P(0)));  // 0+ 2- 1+ 1- 2+: loop 2 sits as 2-, … 2+
  const auto rot = rotation_from(m.rotations(), P(0));
  EXPECT_EQ(rot, (std::vector<Dart>{P(0), M(2), P(1), M(1), P(2)}));
  m.delete_edge(EdgeId{1});  // now 0+ 2- 2+: loop 2 side by side reversed
  const auto left = m.delete_edge(EdgeId{2});
  EXPECT_EQ(left.left_plus, left.left_minus);
  const auto e = m.insert_edge(left.left_plus, left.left_minus).edge;
  EXPECT_EQ(rotation_from(m.rotations(), P(0)), (std::vector<Dart>{P(0), P(e.value), M(e.value)}));
}

TYPED_TEST(KernelTest, DeleteVertexAndEmptyMesh) {
  Mesh<TypeParam> m;
  EXPECT_EQ(m.vertex_count(), 0u);
  EXPECT_EQ(m.face_count(), 0u);
  EXPECT_EQ(m.component_count(), 0u);
  const VertexId v = m.create_vertex();
  EXPECT_TRUE(m.rotations().is_isolated(v));
  EXPECT_EQ(m.rotations().isolated_vertex_count(), 1u);
  m.delete_vertex(v);
  EXPECT_EQ(m.vertex_count(), 0u);
  EXPECT_EQ(m.face_count(), 0u);
  EXPECT_EQ(m.rotations().isolated_vertex_count(), 0u);
}

TYPED_TEST(KernelTest, ComponentsAndGenus) {
  Mesh<TypeParam> m;
  for (int i = 0; i < 5; ++i) m.create_vertex();
  EXPECT_EQ(m.component_count(), 5u);
  m.insert_edge(at(0), at(1));
  m.insert_edge(at(2), at(2));
  EXPECT_EQ(m.component_count(), 4u);
  const auto labels = component_labels(m.rotations());
  EXPECT_EQ(labels[0], labels[1]);
  EXPECT_NE(labels[0], labels[2]);
  m.insert_edge(after(P(1)), after(M(1)));  // at v2, in the two 1-gons: a handle
  EXPECT_EQ(genus(m.rotations()), 1u);
  EXPECT_EQ(m.face_count(), 1u + 1u + 2u);  // line face, torus face, two point-spheres
}

TEST(PolicyReports, ImplicitKnowsNothingLinearKnowsFaces) {
  ImplicitMesh im;
  LinearMesh lm;
  for (int i = 0; i < 2; ++i) {
    im.create_vertex();
    lm.create_vertex();
  }
  EXPECT_EQ(im.insert_edge(at(0), at(1)).kind, InsertCase::unknown);
  EXPECT_EQ(lm.insert_edge(at(0), at(1)).kind, InsertCase::join_components);
  EXPECT_EQ(lm.insert_edge(after(P(0)), after(M(0))).kind, InsertCase::split_face);
  EXPECT_EQ(lm.insert_edge(after(P(0)), after(P(1))).kind, InsertCase::merge_faces);
  EXPECT_EQ(lm.delete_edge(EdgeId{2}).kind, DeleteCase::split_face);
  EXPECT_EQ(lm.delete_edge(EdgeId{1}).kind, DeleteCase::merge_faces);
  EXPECT_EQ(lm.delete_edge(EdgeId{0}).kind, DeleteCase::split_component);
  EXPECT_EQ(im.delete_edge(EdgeId{0}).kind, DeleteCase::unknown);
}

TEST(PolicyReports, Compatibility) {
  EXPECT_TRUE(compatible(InsertCase::unknown, InsertCase::add_handle));
  EXPECT_TRUE(compatible(InsertCase::merge_faces, InsertCase::join_components));
  EXPECT_FALSE(compatible(InsertCase::merge_faces, InsertCase::split_face));
  EXPECT_FALSE(compatible(InsertCase::split_face, InsertCase::add_handle));
  EXPECT_TRUE(compatible(DeleteCase::split_face, DeleteCase::remove_handle));
  EXPECT_FALSE(compatible(DeleteCase::merge_faces, DeleteCase::split_component));
  EXPECT_EQ(to_string(InsertCase::add_handle), "add_handle");
  EXPECT_EQ(to_string(DeleteCase::split_component), "split_component");
}

TYPED_TEST(KernelTest, EqualHistoriesGiveEqualMeshes) {
  Mesh<TypeParam> a, b;
  for (auto* m : {&a, &b}) {
    m->create_vertex();
    m->create_vertex();
    m->insert_edge(at(0), at(1));
    m->insert_edge(after(P(0)), after(M(0)));
  }
  EXPECT_TRUE(a == b);
  b.delete_edge(EdgeId{1});
  EXPECT_FALSE(a == b);
}

}  // namespace
}  // namespace topofuzz

namespace topofuzz {
namespace {

// The worked example of the README, statement by statement.
TEST(ReadmeExample, HoldsAsWritten) {
  LinearMesh m;
  VertexId v0 = m.create_vertex();
  EXPECT_EQ(m.face_count(), 1u);
  EdgeId loop = m.insert_edge(Corner::at_vertex(v0), Corner::at_vertex(v0)).edge;
  EXPECT_EQ(m.face_count(), 2u);
  VertexId v1 = m.create_vertex();
  auto r = m.insert_edge(Corner::after(Dart::plus(loop)), Corner::at_vertex(v1));
  EXPECT_EQ(r.kind, InsertCase::join_components);
  EXPECT_EQ(m.face_count(), 2u);
  EXPECT_EQ(m.component_count(), 1u);
  m.insert_edge(Corner::after(Dart::plus(r.edge)), Corner::after(Dart::plus(r.edge)));
  EXPECT_EQ(m.face_count(), 3u);
  EXPECT_EQ(rotation_from(m.rotations(), P(0)),
            (std::vector<Dart>{P(0), P(1), P(2), M(2), M(0)}));
  const LinearMesh before = m;
  try {
    m.delete_vertex(v0);
    ADD_FAILURE() << "accepted";
  } catch (const TopologyError& e) {
    EXPECT_EQ(e.code(), ErrorCode::vertex_not_isolated);
  }
  EXPECT_TRUE(m == before);
}

}  // namespace
}  // namespace topofuzz

namespace topofuzz {
namespace {

using namespace test_names;

// The hybrid stores tree nodes only once a face outgrows the threshold (issue 17: a mesh of
// small faces keeps no cold per-dart array), and every oracle holds across the change: a
// triangle with pendant edges grown from v0 until its outer face passes 64 darts, then cut
// back, compacted, and grown again.
TEST(HybridStorage, TreeNodesOnlyOnceAFaceOutgrowsTheThreshold) {
  CheckedMesh<HybridFaces> m;
  for (int i = 0; i < 3; ++i) m.create_vertex();
  m.insert_edge(at(0), at(1));
  m.insert_edge(after(M(0)), at(2));        // at v1 (M(0) leaves v1)
  m.insert_edge(after(M(1)), after(P(0)));  // v2 back to v0: two triangles
  EXPECT_EQ(m.mesh().faces().stored_tree_nodes(), 0u);
  // pendant edges at v0, each adding two darts to one face: 6 + 2k darts
  std::vector<EdgeId> pendants;
  std::vector<VertexId> tips;
  while (m.mesh().faces().stored_tree_nodes() == 0) {
    tips.push_back(m.create_vertex());
    pendants.push_back(m.insert_edge(after(P(0)), Corner::at_vertex(tips.back())).edge);
    ASSERT_LT(pendants.size(), 40u);
  }
  EXPECT_EQ(3 + 2 * pendants.size(), 65u);  // the first face beyond 64 darts
  EXPECT_EQ(m.mesh().faces().stored_tree_nodes(), m.mesh().rotations().dart_id_bound());
  EXPECT_TRUE(m.mesh().faces().is_tree(m.mesh().faces().face_of(P(pendants.back().value))));
  for (std::size_t k = 0; k < pendants.size(); ++k) {
    m.delete_edge(pendants[k]);
    m.delete_vertex(tips[k]);
  }
  for (Dart d : {P(0), M(0)}) EXPECT_FALSE(m.mesh().faces().is_tree(m.mesh().faces().face_of(d)));
  const std::size_t stored = m.mesh().faces().stored_tree_nodes();
  EXPECT_GT(stored, 0u);  // kept (clean) for the ids that were in a tree
  m.compact();            // the stored nodes shrink with the ids, never grow
  EXPECT_EQ(m.mesh().faces().stored_tree_nodes(), m.mesh().rotations().dart_id_bound());
  EXPECT_LE(m.mesh().faces().stored_tree_nodes(), stored);
  m.insert_edge(after(P(0)), after(M(1)));  // a small split: no node needed
  EXPECT_EQ(m.mesh().faces().stored_tree_nodes() + 2, m.mesh().rotations().dart_id_bound());
  m.check_now();
}

// The balanced policy holds every dart in a tree: a node for every dart id from the start.
TEST(HybridStorage, BalancedStoresANodePerDart) {
  CheckedMesh<BalancedFaces> m;
  m.create_vertex();
  m.create_vertex();
  m.insert_edge(at(0), at(1));
  EXPECT_EQ(m.mesh().faces().stored_tree_nodes(), m.mesh().rotations().dart_id_bound());
}

}  // namespace
}  // namespace topofuzz
