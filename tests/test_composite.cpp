// Composite operators (composite/): every catalog entry applied at every operand instance of
// the known meshes and the unusual configurations, under every face policy with every oracle
// after every minimal operator and the composite's own postcondition after the program;
// known answers; every precondition's rejection; the postcondition's rules one by one; the
// .ops version 2 composite statements.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "test_helpers.hpp"
#include "topofuzz/composite/composite.hpp"
#include "topofuzz/composite/draw.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/fuzz/composite_checks.hpp"
#include "topofuzz/fuzz/composite_properties.hpp"
#include "topofuzz/fuzz/random_ops.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/composite_check.hpp"
#include "topofuzz/oracles/known_meshes.hpp"

namespace topofuzz {
namespace {

using namespace test_names;
using namespace composite_checks;

/// A mesh from .ops statements (version 1 syntax, no header).
RotationSystem from_ops(const std::string& body) {
  ImplicitMesh m;
  apply_script(m, parse_ops("topofuzz-ops 1\n" + body, "fixture.ops").script());
  return m.rotations();
}

TEST(Composites, EveryInstanceOnEveryFixtureUnderEveryOracle) {
  Tally tally;
  EXPECT_EQ(sweep<LinearFaces>(tally, 900), "");
  for (const CompositeSpec& s : composite_catalog()) {
    EXPECT_GT(tally[s.kind].first, 0) << s.name << " was never applied";
    if (s.total)
      EXPECT_EQ(tally[s.kind].second, 0) << s.name << " is total but rejected an instance";
    else
      EXPECT_GT(tally[s.kind].second, 0) << s.name << "'s preconditions never rejected anything";
  }
}

// The draws drop an instance on fails_cheap_precondition() without expanding it: every instance
// it drops must be one that expand() rejects, on every fixture (holes included), and each of
// its tests must drop something somewhere (or it tests nothing).
TEST(Composites, TheDrawsCheapPreconditionTestDropsOnlyWhatExpandRejects) {
  std::map<CompositeKind, int> dropped, rejected;
  for (const Fixture& f : fixtures()) {
    ImplicitMesh m;
    apply_script(m, f.script);
    const RotationSystem& rs = m.rotations();
    HoleFlags holes;
    for (Dart d : f.holes) holes.set_face(rs, d, true);
    for (const CompositeSpec& s : composite_catalog())
      for (const CompositeOp& op : instances(rs, s.kind, 400)) {
        bool expand_rejects = false;
        try {
          (void)expand(rs, op, holes);
        } catch (const TopologyError&) {
          expand_rejects = true;
        }
        rejected[s.kind] += expand_rejects ? 1 : 0;
        if (!fails_cheap_precondition(rs, holes, op)) continue;
        ++dropped[s.kind];
        EXPECT_TRUE(expand_rejects) << f.name << ": " << to_string(op)
                                    << " is dropped by the cheap test but expand() accepts it";
      }
  }
  for (CompositeKind k :
       {CompositeKind::collapse_edge, CompositeKind::contract_edge, CompositeKind::join_face,
        CompositeKind::split_edge_and_faces, CompositeKind::flip_edge, CompositeKind::contract_face,
        CompositeKind::remove_center_vertex, CompositeKind::create_pipe,
        CompositeKind::vertex_split, CompositeKind::split_loop, CompositeKind::make_hole,
        CompositeKind::remove_face, CompositeKind::fill_hole, CompositeKind::remove_edge_and_faces,
        CompositeKind::remove_vertex_and_faces})
    EXPECT_GT(dropped[k], 0) << spec_of(k).name << ": the cheap test never dropped an instance";
  // split_face (corners) and the kinds without a cheap test are left to expand()
  EXPECT_EQ(dropped[CompositeKind::split_face], 0);
  EXPECT_GT(rejected[CompositeKind::split_face], 0);
}

TEST(Composites, EveryInstanceUnderTheOtherPolicies) {
  // the same sweep on the smaller fixtures, under the implicit, balanced and hybrid policies
  Tally tally;
  EXPECT_EQ(sweep<ImplicitFaces>(tally, 200, 40), "");
  EXPECT_EQ(sweep<BalancedFaces>(tally, 200, 40), "");
  EXPECT_EQ(sweep<HybridFaces4>(tally, 200, 40), "");
  for (const CompositeSpec& s : composite_catalog())
    EXPECT_GT(tally[s.kind].first, 0) << s.name << " was never applied";
}

/// The counts after `op` on the mesh built by `body`.
Counts counts_after(const std::string& body, const CompositeOp& op) {
  CheckedMesh<LinearFaces> m;
  apply_script(m, parse_ops("topofuzz-ops 1\n" + body, "t").script());
  apply_composite(m, op);
  return counts_of(m.mesh().rotations());
}

std::string known(const std::string& name) {
  for (const KnownMesh& km : known_meshes())
    if (km.name == name) return write_ops(km.script).substr(std::string("topofuzz-ops 1\n").size());
  ADD_FAILURE() << "no known mesh " << name;
  return "";
}

CompositeOp op1(CompositeKind k, Operand a) { return CompositeOp{k, {a, Operand{}}}; }
CompositeOp op2(CompositeKind k, Operand a, Operand b) { return CompositeOp{k, {a, b}}; }

TEST(Composites, KnownAnswers) {
  const std::string tet = known("tetrahedron"), cube = known("cube"), oct = known("octahedron");
  using K = CompositeKind;
  EXPECT_EQ(to_string(counts_after(tet, op1(K::split_edge, Operand::edge(EdgeId{0})))),
            "V=5 E=7 F=4 C=1 G=0");
  EXPECT_EQ(to_string(counts_after(tet, op1(K::collapse_edge, Operand::dart(P(0))))),
            "V=3 E=5 F=4 C=1 G=0");
  EXPECT_EQ(to_string(counts_after(cube, op1(K::add_center_vertex, Operand::dart(P(0))))),
            "V=9 E=16 F=9 C=1 G=0");
  EXPECT_EQ(to_string(counts_after(cube, op1(K::triangulate_face, Operand::dart(P(0))))),
            "V=8 E=13 F=7 C=1 G=0");
  EXPECT_EQ(to_string(counts_after(cube, op1(K::join_face, Operand::edge(EdgeId{0})))),
            "V=8 E=11 F=5 C=1 G=0");
  EXPECT_EQ(
      to_string(counts_after(oct, op1(K::remove_center_vertex, Operand::vertex(VertexId{0})))),
      "V=5 E=8 F=5 C=1 G=0");
  EXPECT_EQ(to_string(counts_after(oct, op1(K::flip_edge, Operand::edge(EdgeId{0})))),
            "V=6 E=12 F=8 C=1 G=0");
  EXPECT_EQ(to_string(counts_after(
                "V\n", op2(K::split_face, Operand::corner(at(0)), Operand::corner(at(0))))),
            "V=1 E=1 F=2 C=1 G=0");
}

/// Applies `ops` in turn to the mesh of `body` with its hole flags; the counts and the number
/// of holes after them.
std::string with_holes(const std::string& body, const std::vector<CompositeOp>& ops) {
  CheckedMesh<LinearFaces> m;
  apply_script(m, parse_ops("topofuzz-ops 1\n" + body, "t").script());
  HoleFlags holes;
  for (const CompositeOp& op : ops) apply_composite(m, op, holes);
  return to_string(counts_of(m.mesh().rotations())) +
         " holes=" + std::to_string(holes.count(m.mesh().rotations()));
}

TEST(Composites, HoleOperatorsKnownAnswers) {
  using K = CompositeKind;
  const std::string tet = known("tetrahedron");
  const Dart f = P(0), g = Dart::minus(EdgeId{0});  // the faces on the two sides of edge 0
  EXPECT_EQ(with_holes(tet, {op1(K::make_hole, Operand::dart(f))}), "V=4 E=6 F=4 C=1 G=0 holes=1");
  EXPECT_EQ(
      with_holes(tet, {op1(K::make_hole, Operand::dart(f)), op1(K::fill_hole, Operand::dart(f))}),
      "V=4 E=6 F=4 C=1 G=0 holes=0");
  EXPECT_EQ(with_holes(tet, {op1(K::remove_face, Operand::dart(f))}),
            "V=4 E=6 F=4 C=1 G=0 holes=1");
  // the second face across edge 0: edge 0 goes, the two holes are one
  EXPECT_EQ(with_holes(tet, {op1(K::remove_face, Operand::dart(f)),
                             op1(K::remove_face, Operand::dart(g))}),
            "V=4 E=5 F=3 C=1 G=0 holes=1");
  // a triangle hole: an edge across it makes a triangle face and a 2-gon hole; through a new
  // vertex, a quadrilateral face and a triangle hole
  CheckedMesh<LinearFaces> scratch;
  apply_script(scratch, parse_ops("topofuzz-ops 1\n" + tet, "t").script());
  const RotationSystem& rs = scratch.mesh().rotations();
  const Dart f2 = rs.phi(rs.phi(f));
  EXPECT_EQ(with_holes(tet, {op1(K::make_hole, Operand::dart(f)),
                             op2(K::add_face_to_border, Operand::dart(f), Operand::dart(f2))}),
            "V=4 E=7 F=5 C=1 G=0 holes=1");
  EXPECT_EQ(
      with_holes(tet, {op1(K::make_hole, Operand::dart(f)),
                       op2(K::add_vertex_and_face_to_border, Operand::dart(f), Operand::dart(f2))}),
      "V=5 E=8 F=5 C=1 G=0 holes=1");
  // both faces of edge 0 at once (OpenMesh's delete_edge), and the three faces at v0
  // (delete_vertex): v0 and its edges go, one triangle and its hole are left
  EXPECT_EQ(with_holes(tet, {op1(K::remove_edge_and_faces, Operand::edge(EdgeId{0}))}),
            "V=4 E=5 F=3 C=1 G=0 holes=1");
  EXPECT_EQ(with_holes(tet, {op1(K::remove_vertex_and_faces, Operand::vertex(VertexId{0}))}),
            "V=3 E=3 F=2 C=1 G=0 holes=1");
  // every face removed: nothing is left
  std::vector<CompositeOp> all;
  for (Index e : {0u, 1u, 2u, 3u, 4u, 5u})
    for (Dart d : {P(e), Dart::minus(EdgeId{e})})
      all.push_back(op1(K::remove_face, Operand::dart(d)));
  CheckedMesh<LinearFaces> m;
  apply_script(m, parse_ops("topofuzz-ops 1\n" + tet, "t").script());
  HoleFlags holes;
  for (const CompositeOp& op : all) {
    const RotationSystem& now = m.mesh().rotations();
    if (!now.has_dart(op.args[0].as_dart()) || holes.is_hole(op.args[0].as_dart())) continue;
    apply_composite(m, op, holes);
  }
  EXPECT_EQ(to_string(counts_of(m.mesh().rotations())), "V=0 E=0 F=0 C=0 G=0");
  // a composite that makes a hole has no version 1 expansion
  EXPECT_THROW((void)expand(rs, op1(K::make_hole, Operand::dart(f))), TopologyError);
  EXPECT_THROW((void)expand(rs, op1(K::fill_hole, Operand::dart(f))), TopologyError);
}

// Hole flags follow the face, not its corners. On a stack of four 2-gons between v0 and v1 every
// face has the same vertex cycle, so only darts tell them apart: make_hole and fill_hole flag
// the operand's face, and collapse_edge, which moves the stack from v0 to v2 (every dart there
// renamed), keeps the hole where it was in v1's rotation. (Found by the combinatorial-map
// adapter, the first whose domain has parallel edges beside a hole.)
TEST(Composites, HoleFlagsFollowTheFaceNotItsCorners) {
  using K = CompositeKind;
  // the stack, a pendant edge 4 from v0 to v2 (the collapse's) and 5 from v1 to v3 (an anchor)
  LinearMesh base;
  Script script;
  auto add = [&](const Op& o) {
    script.push_back(o);
    apply_op(base, o);
  };
  const RotationSystem& rs = base.rotations();
  for (int i = 0; i < 4; ++i) add(Op::create_vertex());
  add(Op::insert_edge(Corner::at_vertex(VertexId{0}), Corner::at_vertex(VertexId{1})));
  for (Index k = 0; k < 3; ++k)  // across the face of k-: a 2-gon more
    add(Op::insert_edge(Corner::after(Dart::plus(EdgeId{k})),
                        Corner::after(rs.phi(Dart::minus(EdgeId{k})).rev())));
  add(Op::insert_edge(Corner::after(Dart::plus(EdgeId{0})), Corner::at_vertex(VertexId{2})));
  add(Op::insert_edge(Corner::after(Dart::minus(EdgeId{0})), Corner::at_vertex(VertexId{3})));
  ASSERT_EQ(to_string(counts_of(rs)), "V=4 E=6 F=4 C=1 G=0");
  // v1's darts in rotation order from the anchor: the face of each is one of the stack's
  auto corners_at_v1 = [](const RotationSystem& r, const HoleFlags& h) {
    std::vector<bool> out;
    Dart d = Dart::plus(EdgeId{5});
    do {
      out.push_back(h.is_hole(d));
      d = r.next(d);
    } while (d != Dart::plus(EdgeId{5}));
    return out;
  };
  std::vector<Dart> faces;  // a dart of each face, leaving v1
  for (Dart d = rs.next(Dart::plus(EdgeId{5})); d != Dart::plus(EdgeId{5}); d = rs.next(d))
    faces.push_back(d);
  ASSERT_EQ(faces.size(), 4u);
  for (Dart h : faces)
    for (Dart b : faces) {
      if (h == b) continue;
      CheckedMesh<LinearFaces> m;
      apply_script(m, script);
      HoleFlags holes;
      apply_composite(m, op1(K::make_hole, Operand::dart(h)), holes);
      apply_composite(m, op1(K::make_hole, Operand::dart(b)), holes);
      for (Dart f : faces) EXPECT_EQ(holes.is_hole(f), f == h || f == b) << to_string(f);
      apply_composite(m, op1(K::fill_hole, Operand::dart(h)), holes);
      for (Dart f : faces) EXPECT_EQ(holes.is_hole(f), f == b) << to_string(f);
      const std::vector<bool> before = corners_at_v1(m.mesh().rotations(), holes);
      apply_composite(m, op1(K::collapse_edge, Operand::dart(Dart::minus(EdgeId{4}))), holes);
      EXPECT_EQ(to_string(counts_of(m.mesh().rotations())), "V=3 E=5 F=4 C=1 G=0");
      EXPECT_EQ(corners_at_v1(m.mesh().rotations(), holes), before) << to_string(b);
    }
}

// remove_edge_and_faces and remove_vertex_and_faces are remove_face on each of their faces in
// turn: on every fixture, holes included, for every edge and every vertex where they apply,
// the faces and their hole flags come out the same.
TEST(Composites, RemovingAnEdgeOrAVertexWithItsFacesIsRemoveFaceRepeated) {
  int compared = 0;
  for (const composite_checks::Fixture& fx : composite_checks::fixtures()) {
    LinearMesh base;
    apply_script(base, fx.script);
    HoleFlags base_holes;
    for (Dart d : fx.holes) base_holes.set_face(base.rotations(), d, true);
    const RotationSystem& rs = base.rotations();
    std::vector<std::pair<CompositeOp, std::vector<Dart>>> cases;  // the op, the darts it removes
    for (Index e = 0; e < rs.edge_id_bound(); ++e)
      if (rs.has_edge(EdgeId{e}))
        cases.push_back({op1(CompositeKind::remove_edge_and_faces, Operand::edge(EdgeId{e})),
                         {Dart::plus(EdgeId{e}), Dart::minus(EdgeId{e})}});
    for (Index v = 0; v < rs.vertex_id_bound(); ++v) {
      if (!rs.has_vertex(VertexId{v}) || rs.is_isolated(VertexId{v})) continue;
      std::vector<Dart> at;
      rs.for_each_dart_at(VertexId{v}, [&](Dart d) { at.push_back(d); });
      cases.push_back(
          {op1(CompositeKind::remove_vertex_and_faces, Operand::vertex(VertexId{v})), at});
    }
    for (const auto& [op, darts] : cases) {
      LinearMesh one = base, each = base;
      HoleFlags one_holes = base_holes, each_holes = base_holes;
      try {
        apply_composite(one, op, one_holes);
      } catch (const TopologyError&) {
        continue;  // every face there a hole already
      }
      for (Dart d : darts) {  // a face already removed is a hole now, or gone with its darts
        if (!each.rotations().has_dart(d) || each_holes.is_hole(d)) continue;
        apply_composite(each, op1(CompositeKind::remove_face, Operand::dart(d)), each_holes);
      }
      EXPECT_EQ(vertex_cycles(one.rotations(), one_holes),
                vertex_cycles(each.rotations(), each_holes))
          << fx.name << ": " << to_string(op);
      EXPECT_EQ(one.rotations().vertex_count(), each.rotations().vertex_count()) << fx.name;
      ++compared;
    }
  }
  EXPECT_GT(compared, 300);
}

TEST(Composites, APipeBetweenTwoFacesOfACubeIsATorusOrAJoin) {
  const std::string cube = known("cube");
  const RotationSystem rs = from_ops(cube);
  // two faces of the cube that share no vertex: opposite faces
  std::vector<Dart> faces;
  std::vector<char> seen(rs.dart_id_bound(), 0);
  for (Index d = 0; d < rs.dart_id_bound(); ++d) {
    if (seen[d]) continue;
    faces.push_back(Dart{d});
    rs.for_each_dart_of_face(Dart{d}, [&](Dart x) { seen[x.value] = 1; });
  }
  auto vertices_of = [&](Dart d) {
    std::vector<Index> v;
    rs.for_each_dart_of_face(d, [&](Dart x) { v.push_back(rs.origin(x).value); });
    std::sort(v.begin(), v.end());
    return v;
  };
  Dart a, b;
  for (Dart x : faces)
    for (Dart y : faces) {
      std::vector<Index> both, vx = vertices_of(x), vy = vertices_of(y);
      std::set_intersection(vx.begin(), vx.end(), vy.begin(), vy.end(), std::back_inserter(both));
      if (x != y && both.empty() && !a.valid()) a = x, b = y;
    }
  ASSERT_TRUE(a.valid());
  EXPECT_EQ(to_string(counts_after(
                cube, op2(CompositeKind::create_pipe, Operand::dart(a), Operand::dart(b)))),
            "V=8 E=16 F=8 C=1 G=1");
  // between the cubes of two components: one component, no handle
  const Script again = parse_ops("topofuzz-ops 1\n" + cube, "t").script();
  const Index shift_v = 8, shift_e = 12;
  CheckedMesh<BalancedFaces> both;
  for (const Op& op : again) apply_op(both, op);
  for (Op op : again) {  // the second cube, its ids shifted
    if (op.kind == OpKind::insert_edge)
      for (Corner* c : {&op.c1, &op.c2})
        *c = c->is_vertex() ? at(c->vertex().value + shift_v)
                            : after(Dart{c->dart().value + 2 * shift_e});
    apply_op(both, op);
  }
  ASSERT_EQ(count_components(both.mesh().rotations()), 2u);
  apply_composite(both,
                  op2(CompositeKind::create_pipe, Operand::dart(P(0)), Operand::dart(P(shift_e))));
  EXPECT_EQ(to_string(counts_of(both.mesh().rotations())), "V=16 E=28 F=14 C=1 G=0");
}

/// Calls fn(fixture name, mesh) for every fixture without holes.
template <class Fn>
void for_each_closed_fixture(Fn fn) {
  for (const composite_checks::Fixture& fx : composite_checks::fixtures()) {
    if (!fx.holes.empty()) continue;
    LinearMesh base;
    apply_script(base, fx.script);
    fn(fx.name, base);
  }
}

// split_vertex is the inverse of collapse_edge: on every fixture without holes, for every pair
// of darts into one vertex, the split followed by collapse_edge on the new edge (k+ leaves the
// old vertex) gives back every face as a vertex cycle, and the split alone adds a vertex and an
// edge and keeps F, C and the genus.
TEST(Composites, SplitVertexThenCollapseIsTheIdentity) {
  int pairs = 0;
  for_each_closed_fixture([&](const std::string& name, const LinearMesh& base) {
    const RotationSystem& rs = base.rotations();
    for (Index v = 0; v < rs.vertex_id_bound(); ++v) {
      if (!rs.has_vertex(VertexId{v}) || rs.is_isolated(VertexId{v})) continue;
      std::vector<Dart> in;
      rs.for_each_dart_at(VertexId{v}, [&](Dart d) { in.push_back(d.rev()); });
      for (Dart d1 : in)
        for (Dart d2 : in) {
          if (d1 == d2) continue;
          LinearMesh m = base;
          const EdgeId k{rs.edge_id_bound()};
          apply_composite(
              m, CompositeOp{CompositeKind::split_vertex, {Operand::dart(d1), Operand::dart(d2)}});
          EXPECT_EQ(m.rotations().vertex_count(), rs.vertex_count() + 1) << name;
          EXPECT_EQ(m.rotations().edge_count(), rs.edge_count() + 1) << name;
          EXPECT_EQ(m.rotations().origin(Dart::plus(k)), VertexId{v}) << name;
          apply_composite(m, CompositeOp{CompositeKind::collapse_edge,
                                         {Operand::dart(Dart::plus(k)), Operand{}}});
          EXPECT_EQ(vertex_cycles(m.rotations()), vertex_cycles(rs))
              << name << ": split_vertex " << to_string(d1) << " " << to_string(d2);
          ++pairs;
        }
    }
  });
  EXPECT_GT(pairs, 200);
}

// vertex_split is contract_edge undone: on every fixture without holes, for every pair of
// darts into one vertex where vertex_split applies, contract_edge on the new edge (k+ leaves
// the old vertex) gives back every face as a vertex cycle; the split adds 1 vertex, 3 edges
// and 2 faces, and the new edge has a triangle on each side.
TEST(Composites, VertexSplitThenContractEdgeIsTheIdentity) {
  int pairs = 0;
  for_each_closed_fixture([&](const std::string& name, const LinearMesh& base) {
    const RotationSystem& rs = base.rotations();
    for (Index v = 0; v < rs.vertex_id_bound(); ++v) {
      if (!rs.has_vertex(VertexId{v}) || rs.is_isolated(VertexId{v})) continue;
      std::vector<Dart> in;
      rs.for_each_dart_at(VertexId{v}, [&](Dart d) { in.push_back(d.rev()); });
      for (Dart d1 : in)
        for (Dart d2 : in) {
          const CompositeOp split{CompositeKind::vertex_split,
                                  {Operand::dart(d1), Operand::dart(d2)}};
          try {
            (void)expand(rs, split);
          } catch (const TopologyError&) {
            continue;  // a self-loop, one face, d1 = d2: checked in PreconditionsAreRejected…
          }
          LinearMesh m = base;
          const EdgeId k{rs.edge_id_bound()};
          apply_composite(m, split);
          const RotationSystem& after = m.rotations();
          EXPECT_EQ(after.vertex_count(), rs.vertex_count() + 1) << name;
          EXPECT_EQ(after.edge_count(), rs.edge_count() + 3) << name;
          EXPECT_EQ(count_faces(after), count_faces(rs) + 2) << name;
          EXPECT_EQ(after.origin(Dart::plus(k)), VertexId{v}) << name;
          for (Dart side : {Dart::plus(k), Dart::minus(k)}) {
            std::size_t degree = 0;
            after.for_each_dart_of_face(side, [&](Dart) { ++degree; });
            EXPECT_EQ(degree, 3u) << name << ": " << to_string(split);
          }
          if (rs.origin(d1) == rs.origin(d2)) continue;  // one third vertex: no contract_edge
          apply_composite(m, CompositeOp{CompositeKind::contract_edge,
                                         {Operand::dart(Dart::plus(k)), Operand{}}});
          EXPECT_EQ(vertex_cycles(m.rotations()), vertex_cycles(rs))
              << name << ": " << to_string(split);
          ++pairs;
        }
    }
  });
  EXPECT_GT(pairs, 200);
}

/// The darts of `rs` one per face, and the vertices of each face (sorted).
std::vector<std::pair<Dart, std::vector<Index>>> faces_with_vertices(const RotationSystem& rs) {
  std::vector<std::pair<Dart, std::vector<Index>>> out;
  std::vector<char> seen(rs.dart_id_bound(), 0);
  for (Index d = 0; d < rs.dart_id_bound(); ++d) {
    if (!rs.has_dart(Dart{d}) || seen[d]) continue;
    std::vector<Index> v;
    rs.for_each_dart_of_face(Dart{d}, [&](Dart x) {
      seen[x.value] = 1;
      v.push_back(rs.origin(x).value);
    });
    std::sort(v.begin(), v.end());
    out.emplace_back(Dart{d}, std::move(v));
  }
  return out;
}

// cut undoes create_pipe: on every fixture without holes, for every pair of faces of one
// degree, the pipe followed by cut on its first rung (edge k, the first new one) gives back
// every face as a vertex cycle, and the counts; the pipe's handle (or join) is gone again.
TEST(Composites, CreatePipeThenCutIsTheIdentity) {
  int pairs = 0;
  for_each_closed_fixture([&](const std::string& name, const LinearMesh& base) {
    const RotationSystem& rs = base.rotations();
    const auto faces = faces_with_vertices(rs);
    for (const auto& [d1, v1] : faces)
      for (const auto& [d2, v2] : faces) {
        if (d1 == d2 || v1.size() != v2.size()) continue;
        LinearMesh m = base;
        const EdgeId k{rs.edge_id_bound()};
        apply_composite(m, op2(CompositeKind::create_pipe, Operand::dart(d1), Operand::dart(d2)));
        apply_composite(m, op1(CompositeKind::cut, Operand::dart(Dart::plus(k))));
        EXPECT_EQ(vertex_cycles(m.rotations()), vertex_cycles(rs))
            << name << ": create_pipe " << to_string(d1) << " " << to_string(d2) << ", cut "
            << to_string(Dart::plus(k));
        EXPECT_EQ(counts_of(m.rotations()), counts_of(rs)) << name;
        ++pairs;
      }
  });
  EXPECT_GT(pairs, 100);
}

// join_loop undoes split_loop (CGAL: "The invariant join_loop(h1, split_loop(h1,h2,h3,g), g)
// returns h1 and keeps the graph unchanged"): on every fixture without holes, for every 3-cycle
// split_loop accepts, the split followed by join_loop of d1 with the dart of the second
// triangle from v' to u' (the copies of target(d1) and origin(d1): the first and third new
// vertices) gives back every face as a vertex cycle. The split itself adds 3 vertices, 3 edges
// and 2 faces.
TEST(Composites, SplitLoopThenJoinLoopIsTheIdentity) {
  int cycles = 0;
  for_each_closed_fixture([&](const std::string& name, const LinearMesh& base) {
    const RotationSystem& rs = base.rotations();
    for (const CompositeOp& op : instances(rs, CompositeKind::split_loop, 100000)) {
      LinearMesh m = base;
      try {
        apply_composite(m, op);
      } catch (const TopologyError&) {
        continue;  // a precondition: checked by the sweep
      }
      const RotationSystem& now = m.rotations();
      EXPECT_EQ(now.vertex_count(), rs.vertex_count() + 3) << name;
      EXPECT_EQ(count_faces(now), count_faces(rs) + 2) << name;
      const VertexId v_copy{rs.vertex_id_bound()}, u_copy{rs.vertex_id_bound() + 2};
      Dart back;
      now.for_each_dart_at(v_copy, [&](Dart x) {
        if (now.target(x) == u_copy && now.phi(now.phi(now.phi(x))) == x) back = x;
      });
      ASSERT_TRUE(back.valid()) << name << ": " << to_string(op);
      apply_composite(m, op2(CompositeKind::join_loop, op.args[0], Operand::dart(back)));
      EXPECT_EQ(vertex_cycles(m.rotations()), vertex_cycles(rs)) << name << ": " << to_string(op);
      ++cycles;
    }
  });
  EXPECT_GT(cycles, 10);
}

TEST(Composites, LoopsFacesAndCutsKnownAnswers) {
  using K = CompositeKind;
  const std::string cube = known("cube");
  const RotationSystem rs = from_ops(cube);
  const auto faces = faces_with_vertices(rs);
  // two opposite faces of the cube (no vertex in common) glued: a torus of four quadrilaterals
  Dart a, b;
  for (const auto& [x, vx] : faces)
    for (const auto& [y, vy] : faces) {
      std::vector<Index> both;
      std::set_intersection(vx.begin(), vx.end(), vy.begin(), vy.end(), std::back_inserter(both));
      if (x != y && both.empty() && !a.valid()) a = x, b = y;
    }
  ASSERT_TRUE(a.valid());
  EXPECT_EQ(to_string(counts_after(cube, op2(K::join_loop, Operand::dart(a), Operand::dart(b)))),
            "V=4 E=8 F=4 C=1 G=1");
  // a belt of the cube (a, a side face, the face opposite a, the opposite side face) cut
  // through its four rungs: the two faces off the belt are left, each sealed by a new face:
  // two spheres of two quadrilaterals
  const Dart belt = rs.phi(a);  // its reverse lies on a side face, its edge is a rung
  EXPECT_EQ(to_string(counts_after(cube, op1(K::cut, Operand::dart(belt.rev())))),
            "V=8 E=8 F=4 C=2 G=0");
  // a face of the cube contracted to a point: a square pyramid
  EXPECT_EQ(to_string(counts_after(cube, op1(K::contract_face, Operand::dart(a)))),
            "V=5 E=8 F=5 C=1 G=0");
  // a 1-gon contracted: its loop goes; a 2-gon sphere contracted: a point-sphere
  EXPECT_EQ(to_string(counts_after("V\nE v0 v0\n", op1(K::contract_face, Operand::dart(P(0))))),
            "V=1 E=0 F=1 C=1 G=0");
  EXPECT_EQ(to_string(counts_after("V\nV\nE v0 v1\nE 0+ 0-\n",
                                   op1(K::contract_face, Operand::dart(P(0))))),
            "V=1 E=0 F=1 C=1 G=0");
  // the torus from one square: its quadrilateral is a ring of one (the rung on both sides):
  // the cut leaves two 1-gons on a sphere
  EXPECT_EQ(to_string(counts_after("V\nE v0 v0\nE 0+ 0-\n", op1(K::cut, Operand::dart(P(0))))),
            "V=1 E=1 F=2 C=1 G=0");
  // the 3x3 triangulated torus cut open along a row (a 3-cycle that bounds no face): a sphere
  for (const composite_checks::Fixture& fx : composite_checks::fixtures()) {
    if (fx.name != "3x3 triangulated torus") continue;
    const std::string body = write_ops(fx.script).substr(std::string("topofuzz-ops 1\n").size());
    const RotationSystem torus = from_ops(body);
    const std::vector<CompositeOp> rows = instances(torus, K::split_loop, 100000);
    int cut_open = 0;
    for (const CompositeOp& op : rows) {
      try {
        (void)expand(torus, op);
      } catch (const TopologyError&) {
        continue;
      }
      EXPECT_EQ(to_string(counts_after(body, op)), "V=12 E=30 F=20 C=1 G=0") << to_string(op);
      ++cut_open;
    }
    EXPECT_GT(cut_open, 0);
  }
  // the 2-to-4 split: on a tetrahedron both sides of an edge are triangles (V E F 4 6 4 to
  // 5 9 6); on the cube the new vertex is joined to the corner two steps along each square
  EXPECT_EQ(to_string(counts_after(known("tetrahedron"),
                                   op1(K::split_edge_and_faces, Operand::edge(EdgeId{0})))),
            "V=5 E=9 F=6 C=1 G=0");
  EXPECT_EQ(to_string(counts_after(cube, op1(K::split_edge_and_faces, Operand::edge(EdgeId{0})))),
            "V=9 E=15 F=8 C=1 G=0");
  // Hoppe's vertex split at a vertex of the octahedron: two triangles more
  {
    const RotationSystem octa = from_ops(known("octahedron"));
    const Dart out = octa.first_dart(VertexId{0});
    const Dart d1 = out.rev(), d2 = octa.next(octa.next(out)).rev();  // two edges apart at v0
    EXPECT_EQ(to_string(counts_after(known("octahedron"),
                                     op2(K::vertex_split, Operand::dart(d1), Operand::dart(d2)))),
              "V=7 E=15 F=10 C=1 G=0");
  }
  // two cubes glued along a face each: one component, no handle
  const Script again = parse_ops("topofuzz-ops 1\n" + cube, "t").script();
  CheckedMesh<BalancedFaces> both;
  for (const Op& op : again) apply_op(both, op);
  for (Op op : again) {  // the second cube, its ids shifted
    if (op.kind == OpKind::insert_edge)
      for (Corner* c : {&op.c1, &op.c2})
        *c = c->is_vertex() ? at(c->vertex().value + 8) : after(Dart{c->dart().value + 24});
    apply_op(both, op);
  }
  apply_composite(both, op2(K::join_loop, Operand::dart(P(0)), Operand::dart(P(12))));
  EXPECT_EQ(to_string(counts_of(both.mesh().rotations())), "V=12 E=20 F=10 C=1 G=0");
}

TEST(Composites, PreconditionsAreRejectedWithTheirReason) {
  using K = CompositeKind;
  struct Case {
    const char* body;
    CompositeOp op;
    const char* reason;
  };
  const Case cases[] = {
      {"V\nE v0 v0\n", op1(K::collapse_edge, Operand::dart(P(0))), "self-loop"},
      {"V\nV\nE v0 v1\n", op1(K::fill_hole, Operand::dart(P(0))), "is not a hole"},
      {"V\nV\nE v0 v1\n",
       op2(K::add_face_to_border, Operand::dart(P(0)), Operand::dart(Dart::minus(EdgeId{0}))),
       "is not a hole"},
      {"V\nV\nE v0 v1\n",
       op2(K::add_vertex_and_face_to_border, Operand::dart(P(0)), Operand::dart(P(0))),
       "both darts are"},
      {"V\nV\nE v0 v1\n", op1(K::join_face, Operand::edge(EdgeId{0})), "same face on both sides"},
      {"V\nV\nE v0 v1\n", op1(K::flip_edge, Operand::edge(EdgeId{0})), "same face on both sides"},
      {"V\nE v0 v0\nE 0- 0-\n", op1(K::flip_edge, Operand::edge(EdgeId{1})), "1-gon"},
      {"V\nE v0 v0\n", op1(K::remove_center_vertex, Operand::vertex(VertexId{0})), "self-loop"},
      {"V\nV\nE v0 v1\nE 0+ 0-\nE 0+ 0+\n",
       op2(K::create_pipe, Operand::dart(P(0)), Operand::dart(M(0))), "degrees"},
      {"V\nV\nE v0 v1\n", op2(K::create_pipe, Operand::dart(P(0)), Operand::dart(M(0))),
       "one face"},
      {"V\nV\n", op2(K::split_face, Operand::corner(at(0)), Operand::corner(at(1))),
       "different faces"},
      {"V\nV\nE v0 v1\nE 0+ 0-\nE 0+ 0+\n",
       op2(K::join_loop, Operand::dart(P(0)), Operand::dart(M(0))), "degrees"},
      {"V\nV\nE v0 v1\nE 0+ 0-\n", op2(K::join_loop, Operand::dart(P(0)), Operand::dart(M(0))),
       "twice"},
      {"V\nV\nV\nE v0 v1\nE 0- v2\nE 1- 0+\n", op1(K::cut, Operand::dart(P(0))),
       "no quadrilateral"},
      {"V\nV\nE v0 v1\n", op1(K::contract_face, Operand::dart(P(0))), "both sides"},
      {"V\nV\nV\nE v0 v1\nE 0- v2\nE 1- 0+\n",
       CompositeOp{K::split_loop, {Operand::dart(P(0)), Operand::dart(P(1)), Operand::dart(P(2))}},
       "six faces"},
      {"V\nV\nV\nE v0 v1\nE 0- v2\nE 1- 0+\n",
       CompositeOp{K::split_loop, {Operand::dart(P(0)), Operand::dart(P(2)), Operand::dart(P(1))}},
       "cycle"},
      {"V\nV\nE v0 v1\nV\nV\nE v2 v3\n",
       op2(K::join_loop, Operand::dart(P(0)), Operand::dart(P(1))), "same face on both sides"},
      {"V\nE v0 v0\nE 0+ 0-\n", op1(K::contract_face, Operand::dart(P(0))), "both sides"},
      {"V\nV\nE v0 v1\n", op1(K::split_edge_and_faces, Operand::edge(EdgeId{0})),
       "same face on both sides"},
      {"V\nV\nE v0 v1\nE 0+ 0-\n", op1(K::split_edge_and_faces, Operand::edge(EdgeId{0})),
       "fewer than three sides"},
      {"V\nE v0 v0\nE 0+ 0-\n", op2(K::vertex_split, Operand::dart(P(0)), Operand::dart(P(1))),
       "self-loop"},
      {"V\nV\nE v0 v1\nV\nE 0- v2\n",
       op2(K::vertex_split, Operand::dart(P(0)), Operand::dart(M(1))), "one face"},
      {"V\nV\nE v0 v1\nV\nE 0- v2\n",
       op2(K::vertex_split, Operand::dart(P(0)), Operand::dart(P(0))), "are one"},
      {"V\n", op1(K::remove_vertex_and_faces, Operand::vertex(VertexId{0})), "isolated"},
  };
  for (const Case& c : cases) {
    const RotationSystem rs = from_ops(c.body);
    try {
      (void)expand(rs, c.op);
      ADD_FAILURE() << to_string(c.op) << " on " << c.body << " was accepted";
    } catch (const TopologyError& e) {
      EXPECT_EQ(e.code(), ErrorCode::precondition_failed) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.reason), std::string::npos) << e.what();
      const std::string head =
          "the precondition of " + std::string(spec_of(c.op.kind).name) + " fails: ";
      EXPECT_EQ(std::string(e.what()).rfind(head, 0), 0u) << e.what();
    }
  }
  // an operand naming nothing: the kernel's own codes
  const RotationSystem rs = from_ops("V\nV\nE v0 v1\n");
  EXPECT_THROW((void)expand(rs, op1(K::split_edge, Operand::edge(EdgeId{7}))), TopologyError);
  try {
    (void)expand(rs, op1(K::split_edge, Operand::edge(EdgeId{7})));
  } catch (const TopologyError& e) {
    EXPECT_EQ(e.code(), ErrorCode::no_such_edge);
  }
}

