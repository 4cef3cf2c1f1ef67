// The Validity Rules on four structures: every valid configuration accepted, every
// hand-corrupted one rejected by the rule that names it, including the non-manifold of
// Fig. 19.3 that a plain winged-edge table accepts.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>

#include "topofuzz/kernel/builders.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/known_meshes.hpp"

namespace topofuzz {
namespace {

ImplicitMesh from_polygons(Index n, const std::vector<std::vector<Index>>& faces) {
  ImplicitMesh m;
  apply_script(m, script_from_rotations(rotations_from_polygons(n, faces)));
  return m;
}

/// Fig. 19.3 closed up: fan A = faces {1 3 2}, {1 2 4} and their outer face; fan B = faces
/// {2 6 5}, {2 5 7} and theirs, each a sphere. Book vertex v_i is index i-1; fan B's copy
/// of v2 is vertex 7 (index 7), glued onto v2 by the callers.
ImplicitMesh figure_19_3_spheres() {
  return from_polygons(8, {{0, 2, 1}, {0, 1, 3}, {2, 0, 3, 1},  // fan A
                           {7, 5, 4}, {7, 4, 6}, {5, 7, 6, 4}});  // fan B, v2 as index 7
}

Verdict rule_of(const Verdict& v, const std::string& rule) {
  EXPECT_TRUE(v.has_value()) << "expected a violation of " << rule;
  if (v) {
    EXPECT_EQ(v->rule, rule) << v->to_string();
  }
  return v;
}

TEST(Validators, AcceptEveryKnownMeshAndItsDismantling) {
  for (const auto& km : known_meshes()) {
    SCOPED_TRACE(km.name);
    LinearMesh m;
    apply_script(m, km.script);
    for (Index e = 0; e < m.rotations().edge_id_bound(); e += 2) {
      const auto& rs = m.rotations();
      EXPECT_FALSE(check_rotation_system(rs));
      EXPECT_FALSE(e_validity(to_winged_edge(rs)));
      EXPECT_FALSE(f_validity(to_dlfl(rs)));
      EXPECT_FALSE(validate_half_edge(to_half_edge(rs)));
      EXPECT_FALSE(check_euler(euler_summary(rs)));
      if (rs.has_edge(EdgeId{e})) m.delete_edge(EdgeId{e});
    }
  }
}

TEST(Validators, UnusualConfigurations) {
  // a point-sphere, a self-loop, 1-gons and 2-gons, the same face on both sides of an edge,
  // multi-edges, and two components
  ImplicitMesh m;
  for (int i = 0; i < 4; ++i) m.create_vertex();
  m.insert_edge(Corner::at_vertex(VertexId{0}), Corner::at_vertex(VertexId{0}));  // loop
  m.insert_edge(Corner::at_vertex(VertexId{1}), Corner::at_vertex(VertexId{2}));  // line
  m.insert_edge(Corner::after(Dart::plus(EdgeId{1})), Corner::after(Dart::minus(EdgeId{1})));
  m.insert_edge(Corner::after(Dart::plus(EdgeId{2})), Corner::after(Dart::minus(EdgeId{2})));
  const auto& rs = m.rotations();
  EXPECT_FALSE(e_validity(to_winged_edge(rs)));
  EXPECT_FALSE(f_validity(to_dlfl(rs)));
  EXPECT_FALSE(validate_half_edge(to_half_edge(rs)));
  const auto H = to_half_edge(rs);
  EXPECT_EQ(H.vertex_halfedge[3], -1);  // the point-sphere
}

// ---- Fig. 19.3 --------------------------------------------------------------------------

// export_all into one set of buffers, reused across every state of every known mesh and its
// dismantling (the meshes grow and shrink, point-spheres come and go), gives exactly the
// one-shot exports: no entry of an earlier, larger state survives in the buffers.
TEST(Validators, ReusedExportBuffersGiveTheOneShotExports) {
  ExportBuffers reused;
  int states = 0;
  for (const auto& km : known_meshes()) {
    SCOPED_TRACE(km.name);
    LinearMesh m;
    apply_script(m, km.script);
    for (Index e = 0; e < m.rotations().edge_id_bound(); ++e) {
      const auto& rs = m.rotations();
      export_all(rs, reused);
      EXPECT_EQ(reused.winged_edge, to_winged_edge(rs));
      EXPECT_EQ(reused.dlfl, to_dlfl(rs));
      EXPECT_EQ(reused.half_edge, to_half_edge(rs));
      ++states;
      if (rs.has_edge(EdgeId{e})) m.delete_edge(EdgeId{e});
    }
  }
  EXPECT_GT(states, 50);
}

TEST(Figure19_3, PlainWingedEdgeChecksAcceptIt) {
  WingedEdgeTable t = to_winged_edge(figure_19_3_spheres().rotations());
  for (auto& e : t.edges) {  // glue v2' (index 7) onto v2 (index 1)
    if (e.vstart == 7) e.vstart = 1;
    if (e.vend == 7) e.vend = 1;
  }
  t.vertices.pop_back();
  // What a plain table check looks at holds: every reference exists, every edge has two
  // faces, ncw / nccw lead to edges at the right vertex, prev inverts next.
  for (const auto& e : t.edges) {
    EXPECT_NE(e.fcw, -1);
    EXPECT_NE(e.fccw, -1);
    for (WingedRef r : {e.nccw, e.pcw}) {
      const auto& n = t.edges[static_cast<std::size_t>(r.edge)];
      EXPECT_EQ(r.at_start ? n.vstart : n.vend, e.vstart);
    }
    for (WingedRef r : {e.ncw, e.pccw}) {
      const auto& n = t.edges[static_cast<std::size_t>(r.edge)];
      EXPECT_EQ(r.at_start ? n.vstart : n.vend, e.vend);
    }
  }
  // E-Validity does not: v2 carries two rotations.
  const auto v = rule_of(e_validity(t), "one_rotation_per_vertex");
  ASSERT_TRUE(v);
  EXPECT_NE(v->message.find("v1"), std::string::npos) << v->message;  // book's v2
}

TEST(Figure19_3, FValidityRejectsTheGluedDlfl) {
  DlflStructure d = to_dlfl(figure_19_3_spheres().rotations());
  for (auto& f : d.faces)
    for (auto& item : f.boundary)
      if (item.origin == 7) item.origin = 1;
  for (const auto& p : d.vertices[7]) d.vertices[1].push_back(p);
  d.vertices.pop_back();
  rule_of(f_validity(d), "one_rotation_per_vertex");
}

TEST(Figure19_3, HalfEdgeValidatorRejectsTwoFans) {
  HalfEdgeStructure h = to_half_edge(figure_19_3_spheres().rotations());
  for (int& o : h.origin)
    if (o == 7) o = 1;
  h.vertex_halfedge.pop_back();
  rule_of(validate_half_edge(h), "one_fan_per_vertex");
}

// ---- hand corruptions, one rule each ------------------------------------------------------

HalfEdgeStructure cube_half_edges() {
  return to_half_edge(from_polygons(8, platonic_faces("cube")).rotations());
}

TEST(HalfEdgeCorruptions, EachIsCaughtByItsRule) {
  {
    auto h = cube_half_edges();
    h.twin[0] = 0;
    rule_of(validate_half_edge(h), "twin_involution");
  }
  {
    auto h = cube_half_edges();
    std::swap(h.twin[0], h.twin[2]);  // 0 and 2 now point at the wrong partners
    rule_of(validate_half_edge(h), "twin_involution");
  }
  {
    auto h = cube_half_edges();
    h.prev[static_cast<std::size_t>(h.next[0])] = 5;
    rule_of(validate_half_edge(h), "prev_inverts_next");
  }
  {
    // a broken next cycle: two half-edges of one face swap successors
    auto h = cube_half_edges();
    const int a = 0, b = h.next[0];
    const int na = h.next[static_cast<std::size_t>(a)], nb = h.next[static_cast<std::size_t>(b)];
    h.next[static_cast<std::size_t>(a)] = nb;
    h.next[static_cast<std::size_t>(b)] = na;
    h.prev[static_cast<std::size_t>(nb)] = a;
    h.prev[static_cast<std::size_t>(na)] = b;
    const auto v = rule_of(validate_half_edge(h), "head_to_tail");
    // the message names the successor that went wrong, not some other neighbour
    if (v) {
      EXPECT_NE(h.prev[0], nb);
      EXPECT_NE(v->message.find("but next(0) = " + std::to_string(nb) + " leaves vertex"),
                std::string::npos)
          << v->message;
    }
  }
  {
    auto h = cube_half_edges();  // a stale face pointer
    h.face[0] = (h.face[0] + 1) % static_cast<int>(h.face_halfedge.size());
    rule_of(validate_half_edge(h), "face_is_one_cycle");
  }
  {
    auto h = cube_half_edges();
    h.face_halfedge[0] = h.face_halfedge[1];
    rule_of(validate_half_edge(h), "face_halfedge");
  }
  {
    auto h = cube_half_edges();
    h.vertex_halfedge[0] = h.vertex_halfedge[1];
    rule_of(validate_half_edge(h), "vertex_halfedge");
  }
  {
    auto h = cube_half_edges();
    h.vertex_halfedge[0] = -1;
    rule_of(validate_half_edge(h), "isolated_vertex");
  }
  {
    auto h = cube_half_edges();
    h.next[3] = 999;
    rule_of(validate_half_edge(h), "references_exist");
  }
  {
    auto h = cube_half_edges();
    h.face.pop_back();
    rule_of(validate_half_edge(h), "sizes");
  }
}

TEST(HalfEdgeBorders, OpenMeshesAreAccepted) {
  // the cube with one face turned into a border loop (a hole), as CGAL and OpenMesh keep it
  auto h = cube_half_edges();
  const int hole = h.face[0];
  for (int& f : h.face) {
    if (f == hole)
      f = HalfEdgeStructure::kBorder;
    else if (f > hole)
      --f;
  }
  h.face_halfedge.erase(h.face_halfedge.begin() + hole);
  EXPECT_FALSE(validate_half_edge(h));
}

// validate_half_edge's fast path (no counts, one pass over the half-edges, walks without step
// limits) and the rule-by-rule check agree, verdict and message, on random corruptions of every
// known mesh's half-edges and of an open cube: one or two entries of any array set to a value
// around its range, or swapped with another entry.
TEST(HalfEdgeCorruptions, TheFastPathAgreesWithTheRuleByRuleCheck) {
  std::vector<HalfEdgeStructure> bases;
  for (const auto& km : known_meshes()) {
    LinearMesh m;
    apply_script(m, km.script);
    bases.push_back(to_half_edge(m.rotations()));
  }
  HalfEdgeStructure open = cube_half_edges();  // one face turned into a border loop
  const int hole = open.face[0];
  for (int& f : open.face) f = f == hole ? HalfEdgeStructure::kBorder : f > hole ? f - 1 : f;
  open.face_halfedge.erase(open.face_halfedge.begin() + hole);
  bases.push_back(open);
  std::mt19937 rng(17);
  int rejected = 0, total = 0;
  for (const HalfEdgeStructure& base : bases) {
    ASSERT_FALSE(validate_half_edge(base));
    ASSERT_FALSE(validate_half_edge_by_rule(base));
    for (int trial = 0; trial < 300; ++trial) {
      HalfEdgeStructure h = base;
      std::vector<int>* arrays[] = {
          &h.next, &h.prev, &h.twin, &h.origin, &h.face, &h.vertex_halfedge, &h.face_halfedge};
      const std::size_t span =
          std::max({h.next.size(), h.vertex_halfedge.size(), h.face_halfedge.size()}) + 4;
      for (unsigned k = 0, edits = 1 + rng() % 2; k < edits; ++k) {
        std::vector<int>& a = *arrays[rng() % 7];
        if (a.empty()) continue;
        const std::size_t i = rng() % a.size();
        if (rng() % 2)
          a[i] = static_cast<int>(rng() % span) - 2;
        else
          std::swap(a[i], a[rng() % a.size()]);
      }
      const Verdict fast = validate_half_edge(h), by_rule = validate_half_edge_by_rule(h);
      ASSERT_EQ(fast.has_value(), by_rule.has_value())
          << "trial " << trial << ": " << (fast ? fast->to_string() : by_rule->to_string());
      if (fast) {
        EXPECT_EQ(fast->to_string(), by_rule->to_string());
        ++rejected;
      }
      ++total;
    }
  }
  EXPECT_GT(rejected, total / 2);  // the corruptions do break rules
}

TEST(WingedEdgeCorruptions, EachIsCaughtByItsRule) {
  auto cube = [] { return to_winged_edge(from_polygons(8, platonic_faces("cube")).rotations()); };
  {
    auto t = cube();  // nccw of e0 now leads to an edge that does not leave e0's vstart
    const int v = t.edges[0].vstart;
    for (std::size_t e = 0; e < t.edges.size(); ++e)
      if (t.edges[e].vstart != v && t.edges[e].vend != v) {
        t.edges[0].nccw = WingedRef{static_cast<int>(e), true};
        break;
      }
    rule_of(e_validity(t), "rotation_at_vertex");
  }
  {
    auto t = cube();  // split a vertex's 3-cycle: e0+ points to itself
    t.edges[0].nccw = WingedRef{0, true};
    rule_of(e_validity(t), "one_rotation_per_vertex");
  }
  {
    auto t = cube();
    t.edges[0].pcw = t.edges[0].nccw;
    rule_of(e_validity(t), "prev_inverts_next");
  }
  {
    // only the successor of e0+ has a wrong prev: the rule fires at e0+ and at no other
    // directed edge (edge 0 is checked like every other), naming what prev really holds
    auto t = cube();
    const WingedRef x = t.edges[0].nccw;  // next(e0+)
    auto& node = t.edges[static_cast<std::size_t>(x.edge)];
    (x.at_start ? node.pcw : node.pccw) = WingedRef{0, false};
    const auto v = rule_of(e_validity(t), "prev_inverts_next");
    if (v) {
      EXPECT_EQ(v->message, "prev(next(e0+)) is e0-");
    }
  }
  {
    auto t = cube();
    t.edges[0].fccw = (t.edges[0].fccw + 1) % t.face_count;
    rule_of(e_validity(t), "face_components");
  }
  {
    auto t = cube();
    t.edges[0].vend = 42;
    rule_of(e_validity(t), "references_exist");
  }
  {
    auto t = cube();
    t.vertices[0] = WingedRef{-1, true};
    rule_of(e_validity(t), "isolated_vertex");
  }
}

TEST(DlflCorruptions, EachIsCaughtByItsRule) {
  auto cube = [] { return to_dlfl(from_polygons(8, platonic_faces("cube")).rotations()); };
  {
    auto d = cube();  // the edge node points at the wrong directed edge
    std::swap(d.edges[0][0], d.edges[0][1]);
    rule_of(f_validity(d), "edge_has_two_directed_edges");
  }
  {
    auto d = cube();  // a directed edge appears twice: overwrite another item with it
    auto& b = d.faces[0].boundary;
    b[1] = b[0];
    rule_of(f_validity(d), "edge_has_two_directed_edges");
  }
  {
    auto d = cube();  // boundary out of order: swap two items and fix the pointers
    auto& b = d.faces[0].boundary;
    std::swap(b[0], b[1]);
    for (int i : {0, 1})
      d.edges[static_cast<std::size_t>(b[static_cast<std::size_t>(i)].edge)]
             [b[static_cast<std::size_t>(i)].plus ? 0 : 1] = DlflPointer{0, i};
    rule_of(f_validity(d), "head_to_tail");
  }
  {
    auto d = cube();
    d.vertices[0].front() = d.vertices[1].front();
    rule_of(f_validity(d), "vertex_list");
  }
  {
    auto d = cube();  // claim a vertex is isolated while darts leave it
    d.faces.push_back(DlflFace{{}, 0});
    d.vertices[0] = {DlflPointer{static_cast<int>(d.faces.size() - 1), -1}};
    rule_of(f_validity(d), "one_rotation_per_vertex");
  }
  {
    ImplicitMesh m;
    m.create_vertex();
    auto d = to_dlfl(m.rotations());
    d.faces[0].point_sphere = -1;
    rule_of(f_validity(d), "point_sphere");
  }
}

TEST(AdjacencyCorruptions, EachIsCaughtByItsRule) {
  auto lists = [] {
    model::AdjacencyModel m;
    for (int i = 0; i < 3; ++i) m.create_vertex();
    m.insert_edge({true, 0, {}}, {true, 1, {}});
    m.insert_edge({false, -1, {0, false}}, {true, 2, {}});
    return m.lists();
  };
  {
    auto a = lists();
    a.lists[1]->push_back(a.lists[1]->front());
    rule_of(validate_adjacency(a), "rule2_unique_rotation");
  }
  {
    auto a = lists();
    a.lists[0]->clear();
    rule_of(validate_adjacency(a), "rule2_all_directed_edges");
  }
  {
    auto a = lists();
    a.lists[2]->push_back(model::End{0, true});
    rule_of(validate_adjacency(a), "rule2_only_own_directed_edges");
  }
  {
    auto a = lists();
    a.lists[2]->push_back(model::End{9, true});
    rule_of(validate_adjacency(a), "rule1_two_directed_edges");
  }
}

TEST(EulerOracle, RejectsImpossibleCounts) {
  EulerSummary s;
  s.components.push_back(ComponentSummary{1, 0, 2, 3, 0});  // chi 3
  s.totals = {1, 0, 2, 1, 0};
  rule_of(check_euler(s), "genus_is_natural");
  s.components[0] = ComponentSummary{2, 2, 1, 1, 0};  // chi 1: odd
  rule_of(check_euler(s), "genus_is_natural");
  s.components[0] = ComponentSummary{1, 2, 1, 0, 1};
  s.totals = {1, 2, 1, 1, 0};  // a torus claimed as genus 0
  rule_of(check_euler(s), "totals");
}

TEST(EulerOracle, PerComponentSummaries) {
  ImplicitMesh m;
  apply_script(m, script_from_rotations(rotations_from_polygons(4, platonic_faces("tetrahedron"))));
  m.create_vertex();
  const auto s = euler_summary(m.rotations());
  ASSERT_EQ(s.components.size(), 2u);
  EXPECT_EQ(s.components[0].chi, 2);
  EXPECT_EQ(s.components[1].vertices, 1);
  EXPECT_EQ(s.components[1].faces, 1);
  EXPECT_EQ(s.totals, (Counts{5, 6, 5, 2, 0}));
}

TEST(StoredFaces, AgreeWithFacing) {
  for (const auto& km : known_meshes()) {
    LinearMesh m;
    apply_script(m, km.script);
    EXPECT_FALSE(check_stored_faces(m.rotations(), m.faces())) << km.name;
  }
}

}  // namespace
}  // namespace topofuzz
