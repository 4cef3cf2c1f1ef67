// LinearFaces: face identity, point-sphere faces, and the O(min(s1, s2)) relabelling
// measured on its deterministic counters (never on time).
#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"

namespace topofuzz {
namespace {

using namespace test_names;

/// A two-sided n-gon: vertices 0…n-1, edge i from v_i to v_{i+1}, edge n-1 closing it.
LinearMesh polygon(Index n) {
  LinearMesh m;
  for (Index i = 0; i < n; ++i) m.create_vertex();
  m.insert_edge(at(0), at(1));
  for (Index i = 1; i + 1 < n; ++i) m.insert_edge(after(M(i - 1)), at(i + 1));
  m.insert_edge(after(M(n - 2)), after(P(0)));
  return m;
}

TEST(LinearFaces, PointSphereFaces) {
  LinearMesh m;
  const VertexId v = m.create_vertex();
  const FaceId f = m.faces().point_sphere_face(v);
  ASSERT_TRUE(m.faces().has_face(f));
  EXPECT_TRUE(m.faces().is_point_sphere(f));
  EXPECT_EQ(m.faces().point_sphere_vertex(f), v);
  EXPECT_EQ(m.faces().degree(f), 0u);
  EXPECT_FALSE(m.faces().some_dart(f).valid());
  EXPECT_EQ(m.faces().face_of(m.rotations(), at(0)), f);
  m.insert_edge(at(0), at(0));  // the point-sphere splits into two 1-gons
  EXPECT_FALSE(m.faces().point_sphere_face(v).valid());
  EXPECT_EQ(m.face_count(), 2u);
  EXPECT_NE(m.faces().face_of(P(0)), m.faces().face_of(M(0)));
  m.delete_edge(EdgeId{0});  // and merges back into a point-sphere
  EXPECT_EQ(m.face_count(), 1u);
  EXPECT_TRUE(m.faces().is_point_sphere(m.faces().point_sphere_face(v)));
  m.delete_vertex(v);
  EXPECT_EQ(m.face_count(), 0u);
}

TEST(LinearFaces, TheLargerSideKeepsItsId) {
  LinearMesh m = polygon(10);
  const FaceId big = m.faces().face_of(P(1));     // the walk 0+ 1+ 2+ …
  const FaceId other = m.faces().face_of(M(1));   // the walk back
  ASSERT_NE(big, other);
  // a chord from v1 to v3 cuts the triangle 1+ 2+ chord off `big`; the 9-gon keeps the id
  const auto chord = m.insert_edge(after(M(0)), after(M(2))).edge;
  EXPECT_EQ(m.faces().degree(big), 9u);
  EXPECT_NE(m.faces().face_of(P(1)), big);
  EXPECT_EQ(m.faces().degree(m.faces().face_of(P(1))), 3u);
  EXPECT_EQ(m.faces().degree(other), 10u);
  // deleting the chord merges the triangle back into `big`
  m.delete_edge(chord);
  EXPECT_EQ(m.faces().degree(big), 10u);
  EXPECT_EQ(m.faces().face_of(P(1)), big);
  EXPECT_EQ(m.face_count(), 2u);
}

TEST(LinearFaces, SplitCostIsTheSmallerSide) {
  // Cut a triangle off an s-gon and re-merge it: the counters must not grow with s.
  std::uint64_t first = 0;
  for (Index s : {8u, 64u, 512u, 4096u}) {
    LinearMesh m = polygon(s);
    m.reset_cost_counters();
    const auto e = m.insert_edge(after(M(0)), after(M(2))).edge;
    m.delete_edge(e);
    const std::uint64_t visited = m.faces().counters().darts_visited;
    if (first == 0) first = visited;
    EXPECT_EQ(visited, first) << "s = " << s;
    EXPECT_LE(visited, 20u) << "s = " << s;
  }
}

TEST(LinearFaces, MergeCostIsTheSmallerFace) {
  // A handle between a 3-gon and an s-gon: relabel the 3-gon only.
  for (Index s : {16u, 1024u}) {
    LinearMesh m = polygon(s);
    m.insert_edge(after(M(0)), after(M(2)));  // triangle v1 v2 v3 on one side
    // a corner of the triangle and a corner of the untouched side of the polygon
    FaceId small{}, large{};
    for (Index f = 0; f < m.faces().face_id_bound(); ++f) {
      if (!m.faces().has_face(FaceId{f})) continue;
      if (m.faces().degree(FaceId{f}) == 3) small = FaceId{f};
      if (m.faces().degree(FaceId{f}) == s) large = FaceId{f};
    }
    ASSERT_TRUE(small.valid());
    ASSERT_TRUE(large.valid());
    const Corner c1 = after(m.rotations().prev(m.faces().some_dart(small)));
    const Corner c2 = after(m.rotations().prev(m.faces().some_dart(large)));
    m.reset_cost_counters();
    const auto r = m.insert_edge(c1, c2);
    EXPECT_EQ(r.kind, InsertCase::merge_faces);
    EXPECT_EQ(m.faces().counters().darts_relabelled, 3u) << "s = " << s;
    EXPECT_EQ(m.faces().face_of(P(r.edge.value)), large);
    EXPECT_EQ(m.faces().degree(large), s + 3 + 2);
    EXPECT_EQ(genus(m.rotations()), 1u);
  }
}

TEST(LinearFaces, ReportsEveryCase) {
  CheckedMesh<LinearFaces> m;
  for (int i = 0; i < 3; ++i) m.create_vertex();
  EXPECT_EQ(m.insert_edge(at(0), at(1)).kind, InsertCase::join_components);      // 0
  EXPECT_EQ(m.insert_edge(after(M(0)), at(2)).kind, InsertCase::join_components);  // 1
  EXPECT_EQ(m.insert_edge(after(M(1)), after(P(0))).kind, InsertCase::split_face);  // 2
  EXPECT_EQ(m.insert_edge(after(P(0)), after(M(1))).kind, InsertCase::merge_faces);  // 3: handle
  EXPECT_EQ(m.delete_edge(EdgeId{3}).kind, DeleteCase::split_face);  // removes the handle
  EXPECT_EQ(m.delete_edge(EdgeId{2}).kind, DeleteCase::merge_faces);
  EXPECT_EQ(m.delete_edge(EdgeId{1}).kind, DeleteCase::split_component);
}

}  // namespace
}  // namespace topofuzz
