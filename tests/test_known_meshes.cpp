// Known answers from the book, replayed through every oracle under every face policy, then
// dismantled back to point-spheres and to the empty mesh.
#include <gtest/gtest.h>

#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/known_meshes.hpp"

namespace topofuzz {
namespace {

template <class P>
Counts replay_and_count(const KnownMesh& km, CheckedMesh<P>& checked) {
  for (const Op& op : km.script) apply_op(checked, op);
  return counts_of(checked.mesh().rotations());
}

template <class P>
void dismantle(CheckedMesh<P>& checked) {
  const RotationSystem& rs = checked.mesh().rotations();
  // delete edges from the middle outwards, so every case of DELETEEDGE shows up
  std::vector<EdgeId> edges;
  for (Index e = 0; e < rs.edge_id_bound(); ++e)
    if (rs.has_edge(EdgeId{e})) edges.push_back(EdgeId{e});
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const std::size_t k = (i % 2 == 0) ? i / 2 : edges.size() - 1 - i / 2;
    checked.delete_edge(edges[k]);
  }
  EXPECT_EQ(rs.edge_count(), 0u);
  EXPECT_EQ(checked.mesh().face_count(), rs.vertex_count());  // all point-spheres
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.has_vertex(VertexId{v})) checked.delete_vertex(VertexId{v});
  EXPECT_EQ(rs.vertex_count(), 0u);
  EXPECT_EQ(checked.mesh().face_count(), 0u);
}

template <class P>
void run_all() {
  for (const KnownMesh& km : known_meshes()) {
    SCOPED_TRACE(km.name + " (" + km.source + ") under " + std::string(P::name));
    CheckedMesh<P> checked;
    Counts got;
    ASSERT_NO_THROW(got = replay_and_count(km, checked));
    EXPECT_EQ(got, km.expected) << "got " << to_string(got) << ", the book says "
                                << to_string(km.expected);
    ASSERT_NO_THROW(dismantle(checked));
  }
}

TEST(KnownMeshes, ImplicitPolicy) { run_all<ImplicitFaces>(); }
TEST(KnownMeshes, LinearPolicy) { run_all<LinearFaces>(); }
TEST(KnownMeshes, BalancedPolicy) { run_all<BalancedFaces>(); }
TEST(KnownMeshes, HybridPolicy) { run_all<HybridFaces>(); }

TEST(KnownMeshes, CatalogueCoversTheBook) {
  const auto all = known_meshes();
  auto has = [&](const std::string& name) {
    for (const auto& km : all)
      if (km.name == name) return true;
    return false;
  };
  for (const char* name : {"point-sphere", "self-loop", "line", "triangle manifold",
                           "tetrahedron from point-spheres", "tetrahedron", "cube", "octahedron",
                           "dodecahedron", "icosahedron", "cube with one handle edge",
                           "cube with two handle edges", "regular (4,4) torus",
                           "regular (6,3) torus", "regular (3,6) torus",
                           "regular (40,40) genus 10", "regular (4,6) genus 2"})
    EXPECT_TRUE(has(name)) << name;
}

TEST(KnownMeshes, OnlyCreateVertexAndInsertEdge) {
  for (const KnownMesh& km : known_meshes())
    for (const Op& op : km.script)
      EXPECT_TRUE(op.kind == OpKind::create_vertex || op.kind == OpKind::insert_edge) << km.name;
}

TEST(KnownMeshes, RegularMeshesAreRegular) {
  // every face of the (n, m) meshes has n sides and every vertex valence m
  struct Case {
    const char* name;
    std::size_t n, m;
  } cases[] = {{"regular (4,4) torus", 4, 4}, {"regular (6,3) torus", 6, 3},
               {"regular (3,6) torus", 3, 6}, {"regular (4,6) genus 2", 4, 6},
               {"regular (20,20) genus 5", 20, 20}, {"cube", 4, 3}, {"icosahedron", 3, 5},
               {"dodecahedron", 5, 3}, {"octahedron", 3, 4}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    LinearMesh mesh;
    bool found = false;
    for (const auto& km : known_meshes()) {
      if (km.name != c.name) continue;
      apply_script(mesh, km.script);
      found = true;
    }
    ASSERT_TRUE(found);
    for (Index f = 0; f < mesh.faces().face_id_bound(); ++f) {
      if (mesh.faces().has_face(FaceId{f})) {
        EXPECT_EQ(mesh.faces().degree(FaceId{f}), c.n);
      }
    }
    for (Index v = 0; v < mesh.rotations().vertex_id_bound(); ++v)
      EXPECT_EQ(mesh.rotations().valence(VertexId{v}), c.m);
  }
}

}  // namespace
}  // namespace topofuzz