// ---- the postcondition's rules, each broken alone ---------------------------------------

struct Applied {
  RotationSystem before, after;
  CompositeOp op;
  CompositePrediction p;
};

Applied split_edge_of_the_tetrahedron() {
  Applied a;
  a.before = from_ops(known("tetrahedron"));
  a.op = op1(CompositeKind::split_edge, Operand::edge(EdgeId{0}));
  a.p = predict(a.before, a.op);
  ImplicitMesh m(a.before);
  apply_script(m, expand(a.before, a.op));
  a.after = m.rotations();
  return a;
}

TEST(CompositeRules, TheUnbrokenPredictionHolds) {
  const Applied a = split_edge_of_the_tetrahedron();
  EXPECT_FALSE(check_composite(a.before, a.after, a.op, a.p).has_value());
}

TEST(CompositeRules, Counts) {
  Applied a = split_edge_of_the_tetrahedron();
  a.p.df = 1;
  const Verdict v = check_composite(a.before, a.after, a.op, a.p);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->to_string(),
            "composite/counts: split_edge 0: F went from 4 to 4, predicted change 1");
}

TEST(CompositeRules, Ids) {
  {
    Applied a = split_edge_of_the_tetrahedron();
    a.p.removed_edges.clear();
    const Verdict v = check_composite(a.before, a.after, a.op, a.p);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->to_string(), "composite/ids: split_edge 0: edge 0 was not to be removed");
  }
  {
    Applied a = split_edge_of_the_tetrahedron();
    a.p.new_edges = 1;
    const Verdict v = check_composite(a.before, a.after, a.op, a.p);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->rule, "ids");
    EXPECT_NE(v->message.find("1 new vertices and 2 new edges live, predicted 1 and 1"),
              std::string::npos);
  }
  {
    Applied a = split_edge_of_the_tetrahedron();
    a.p.removed_edges.push_back(EdgeId{1});
    const Verdict v = check_composite(a.before, a.after, a.op, a.p);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->to_string(), "composite/ids: split_edge 0: edge 1 should be gone");
  }
}

TEST(CompositeRules, Faces) {
  Applied a = split_edge_of_the_tetrahedron();
  std::swap(a.p.made_faces[0].vertices[0], a.p.made_faces[0].vertices[1]);
  const Verdict v = check_composite(a.before, a.after, a.op, a.p);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->rule, "faces");
  EXPECT_NE(v->message.find("the faces differ from the prediction: predicted but absent"),
            std::string::npos)
      << v->message;
}

TEST(CompositeRules, ProgramRuns) {
  CheckedMesh<LinearFaces> m;
  apply_script(m, parse_ops("topofuzz-ops 1\n" + known("tetrahedron"), "t").script());
  int calls = 0;
  try {
    HoleFlags holes;
    apply_composite(m, op1(CompositeKind::split_edge, Operand::edge(EdgeId{0})), holes,
                    [&](const Op& o) {
                      if (++calls == 2) throw TopologyError(ErrorCode::no_such_edge, "planted");
                      apply_op(m, o);
                    });
    ADD_FAILURE() << "a program that breaks down was accepted";
  } catch (const OracleFailure& e) {
    EXPECT_EQ(e.violation().to_string(),
              "composite/program_runs: split_edge 0: operator 2 (E 0+ v4) of its program was "
              "rejected: planted");
  }
}

// ---- .ops version 2 ------------------------------------------------------------------------

TEST(CompositeStatements, ReadWriteAndExpand) {
  const std::string text =
      "topofuzz-ops 2\nV\nV\nV\nE v0 v1\nE 0- v2\nE 1- 0+\nsplit_edge 0\nsplit_face 4+ 2+\n"
      "collapse_edge 3+\ncreate_pipe 1+ 1-\n? V=3 E=7 F=4 C=1 G=1\n";
  const OpsProgram p = parse_ops(text, "c.ops");
  ASSERT_EQ(p.statements.size(), 11u);
  EXPECT_TRUE(p.has_composites());
  EXPECT_TRUE(p.statements[6].is_composite);
  EXPECT_FALSE(p.statements[6].is_op());
  EXPECT_EQ(to_string(p.statements[7].composite), "split_face 4+ 2+");
  EXPECT_EQ(write_ops(p), text);
  // script(): each composite replaced by its program, written against the state it meets
  ImplicitMesh by_hand;
  Script expected;
  for (const OpsStatement& st : p.statements) {
    Script s;
    if (st.is_op()) s = {st.op};
    if (st.is_composite) s = expand(by_hand.rotations(), st.composite);
    apply_script(by_hand, s);
    expected.insert(expected.end(), s.begin(), s.end());
  }
  EXPECT_EQ(p.script(), expected);
  EXPECT_EQ(to_string(counts_of(by_hand.rotations())), "V=3 E=7 F=4 C=1 G=1");
  // a composite whose precondition fails: script() names its line
  try {
    (void)parse_ops("topofuzz-ops 2\nV\nV\nE v0 v1\njoin_face 0\n", "c.ops").script();
    ADD_FAILURE() << "accepted";
  } catch (const TopologyError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("line 5: the precondition of join_face fails", 0), 0u)
        << e.what();
  }
}

TEST(CompositeStatements, ErrorsNameTheLine) {
  auto error = [](const std::string& text) {
    try {
      (void)parse_ops(text, "c.ops");
    } catch (const FormatError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error("topofuzz-ops 1\nV\nsplit_edge 0\n"),
            "c.ops:3: 'split_edge' is a composite statement of version 2; the header says "
            "'topofuzz-ops 1'");
  EXPECT_EQ(error("topofuzz-ops 2\nsplit_edge\n"),
            "c.ops:2: missing fields: expected 'split_edge <k>'");
  EXPECT_EQ(error("topofuzz-ops 2\ncreate_pipe 0+ 1- 2+\n"),
            "c.ops:2: extra fields: expected 'create_pipe <k>+|<k>- <k>+|<k>-'");
  EXPECT_EQ(error("topofuzz-ops 2\ncollapse_edge v0\n"),
            "c.ops:2: 'v0' is not a dart (<k>+ or <k>-), as operand 1 of collapse_edge must be");
  EXPECT_NE(error("topofuzz-ops 2\nsplit_edges 0\n").find("unknown statement 'split_edges'"),
            std::string::npos);
}

// ---- RapidCheck: random meshes, random composite instances, every oracle -------------------

RC_GTEST_PROP(CompositeProperties, RandomInstancesKeepEveryOracleLinear,
              (std::uint64_t seed, std::uint8_t length, std::vector<std::uint16_t> picks)) {
  random_instances<LinearFaces>(seed, length, picks);
}

// Stateful: sequences of minimal operators and composites (every closed-surface entry of the
// catalog, drawn among all its instances on the current mesh), every oracle and the composite's
// postcondition after every command; a counterexample shrinks to .ops v2 statements.
RC_GTEST_PROP(CompositeStateful, ImplicitPolicyAgainstTheModel, ()) {
  properties::composite_stateful<ImplicitFaces>();
}
RC_GTEST_PROP(CompositeStateful, LinearPolicyAgainstTheModel, ()) {
  properties::composite_stateful<LinearFaces>();
}
RC_GTEST_PROP(CompositeStateful, HybridThreshold4PolicyAgainstTheModel, ()) {
  properties::composite_stateful<HybridFaces4>();
}

RC_GTEST_PROP(CompositeProperties, RandomInstancesKeepEveryOracleHybrid4,
              (std::uint64_t seed, std::uint8_t length, std::vector<std::uint16_t> picks)) {
  random_instances<HybridFaces4>(seed, length, picks);
}

}  // namespace
}  // namespace topofuzz
