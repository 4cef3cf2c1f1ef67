// Oracle strength: a negative test for every rule an oracle can report. Each test starts
// from a valid structure, checks that it passes, corrupts exactly one field (or one
// coherent piece, where a single field cannot break one rule alone) and expects the verdict
// to name exactly that oracle and rule. docs/oracle-rules.md lists every rule with the test
// that violates it (rules already broken in test_validators.cpp are referenced there).
//
// The second half pins behaviours no oracle watches: builders keep the polygons' orientation,
// a bulk-built tree policy gets every point-sphere, the .ops id limits, ids at the bound are
// rejected, and which face id survives a DELETEEDGE merge of two faces of equal size.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "test_helpers.hpp"
#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/formats/repair.hpp"
#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/compaction.hpp"
#include "topofuzz/oracles/known_meshes.hpp"

namespace topofuzz {
namespace {

using namespace test_names;

// ---- helpers ------------------------------------------------------------------------------------

std::string describe(const Verdict& v) {
  return v ? v->to_string() : std::string("every rule holds");
}

void expect_violation(const Verdict& v, const std::string& oracle, const std::string& rule,
                      const std::string& names) {
  ASSERT_TRUE(v.has_value()) << "accepted";
  EXPECT_EQ(v->oracle, oracle) << v->to_string();
  EXPECT_EQ(v->rule, rule) << v->to_string();
  if (!names.empty()) {
    EXPECT_NE(v->message.find(names), std::string::npos)
        << "the message does not name '" << names << "': " << v->to_string();
  }
}

/// The verdict names exactly `oracle` and `rule` (and its message contains `names`).
#define EXPECT_VIOLATION(verdict, oracle, rule, names)                \
  do {                                                                \
    SCOPED_TRACE(std::string("expected ") + (oracle) + "/" + (rule)); \
    expect_violation((verdict), (oracle), (rule), (names));           \
  } while (0)

/// The unmodified input passes.
#define EXPECT_HOLDS(verdict)                 \
  do {                                        \
    const Verdict holds_ = (verdict);         \
    EXPECT_FALSE(holds_) << describe(holds_); \
  } while (0)

/// Runs `f` and returns the violation of the OracleFailure it throws (nullopt if none).
template <class F>
Verdict oracle_failure(F&& f) {
  try {
    f();
  } catch (const OracleFailure& e) {
    return e.violation();
  }
  return std::nullopt;
}

/// Calls `f(std::type_identity<P>{})` for every face policy, or for those that store faces.
template <class F>
void for_storing_policies(F&& f) {
  f(std::type_identity<LinearFaces>{});
  f(std::type_identity<BalancedFaces>{});
  f(std::type_identity<HybridFaces>{});
  f(std::type_identity<HybridFaces4>{});
}
template <class F>
void for_every_policy(F&& f) {
  f(std::type_identity<ImplicitFaces>{});
  for_storing_policies(f);
}
template <class P>
std::string policy_name() {
  if constexpr (requires { P::threshold; }) {
    if constexpr (P::threshold > 0)
      return std::string(P::name) + "<" + std::to_string(P::threshold) + ">";
  }
  return std::string(P::name);
}

const Script& cube_script() {
  static const Script s = script_from_rotations(rotations_from_polygons(8, platonic_faces("cube")));
  return s;
}

/// The cube (v0…v7, e0…e11) and the point-sphere v8.
template <class P = ImplicitFaces>
Mesh<P> cube_and_point() {
  Mesh<P> m;
  apply_script(m, cube_script());
  m.create_vertex();
  return m;
}

/// Write access to the kernel's arrays, to corrupt them by hand: RotationSystem hands them
/// out read-only, and from_arrays and the operators only build valid ones. The object
/// itself is not const, so writing through the const_cast is well defined.
struct RawArrays {
  std::vector<Index>& next;
  std::vector<Index>& prev;
  std::vector<Index>& origin;
  std::vector<Index>& first;
  std::vector<Index>& valence;
};
RawArrays raw(RotationSystem& rs) {
  auto writable = [](const std::vector<Index>& v) -> std::vector<Index>& {
    return const_cast<std::vector<Index>&>(v);
  };
  return {writable(rs.raw_next()), writable(rs.raw_prev()), writable(rs.raw_origin()),
          writable(rs.raw_first()), writable(rs.raw_valence())};
}
/// raw_first() of a deleted vertex.
constexpr Index kDeadVertexMark = 0xFFFFFFFEu;

/// Takes dart `d` out of its rotation as DELETEEDGE would (valence, first dart and the
/// neighbours' links kept right) and marks it dead; the edge count is left as it was.
void unlink_dart(RotationSystem& rs, Dart d) {
  RawArrays r = raw(rs);
  const Index p = r.prev[d.value], n = r.next[d.value], v = r.origin[d.value];
  r.next[p] = n;
  r.prev[n] = p;
  --r.valence[v];
  if (r.first[v] == d.value) r.first[v] = n;
  r.next[d.value] = r.prev[d.value] = r.origin[d.value] = kNoIndex;
}

/// Dart `to`, a dead one, takes the place of the live dart `from` in its rotation; `from`
/// dies. The live darts, the valences and every link stay consistent.
void replace_dart(RotationSystem& rs, Dart from, Dart to) {
  RawArrays r = raw(rs);
  const Index p = r.prev[from.value], n = r.next[from.value], v = r.origin[from.value];
  r.origin[to.value] = v;
  r.next[to.value] = n == from.value ? to.value : n;
  r.prev[to.value] = p == from.value ? to.value : p;
  r.next[r.prev[to.value]] = to.value;
  r.prev[r.next[to.value]] = to.value;
  if (r.first[v] == from.value) r.first[v] = to.value;
  r.next[from.value] = r.prev[from.value] = r.origin[from.value] = kNoIndex;
}

/// Moves dart `d` (whose vertex keeps at least one other dart) to vertex `to`, an isolated
/// or a deleted vertex, as its only dart. Every rule still holds but the recorded counts.
void move_dart(RotationSystem& rs, Dart d, Index to) {
  RawArrays r = raw(rs);
  const Index p = r.prev[d.value], n = r.next[d.value], v = r.origin[d.value];
  r.next[p] = n;
  r.prev[n] = p;
  --r.valence[v];
  if (r.first[v] == d.value) r.first[v] = n;
  r.next[d.value] = r.prev[d.value] = d.value;
  r.origin[d.value] = to;
  r.first[to] = d.value;
  r.valence[to] = 1;
}

// ---- check_rotation_system (validity.cpp): a fast pass, then the named pass ---------------------
//
// The named pass runs only when the fast pass failed, so each corruption below breaks its
// rule alone wherever that is possible: then the test also fails if the fast pass stops
// checking that rule. links_are_live never fires alone (docs/oracle-rules.md says why).

RotationSystem cube_rotations() { return cube_and_point().rotations(); }

TEST(RotationSystemRules, TwoDartsPerEdge) {
  {
    // the rule alone: edge 11 is deleted, and its dead 11+ takes the place of 0- (the live
    // darts still number twice the edges)
    ImplicitMesh m = cube_and_point();
    m.delete_edge(EdgeId{11});
    RotationSystem rs = m.rotations();
    EXPECT_HOLDS(check_rotation_system(rs));
    replace_dart(rs, M(0), P(11));
    EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "two_darts_per_edge", "edge 0");
  }
  {
    RotationSystem rs = cube_rotations();
    EXPECT_HOLDS(check_rotation_system(rs));
    unlink_dart(rs, M(0));  // 0- dead, 0+ alive: an odd number of live darts, counts breaks too
    EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "two_darts_per_edge", "edge 0");
  }
}

TEST(RotationSystemRules, OriginIsLive) {
  ImplicitMesh m = cube_and_point();
  m.create_vertex();
  m.delete_vertex(VertexId{9});  // v9: a deleted vertex
  RotationSystem rs = m.rotations();
  EXPECT_HOLDS(check_rotation_system(rs));
  // the vertex of 0+ is deleted while its darts stay; v9 comes back with a dart of the vertex
  // of 0-, so the vertex counts still agree
  move_dart(rs, rs.first_dart(rs.origin(M(0))), 9);
  raw(rs).first[rs.origin(P(0)).value] = kDeadVertexMark;
  EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "origin_is_live", "dart 0+");
}

TEST(RotationSystemRules, LinksAreLive) {
  {
    RotationSystem rs = cube_rotations();
    EXPECT_HOLDS(check_rotation_system(rs));
    raw(rs).next[0] = kNoIndex;  // next(0+) names no dart
    EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "links_are_live", "dart 0+");
  }
  {
    RotationSystem rs = cube_rotations();
    EXPECT_HOLDS(check_rotation_system(rs));
    raw(rs).prev[0] = 999;  // prev(0+) names no dart; next is untouched
    EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "links_are_live", "dart 0+");
  }
}

TEST(RotationSystemRules, PrevInvertsNext) {
  RotationSystem rs = cube_rotations();
  EXPECT_HOLDS(check_rotation_system(rs));
  // v0's rotation is 0+ -> x -> y -> 0+: prev(x) names y, a live dart at the same vertex
  const Dart x = rs.next(P(0)), y = rs.next(x);
  ASSERT_EQ(rs.next(y), P(0));
  raw(rs).prev[x.value] = y.value;
  EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "prev_inverts_next",
                   "prev(next(0+))");
}

// Known gap (a) of the mutation audit: the fast pass must check prev(next(d)) == d itself.
// Only prev is corrupted here, and the fast pass reads prev in that check alone: a fast pass
// that skipped it would return "valid" and never run the named pass.
TEST(RotationSystemRules, FastPassChecksPrevInvertsNext) {
  const RotationSystem valid = cube_rotations();
  // the last live dart, so the damage is not at the first dart either pass looks at
  const Dart last{valid.dart_id_bound() - 1};
  {
    RotationSystem rs = valid;  // prev(last) names another live dart of its vertex
    EXPECT_HOLDS(check_rotation_system(rs));
    raw(rs).prev[last.value] = rs.next(last).value;
    EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "prev_inverts_next", "");
  }
  {
    RotationSystem rs = valid;  // prev(last) names a dart of another vertex
    EXPECT_HOLDS(check_rotation_system(rs));
    raw(rs).prev[last.value] = rs.first_dart(VertexId{rs.origin(last).value == 0 ? 1u : 0u}).value;
    EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "prev_inverts_next", "");
  }
  {
    // prev(last) names no dart: the named pass meets that first at the dart whose next is
    // `last` (a smaller id), before it looks at `last`'s own links
    RotationSystem rs = valid;
    EXPECT_HOLDS(check_rotation_system(rs));
    raw(rs).prev[last.value] = kNoIndex;
    EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "prev_inverts_next", "");
  }
  // swapping two prev entries at one vertex: still a permutation, and still caught
  RotationSystem rs = valid;
  EXPECT_HOLDS(check_rotation_system(rs));
  const Dart a = rs.first_dart(VertexId{3}), b = rs.next(a);
  std::swap(raw(rs).prev[a.value], raw(rs).prev[b.value]);
  EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "prev_inverts_next", "");
}

TEST(RotationSystemRules, RotationStaysAtVertex) {
  RotationSystem rs = cube_rotations();
  EXPECT_HOLDS(check_rotation_system(rs));
  // v0's rotation a1 a2 a3 and v6's b1 b2 b3 exchange a3 and b1: the cycles become
  // (a1 a2 b1) and (b2 b3 a3). Each vertex's first dart still starts a cycle of as many darts
  // as leave it, so one_rotation_per_vertex (which counts) holds; only the origins tell.
  const Dart a1 = rs.first_dart(VertexId{0}), a2 = rs.next(a1), a3 = rs.next(a2);
  const Dart b1 = rs.first_dart(VertexId{6}), b2 = rs.next(b1), b3 = rs.next(b2);
  RawArrays r = raw(rs);
  r.next[a2.value] = b1.value;
  r.next[b1.value] = a1.value;
  r.next[b3.value] = a3.value;
  r.next[a3.value] = b2.value;
  r.prev[b1.value] = a2.value;
  r.prev[a1.value] = b1.value;
  r.prev[a3.value] = b3.value;
  r.prev[b2.value] = a3.value;
  r.first[6] = b2.value;
  EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "rotation_stays_at_vertex",
                   "leaves v");
}

TEST(RotationSystemRules, DartCountAgrees) {
  RotationSystem rs = cube_rotations();
  EXPECT_HOLDS(check_rotation_system(rs));
  unlink_dart(rs, P(0));  // edge 0 unlinked as DELETEEDGE does, the edge count kept
  unlink_dart(rs, M(0));
  EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "counts", "22 darts are live");
}

TEST(RotationSystemRules, VertexCountAgrees) {
  {
    RotationSystem rs = cube_rotations();
    EXPECT_HOLDS(check_rotation_system(rs));
    raw(rs).first[8] = kDeadVertexMark;  // the point-sphere v8 deleted, the counts not lowered
    EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "counts", "vertex counts");
  }
  {
    // the live vertices stay, the isolated ones do not: a dart of v0 moves to the point-sphere
    // v8 as its only dart. A valid rotation system, but the isolated count still says 1.
    RotationSystem rs = cube_rotations();
    EXPECT_HOLDS(check_rotation_system(rs));
    move_dart(rs, rs.first_dart(VertexId{0}), 8);
    EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "counts", "vertex counts");
  }
}

TEST(RotationSystemRules, Valence) {
  RotationSystem rs = cube_rotations();
  EXPECT_HOLDS(check_rotation_system(rs));
  ++raw(rs).valence[0];
  EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "valence", "v0");
}

// every vertex's valence wrong (the only vertex): the fast pass must see it too, not only
// when some other vertex is right (a source mutant of validity.cpp inverted its check)
TEST(RotationSystemRules, ValenceOfTheOnlyVertex) {
  ImplicitMesh m;
  const VertexId v = m.create_vertex();
  m.insert_edge(Corner::at_vertex(v), Corner::at_vertex(v));
  RotationSystem rs = m.rotations();
  EXPECT_HOLDS(check_rotation_system(rs));
  ++raw(rs).valence[0];
  EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "valence", "v0");
}

TEST(RotationSystemRules, IsolatedHasNoDarts) {
  RotationSystem rs = cube_rotations();
  EXPECT_HOLDS(check_rotation_system(rs));
  // v0 claims to be isolated; v8 gets a dart of v1, so the isolated count still agrees
  move_dart(rs, rs.first_dart(VertexId{1}), 8);
  raw(rs).first[0] = kNoIndex;
  EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "isolated_has_no_darts", "v0");
}

TEST(RotationSystemRules, FirstDartAtVertex) {
  RotationSystem rs = cube_rotations();
  EXPECT_HOLDS(check_rotation_system(rs));
  raw(rs).first[0] = rs.first_dart(VertexId{1}).value;  // a dart leaving v1
  EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "first_dart_at_vertex", "v0");
}

TEST(RotationSystemRules, OneRotationPerVertex) {
  RotationSystem rs = cube_rotations();
  EXPECT_HOLDS(check_rotation_system(rs));
  // v0's rotation a -> b -> c -> a becomes two cycles (a) and (b c); prev kept inverse
  const Dart a = rs.first_dart(VertexId{0}), b = rs.next(a), c = rs.next(b);
  RawArrays r = raw(rs);
  r.next[a.value] = r.prev[a.value] = a.value;
  r.next[c.value] = b.value;
  r.prev[b.value] = c.value;
  EXPECT_VIOLATION(check_rotation_system(rs), "rotation_system", "one_rotation_per_vertex", "v0");
}

// ---- validate_adjacency (§4.2.1) ----------------------------------------------------------------

model::AdjacencyLists path_lists() {  // v0 -e0- v1 -e1- v2
  model::AdjacencyModel m;
  for (int i = 0; i < 3; ++i) m.create_vertex();
  m.insert_edge({true, 0, {}}, {true, 1, {}});
  m.insert_edge({false, -1, {0, false}}, {true, 2, {}});
  return m.lists();
}

TEST(AdjacencyRules, EdgeEndsAtAMissingVertex) {
  auto a = path_lists();
  EXPECT_HOLDS(validate_adjacency(a));
  a.lists[2].reset();  // v2 deleted while e1 still ends there
  EXPECT_VIOLATION(validate_adjacency(a), "adjacency", "rule1_two_directed_edges",
                   "missing vertex v2");
}

TEST(AdjacencyRules, ListHoldsADeletedEdge) {
  auto a = path_lists();
  EXPECT_HOLDS(validate_adjacency(a));
  a.ends[1] = {-1, -1};  // e1 deleted while v1 and v2 still list its directed edges
  EXPECT_VIOLATION(validate_adjacency(a), "adjacency", "rule1_two_directed_edges", "missing edge");
}

// ---- e_validity (winged-edge, Fig. 4.2) ---------------------------------------------------------

WingedEdgeTable cube_table() { return to_winged_edge(cube_and_point().rotations()); }

int origin_of(const WingedEdgeTable& t, WingedRef r) {
  return r.at_start ? t.edges[static_cast<std::size_t>(r.edge)].vstart
                    : t.edges[static_cast<std::size_t>(r.edge)].vend;
}
WingedRef& next_of(WingedEdgeTable& t, WingedRef r) {
  auto& e = t.edges[static_cast<std::size_t>(r.edge)];
  return r.at_start ? e.nccw : e.ncw;
}
int& face_of(WingedEdgeTable& t, WingedRef r) {
  auto& e = t.edges[static_cast<std::size_t>(r.edge)];
  return r.at_start ? e.fccw : e.fcw;
}
std::vector<WingedRef> all_refs(const WingedEdgeTable& t) {
  std::vector<WingedRef> refs;
  for (std::size_t e = 0; e < t.edges.size(); ++e)
    for (bool s : {true, false}) refs.push_back(WingedRef{static_cast<int>(e), s});
  return refs;
}

TEST(EValidityRules, ReferencesExist) {
  EXPECT_HOLDS(e_validity(cube_table()));
  {
    auto t = cube_table();
    EXPECT_HOLDS(e_validity(t));
    t.edges[0].ncw = WingedRef{99, true};
    EXPECT_VIOLATION(e_validity(t), "e_validity", "references_exist", "missing edge");
  }
  {
    auto t = cube_table();
    EXPECT_HOLDS(e_validity(t));
    t.edges[0].fcw = t.face_count;
    EXPECT_VIOLATION(e_validity(t), "e_validity", "references_exist", "missing face");
  }
  {
    auto t = cube_table();
    EXPECT_HOLDS(e_validity(t));
    t.vertices[0] = WingedRef{99, true};
    EXPECT_VIOLATION(e_validity(t), "e_validity", "references_exist", "vertex v0");
  }
}

TEST(EValidityRules, OneRotationPerVertexReachedTwice) {
  auto t = cube_table();
  EXPECT_HOLDS(e_validity(t));
  // the rotation traced from e0+ runs e0+ -> x -> y -> x …: a rho, not a cycle
  const WingedRef r0{0, true}, x = next_of(t, r0), y = next_of(t, x);
  ASSERT_TRUE(next_of(t, y) == r0);
  next_of(t, y) = x;
  EXPECT_VIOLATION(e_validity(t), "e_validity", "one_rotation_per_vertex", "reached twice");
}

TEST(EValidityRules, VertexEdge) {
  auto t = cube_table();
  EXPECT_HOLDS(e_validity(t));
  for (WingedRef r : all_refs(t))
    if (origin_of(t, r) != 0) {
      t.vertices[0] = r;  // v0 names a directed edge leaving another vertex
      break;
    }
  EXPECT_VIOLATION(e_validity(t), "e_validity", "vertex_edge", "v0");
}

TEST(EValidityRules, FaceComponents) {
  {
    // every directed edge of one face relabelled with the face of e0+: the walk from e0+
    // closes with fewer directed edges than that face holds
    auto t = cube_table();
    EXPECT_HOLDS(e_validity(t));
    const int a = face_of(t, WingedRef{0, true}), b = (a + 1) % t.face_count;
    for (WingedRef r : all_refs(t))
      if (face_of(t, r) == b) face_of(t, r) = a;
    EXPECT_VIOLATION(e_validity(t), "e_validity", "face_components", "holds 8 directed edges");
  }
  {
    auto t = cube_table();
    EXPECT_HOLDS(e_validity(t));
    ++t.face_count;  // a face no directed edge lies on
    EXPECT_VIOLATION(e_validity(t), "e_validity", "face_components", "has no directed edge");
  }
}

// ---- f_validity (DLFL, Fig. 4.4) ----------------------------------------------------------------

DlflStructure cube_dlfl() { return to_dlfl(cube_and_point().rotations()); }

/// The tetrahedron and two point-spheres, v4 and v5 (faces 4 and 5).
DlflStructure tetrahedron_and_points_dlfl() {
  ImplicitMesh m;
  apply_script(m, script_from_rotations(rotations_from_polygons(4, platonic_faces("tetrahedron"))));
  m.create_vertex();
  m.create_vertex();
  return to_dlfl(m.rotations());
}

TEST(FValidityRules, EdgeNodePointsNowhere) {
  auto d = cube_dlfl();
  EXPECT_HOLDS(f_validity(d));
  d.edges[0][0] = DlflPointer{99, 0};
  EXPECT_VIOLATION(f_validity(d), "f_validity", "edge_has_two_directed_edges", "points nowhere");
}

TEST(FValidityRules, EveryItemIsTheDirectedEdgeItsEdgeNodeNames) {
  {
    // one more item closing face 0: it continues head to tail but names edge 99
    auto d = cube_dlfl();
    EXPECT_HOLDS(f_validity(d));
    auto& b = d.faces[0].boundary;
    b.push_back(DlflItem{99, true, b.front().origin});
    EXPECT_VIOLATION(f_validity(d), "f_validity", "edge_has_two_directed_edges", "missing edge 99");
  }
  {
    // a second copy of face 0's first item closing it: every edge node still points at its
    // own item, but the copy is a directed edge that appears twice
    auto d = cube_dlfl();
    EXPECT_HOLDS(f_validity(d));
    auto& b = d.faces[0].boundary;
    b.push_back(b.front());
    EXPECT_VIOLATION(f_validity(d), "f_validity", "edge_has_two_directed_edges", "appears twice");
  }
}

TEST(FValidityRules, ReferencesExist) {
  auto d = cube_dlfl();
  EXPECT_HOLDS(f_validity(d));
  d.faces[0].boundary[0].origin = 99;
  EXPECT_VIOLATION(f_validity(d), "f_validity", "references_exist", "missing vertex 99");
}

TEST(FValidityRules, VertexListEmpty) {
  auto d = cube_dlfl();
  EXPECT_HOLDS(f_validity(d));
  d.vertices[0].clear();
  EXPECT_VIOLATION(f_validity(d), "f_validity", "vertex_list", "v0 has an empty vertex list");
}

TEST(FValidityRules, PointSphereOwnership) {
  EXPECT_HOLDS(f_validity(tetrahedron_and_points_dlfl()));
  {
    auto d = tetrahedron_and_points_dlfl();
    EXPECT_HOLDS(f_validity(d));
    d.vertices[4].push_back(DlflPointer{5, -1});  // v4 lists two point-sphere faces
    EXPECT_VIOLATION(f_validity(d), "f_validity", "point_sphere", "v4 is isolated");
  }
  {
    auto d = tetrahedron_and_points_dlfl();
    EXPECT_HOLDS(f_validity(d));
    d.faces.push_back(DlflFace{{}, 4});  // a second point-sphere face naming v4
    EXPECT_VIOLATION(f_validity(d), "f_validity", "point_sphere", "does not point back");
  }
}

// ---- validate_half_edge -------------------------------------------------------------------------

HalfEdgeStructure cube_half_edge() { return to_half_edge(cube_and_point().rotations()); }

TEST(HalfEdgeRules, ReferencesExist) {
  EXPECT_HOLDS(validate_half_edge(cube_half_edge()));
  {
    auto h = cube_half_edge();
    EXPECT_HOLDS(validate_half_edge(h));
    h.origin[0] = 99;
    EXPECT_VIOLATION(validate_half_edge(h), "half_edge", "references_exist", "missing vertex 99");
  }
  {
    auto h = cube_half_edge();
    EXPECT_HOLDS(validate_half_edge(h));
    h.face[0] = 99;
    EXPECT_VIOLATION(validate_half_edge(h), "half_edge", "references_exist", "missing face 99");
  }
}

TEST(HalfEdgeRules, FaceIsOneCycleCount) {
  auto h = cube_half_edge();
  EXPECT_HOLDS(validate_half_edge(h));
  for (int& f : h.face)
    if (f == 1) f = 0;  // face 1's half-edges labelled face 0: face 0 holds two cycles
  EXPECT_VIOLATION(validate_half_edge(h), "half_edge", "face_is_one_cycle", "face 0 holds 8");
}

// ---- check_stored_faces (facing_impl.hpp) -------------------------------------------------------

/// A stored-face policy as plain arrays, copied from a real one and then corrupted by hand.
/// With KeepsBoundary it also keeps each face's darts as a sequence (as the DLFL trees do).
template <bool KeepsBoundary>
struct FakeFaces {
  struct Record {
    bool alive = false, point_sphere = false;
    Index degree = 0, rep = kNoIndex;
    std::vector<Dart> sequence;
  };
  std::vector<Index> dart_face, vertex_face;
  std::vector<Record> records;
  std::size_t count = 0;
  std::string internal;  // what internal_problem reports (a tree policy's own bookkeeping)

  [[nodiscard]] std::string internal_problem(const RotationSystem&) const { return internal; }

  [[nodiscard]] std::size_t face_count() const { return count; }
  [[nodiscard]] Index face_id_bound() const { return static_cast<Index>(records.size()); }
  [[nodiscard]] bool has_face(FaceId f) const {
    return f.value < records.size() && records[f.value].alive;
  }
  [[nodiscard]] FaceId face_of(Dart d) const {
    return FaceId{d.value < dart_face.size() ? dart_face[d.value] : kNoIndex};
  }
  [[nodiscard]] FaceId point_sphere_face(VertexId v) const {
    return FaceId{v.value < vertex_face.size() ? vertex_face[v.value] : kNoIndex};
  }
  [[nodiscard]] std::size_t degree(FaceId f) const {
    return has_face(f) ? records[f.value].degree : 0;
  }
  [[nodiscard]] bool is_point_sphere(FaceId f) const {
    return has_face(f) && records[f.value].point_sphere;
  }
  [[nodiscard]] Dart some_dart(FaceId f) const {
    return has_face(f) && !records[f.value].point_sphere ? Dart{records[f.value].rep} : Dart{};
  }
  [[nodiscard]] VertexId point_sphere_vertex(FaceId f) const {
    return is_point_sphere(f) ? VertexId{records[f.value].rep} : VertexId{};
  }
  [[nodiscard]] std::vector<Dart> boundary(const RotationSystem&,
                                           FaceId f) const requires KeepsBoundary {
    return records[f.value].sequence;
  }
};

template <bool KeepsBoundary, class P>
FakeFaces<KeepsBoundary> copy_faces(const RotationSystem& rs, const P& policy) {
  FakeFaces<KeepsBoundary> out;
  for (Index i = 0; i < rs.dart_id_bound(); ++i)
    out.dart_face.push_back(policy.face_of(Dart{i}).value);
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    out.vertex_face.push_back(policy.point_sphere_face(VertexId{v}).value);
  for (Index i = 0; i < policy.face_id_bound(); ++i) {
    const FaceId f{i};
    typename FakeFaces<KeepsBoundary>::Record r;
    r.alive = policy.has_face(f);
    r.point_sphere = policy.is_point_sphere(f);
    r.degree = static_cast<Index>(policy.degree(f));
    r.rep = r.point_sphere ? policy.point_sphere_vertex(f).value : policy.some_dart(f).value;
    if (r.alive && !r.point_sphere)
      rs.for_each_dart_of_face(policy.some_dart(f), [&](Dart d) { r.sequence.push_back(d); });
    out.records.push_back(r);
  }
  out.count = policy.face_count();
  return out;
}

/// The cube and the point-sphere v8 under LinearFaces, its faces copied: `ps` is v8's
/// point-sphere face, `a` < `b` the two smallest polygon face ids.
struct StoredFixture {
  LinearMesh mesh = cube_and_point<LinearFaces>();
  FakeFaces<false> faces = copy_faces<false>(mesh.rotations(), mesh.faces());
  FaceId ps = mesh.faces().point_sphere_face(VertexId{8});
  FaceId a, b;
  StoredFixture() {
    for (Index i = 0; i < faces.face_id_bound() && !b.valid(); ++i) {
      if (!faces.has_face(FaceId{i}) || faces.is_point_sphere(FaceId{i})) continue;
      (a.valid() ? b : a) = FaceId{i};
    }
  }
  [[nodiscard]] const RotationSystem& rs() const { return mesh.rotations(); }
  [[nodiscard]] Verdict check() const { return check_stored_faces(rs(), faces); }
};

TEST(StoredFacesRules, TheCopiesAreValid) {
  const StoredFixture s;
  ASSERT_TRUE(s.ps.valid());
  ASSERT_TRUE(s.b.valid());
  EXPECT_HOLDS(check_stored_faces(s.rs(), s.mesh.faces()));
  EXPECT_HOLDS(s.check());
  EXPECT_HOLDS(check_stored_faces(s.rs(), copy_faces<true>(s.rs(), s.mesh.faces())));
}

TEST(StoredFacesRules, DartHasLiveFace) {
  {
    StoredFixture s;
    EXPECT_HOLDS(s.check());
    s.faces.dart_face[0] = s.faces.face_id_bound();  // a face id that was never allocated
    EXPECT_VIOLATION(s.check(), "stored_faces", "dart_has_live_face", "dead face");
  }
  {
    StoredFixture s;
    EXPECT_HOLDS(s.check());
    s.faces.dart_face[0] = s.ps.value;
    EXPECT_VIOLATION(s.check(), "stored_faces", "dart_has_live_face", "a point-sphere face");
  }
}

TEST(StoredFacesRules, PointSphereIsIsolatedVertex) {
  {
    StoredFixture s;
    EXPECT_HOLDS(s.check());
    s.faces.records[s.ps.value].rep = 0;  // the point-sphere face names v0, which has darts
    EXPECT_VIOLATION(s.check(), "stored_faces", "point_sphere_is_isolated_vertex",
                     "not a live isolated vertex");
  }
  {
    StoredFixture s;
    EXPECT_HOLDS(s.check());
    s.faces.vertex_face[8] = kNoIndex;  // v8 no longer points at its point-sphere face
    EXPECT_VIOLATION(s.check(), "stored_faces", "point_sphere_is_isolated_vertex",
                     "not to its point-sphere");
  }
  {
    StoredFixture s;
    EXPECT_HOLDS(s.check());
    s.faces.records[s.ps.value].alive = false;  // v8's point-sphere face is gone
    --s.faces.count;
    EXPECT_VIOLATION(s.check(), "stored_faces", "point_sphere_is_isolated_vertex",
                     "has no point-sphere face");
  }
  {
    StoredFixture s;
    EXPECT_HOLDS(s.check());
    s.faces.vertex_face[0] = s.ps.value;  // v0 has darts but names a point-sphere face
    EXPECT_VIOLATION(s.check(), "stored_faces", "point_sphere_is_isolated_vertex",
                     "still names point-sphere face");
  }
}

TEST(StoredFacesRules, Degree) {
  {
    StoredFixture s;
    EXPECT_HOLDS(s.check());
    s.faces.records[s.ps.value].degree = 1;
    EXPECT_VIOLATION(s.check(), "stored_faces", "degree", "point-sphere face");
  }
  {
    StoredFixture s;
    EXPECT_HOLDS(s.check());
    s.faces.records[s.a.value].degree = 5;  // a quad recorded as a pentagon
    EXPECT_VIOLATION(s.check(), "stored_faces", "degree", "records degree 5");
  }
}

TEST(StoredFacesRules, RepresentativeOnFace) {
  StoredFixture s;
  EXPECT_HOLDS(s.check());
  s.faces.records[s.a.value].rep = s.faces.records[s.b.value].rep;  // a dart of face b
  EXPECT_VIOLATION(s.check(), "stored_faces", "representative_on_face", "which is not on it");
}

TEST(StoredFacesRules, OneOrbitPerFace) {
  {
    StoredFixture s;  // a dart of face a labelled b: a's boundary walk reaches it
    EXPECT_HOLDS(s.check());
    s.faces.dart_face[s.rs().phi(s.faces.some_dart(s.a)).value] = s.b.value;
    EXPECT_VIOLATION(s.check(), "stored_faces", "one_orbit_per_face", "reaches dart");
  }
  {
    StoredFixture s;  // a dart of face b labelled a: a labels 5 darts, its orbit has 4
    EXPECT_HOLDS(s.check());
    s.faces.dart_face[s.rs().phi(s.faces.some_dart(s.b)).value] = s.a.value;
    EXPECT_VIOLATION(s.check(), "stored_faces", "one_orbit_per_face", "labels 5 darts");
  }
}

TEST(StoredFacesRules, BoundaryOrder) {
  StoredFixture s;
  EXPECT_HOLDS(s.check());
  auto faces = copy_faces<true>(s.rs(), s.mesh.faces());
  auto& seq = faces.records[s.a.value].sequence;
  std::swap(seq[0], seq[1]);
  EXPECT_VIOLATION(check_stored_faces(s.rs(), faces), "stored_faces", "boundary_order",
                   "out of boundary order");
}

TEST(StoredFacesRules, FaceCount) {
  StoredFixture s;
  EXPECT_HOLDS(s.check());
  ++s.faces.count;
  EXPECT_VIOLATION(s.check(), "stored_faces", "face_count", "policy counts 8 faces");
}

TEST(StoredFacesRules, PolicyInternals) {
  StoredFixture s;
  EXPECT_HOLDS(s.check());
  s.faces.internal = "tree node 3+ records size 2, its subtrees hold 0 + 1";
  EXPECT_VIOLATION(s.check(), "stored_faces", "policy_internals", "tree node 3+ records size 2");
}

// The real DLFL trees check their own bookkeeping: a copy of the faces of a mesh, held against
// the mesh after one of its edges was deleted, still labels the edge's dead darts.
template <class P>
void stale_faces_are_reported() {
  Mesh<P> m = cube_and_point<P>();
  const P before = m.faces();
  EXPECT_EQ(before.internal_problem(m.rotations()), "");
  EXPECT_HOLDS(check_stored_faces(m.rotations(), before));
  m.delete_edge(EdgeId{0});
  EXPECT_EQ(m.faces().internal_problem(m.rotations()), "");
  EXPECT_VIOLATION(check_stored_faces(m.rotations(), before), "stored_faces", "policy_internals",
                   "dead dart 0+ keeps a face label or tree links");
}

TEST(StoredFacesRules, PolicyInternalsOfTheRealTrees) {
  stale_faces_are_reported<BalancedFaces>();
  stale_faces_are_reported<HybridFaces4>();
  stale_faces_are_reported<HybridFaces>();
}

}  // namespace

// The test peer TreeFaces befriends: it corrupts what no operator reaches.
struct TreeFacesFaults {
  template <Index T>
  static Index some_root(const TreeFaces<T>& f) {
    for (Index d = 0; d < f.nodes_.size(); ++d)
      if (f.nodes_[d].root_face != kNoIndex) return d;
    return kNoIndex;
  }
  template <Index T>
  static void name_face(TreeFaces<T>& f, Index root, Index face) {
    f.nodes_[root].root_face = face;
  }
  template <Index T>
  static Index face_slots(const TreeFaces<T>& f) {
    return static_cast<Index>(f.faces_.size());
  }
};

namespace {

// A tree root naming a face id at the bound of the face records or past it is reported by
// name, never read out of range (the bound itself is where an off-by-one would read).
TEST(StoredFacesRules, PolicyInternalsOfACorruptTreeRoot) {
  using F = TreeFacesFaults;
  Mesh<BalancedFaces> m = cube_and_point<BalancedFaces>();
  BalancedFaces faces = m.faces();
  const Index root = F::some_root(faces);
  ASSERT_NE(root, kNoIndex);
  const Index slots = F::face_slots(faces);
  const std::string named = "tree root " + to_string(Dart{root}) + " names ";
  F::name_face(faces, root, slots);
  EXPECT_EQ(faces.internal_problem(m.rotations()),
            named + to_string(FaceId{slots}) + ", which does not hold it");
  F::name_face(faces, root, slots + 1);
  EXPECT_EQ(faces.internal_problem(m.rotations()),
            named + to_string(FaceId{slots + 1}) + ", which does not hold it");
}

// Every earlier rule holds and the face sets still differ: v8's point-sphere face is gone and
// v8 names a polygon face instead (point_sphere_is_isolated_vertex only asks for a live face).
TEST(StoredFacesRules, SameFaces) {
  StoredFixture s;
  EXPECT_HOLDS(s.check());
  s.faces.records[s.ps.value].alive = false;
  --s.faces.count;
  s.faces.vertex_face[8] = s.a.value;
  EXPECT_VIOLATION(s.check(), "stored_faces", "same_faces", "only in Facing: point-sphere of v8");
}

// ---- compare_faces and compare_rotations --------------------------------------------------------

// Known gap (b) of the mutation audit: a face on one side only, on either side, is reported.
TEST(CompareFacesRule, AFaceOnOneSideOnly) {
  const FaceSet faces = facing(cube_and_point().rotations());
  EXPECT_HOLDS(compare_faces(faces, faces, "facing", "left", "right"));
  FaceSet more = faces;
  more.push_back(CanonicalFace{{}, 42});  // an extra point-sphere
  std::sort(more.begin(), more.end());
  EXPECT_VIOLATION(compare_faces(faces, more, "facing", "left", "right"), "facing", "same_faces",
                   "only in right: point-sphere of v42");
  EXPECT_VIOLATION(compare_faces(more, faces, "facing", "left", "right"), "facing", "same_faces",
                   "only in left: point-sphere of v42");
  FaceSet fewer(faces.begin() + 1, faces.end());  // one face dropped
  EXPECT_VIOLATION(compare_faces(faces, fewer, "model", "left", "right"), "model", "same_faces",
                   "only in left");
  EXPECT_VIOLATION(compare_faces(fewer, faces, "model", "left", "right"), "model", "same_faces",
                   "only in right");
}

TEST(CompareFacesRule, DuplicatesAndChangedFaces) {
  const FaceSet faces = facing(cube_and_point().rotations());
  FaceSet twice = faces;  // the same face twice on one side
  twice.push_back(faces.back());
  std::sort(twice.begin(), twice.end());
  EXPECT_VIOLATION(compare_faces(faces, twice, "facing", "left", "right"), "facing", "same_faces",
                   "only in right");
  EXPECT_VIOLATION(compare_faces(twice, faces, "facing", "left", "right"), "facing", "same_faces",
                   "only in left");
  FaceSet reversed = faces;  // as many faces, one traced the other way round
  for (auto& f : reversed)
    if (!f.darts.empty()) {
      std::reverse(f.darts.begin(), f.darts.end());
      f = canonical(f.darts);
      break;
    }
  std::sort(reversed.begin(), reversed.end());
  EXPECT_VIOLATION(compare_faces(faces, reversed, "facing", "left", "right"), "facing",
                   "same_faces", "only in left");
}

TEST(CompareRotationsRule, AnyVertexThatDiffers) {
  const RotationSnapshot s = snapshot(cube_and_point().rotations());
  EXPECT_HOLDS(compare_rotations(s, s, "model", "left", "right"));
  {
    RotationSnapshot t = s;  // v0's rotation reversed
    std::reverse(t.rotations[0]->begin(), t.rotations[0]->end());
    std::rotate(t.rotations[0]->begin(),
                std::min_element(t.rotations[0]->begin(), t.rotations[0]->end()),
                t.rotations[0]->end());
    EXPECT_VIOLATION(compare_rotations(s, t, "model", "left", "right"), "model", "same_rotations",
                     "rotation at v0");
  }
  {
    RotationSnapshot t = s;  // an extra point-sphere v9 on one side, either side
    t.rotations.emplace_back(std::vector<Index>{});
    EXPECT_VIOLATION(compare_rotations(s, t, "inverse", "left", "right"), "inverse",
                     "same_rotations", "rotation at v9");
    EXPECT_VIOLATION(compare_rotations(t, s, "inverse", "left", "right"), "inverse",
                     "same_rotations", "rotation at v9");
  }
  {
    RotationSnapshot t = s;  // v8 deleted on one side
    t.rotations[8].reset();
    EXPECT_VIOLATION(compare_rotations(s, t, "model", "left", "right"), "model", "same_rotations",
                     "right has deleted");
  }
}

// ---- check_insert / check_delete (postconditions.cpp) -------------------------------------------

/// Corners on the face of dart d: before d, and two darts further on.
std::pair<Corner, Corner> chord_corners(const RotationSystem& rs, Dart d) {
  return {after(rs.prev(d)), after(rs.prev(rs.phi(rs.phi(d))))};
}

TEST(PostconditionRules, Insert) {
  // a split (a diagonal of a quad) and a merge (a handle between the two faces of edge 0)
  const LinearMesh base = cube_and_point<LinearFaces>();
  const auto split = chord_corners(base.rotations(), P(0));
  const std::pair<Corner, Corner> handle{after(base.rotations().prev(P(0))),
                                         after(base.rotations().prev(M(0)))};
  struct Run {
    LinearMesh mesh;
    InsertPrediction p;
    InsertResult r;
  };
  auto run = [&](std::pair<Corner, Corner> c) {
    Run x{base, {}, {}};
    x.p = predict_insert(x.mesh.rotations(), c.first, c.second);
    x.r = x.mesh.insert_edge(c.first, c.second);
    return x;
  };
  {
    Run x = run(split);
    ASSERT_EQ(x.p.kind, InsertCase::split_face);
    EXPECT_HOLDS(check_insert(x.mesh.rotations(), x.p, x.r));
    x.p.after.F += 1;
    EXPECT_VIOLATION(check_insert(x.mesh.rotations(), x.p, x.r), "postcondition", "counts",
                     "should give");
  }
  {
    Run x = run(split);
    x.r.kind = InsertCase::add_handle;
    EXPECT_VIOLATION(check_insert(x.mesh.rotations(), x.p, x.r), "postcondition", "reported_case",
                     "reported add_handle");
  }
  {
    Run x = run(split);
    x.p.degree1 += 1;
    EXPECT_VIOLATION(check_insert(x.mesh.rotations(), x.p, x.r), "postcondition", "split_degrees",
                     "degree 5");
  }
  {
    Run x = run(handle);
    ASSERT_EQ(x.p.kind, InsertCase::add_handle);
    EXPECT_HOLDS(check_insert(x.mesh.rotations(), x.p, x.r));
    x.p.degree2 += 1;
    EXPECT_VIOLATION(check_insert(x.mesh.rotations(), x.p, x.r), "postcondition", "merge_degree",
                     "into degree 10");
  }
}

TEST(PostconditionRules, Delete) {
  // a merge (edge 0 between two quads) and a split (a pendant edge 12 to v8)
  LinearMesh pendant = cube_and_point<LinearFaces>();
  pendant.insert_edge(after(P(0)), at(8));
  struct Run {
    LinearMesh mesh;
    DeletePrediction p;
    DeleteResult r;
  };
  auto run = [](LinearMesh m, EdgeId e) {
    Run x{std::move(m), {}, {}};
    x.p = predict_delete(x.mesh.rotations(), e);
    x.r = x.mesh.delete_edge(e);
    return x;
  };
  {
    Run x = run(cube_and_point<LinearFaces>(), EdgeId{0});
    ASSERT_EQ(x.p.kind, DeleteCase::merge_faces);
    EXPECT_HOLDS(check_delete(x.mesh.rotations(), x.p, x.r));
    x.p.after.E += 1;
    EXPECT_VIOLATION(check_delete(x.mesh.rotations(), x.p, x.r), "postcondition", "counts",
                     "should give");
  }
  {
    Run x = run(cube_and_point<LinearFaces>(), EdgeId{0});
    x.r.kind = DeleteCase::split_face;
    EXPECT_VIOLATION(check_delete(x.mesh.rotations(), x.p, x.r), "postcondition", "reported_case",
                     "reported split_face");
  }
  {
    Run x = run(cube_and_point<LinearFaces>(), EdgeId{0});
    x.p.degree_plus += 1;
    EXPECT_VIOLATION(check_delete(x.mesh.rotations(), x.p, x.r), "postcondition", "merge_degree",
                     "into degree 6");
  }
  {
    Run x = run(cube_and_point<LinearFaces>(), EdgeId{0});
    // the corner k- left, replaced by a corner on a face the merge did not touch
    const RotationSystem& rs = x.mesh.rotations();
    const Dart on_merged = rs.next(x.r.left_plus.dart());
    for (Index i = 0; i < rs.dart_id_bound(); ++i) {
      const Dart d{i};
      bool same = false;
      rs.for_each_dart_of_face(on_merged, [&](Dart f) { same = same || f == d; });
      if (rs.has_dart(d) && !same) {
        x.r.left_minus = after(rs.prev(d));
        break;
      }
    }
    EXPECT_VIOLATION(check_delete(rs, x.p, x.r), "postcondition", "merge_degree",
                     "corners on different faces");
  }
  {
    Run x = run(pendant, EdgeId{12});
    ASSERT_EQ(x.p.kind, DeleteCase::split_component);
    EXPECT_HOLDS(check_delete(x.mesh.rotations(), x.p, x.r));
    x.p.degree_plus += 1;
    EXPECT_VIOLATION(check_delete(x.mesh.rotations(), x.p, x.r), "postcondition", "split_degrees",
                     "degree 7");
  }
}

// ---- compaction: the kernel's renaming against the model's, face ids kept -----------------------

/// A cube with one edge and one vertex deleted, so that compaction moves ids.
LinearMesh cube_with_gaps() {
  LinearMesh m;
  apply_script(m, cube_script());
  const VertexId gap = m.create_vertex();  // v8 goes, v9 stays
  (void)m.create_vertex();
  m.delete_vertex(gap);
  m.delete_edge(EdgeId{3});
  return m;
}

TEST(CompactionRules, SameRenaming) {
  LinearMesh m = cube_with_gaps();
  model::AdjacencyModel model;
  for (Index v = 0; v < m.rotations().vertex_id_bound(); ++v) (void)model.create_vertex();
  // the model's renumbering of the same ids, built by hand: the live ones 0, 1, … in order
  model::AdjacencyModel::Renumbering expected;
  int next = 0;
  for (Index e = 0; e < m.rotations().edge_id_bound(); ++e)
    expected.edge.push_back(m.rotations().has_edge(EdgeId{e}) ? next++ : -1);
  next = 0;
  for (Index v = 0; v < m.rotations().vertex_id_bound(); ++v)
    expected.vertex.push_back(m.rotations().has_vertex(VertexId{v}) ? next++ : -1);
  const Renaming r = m.compact();
  EXPECT_EQ(check_compaction(r, expected, m.rotations()), std::nullopt);
  model::AdjacencyModel::Renumbering edited = expected;
  std::swap(edited.edge[5], edited.edge[6]);
  EXPECT_VIOLATION(check_compaction(r, edited, m.rotations()), "compaction", "same_renaming",
                   "edge 5");
  edited = expected;
  edited.vertex.push_back(-1);  // one id more in the model than in the kernel
  EXPECT_VIOLATION(check_compaction(r, edited, m.rotations()), "compaction", "same_renaming",
                   "vertex v10 to no entry in the kernel, to dead");
}

TEST(CompactionRules, DenseIds) {
  LinearMesh m = cube_with_gaps();
  const Renaming r = m.compact();
  model::AdjacencyModel::Renumbering same;
  for (Index v : r.vertex) same.vertex.push_back(v == kNoIndex ? -1 : static_cast<int>(v));
  for (Index e : r.edge) same.edge.push_back(e == kNoIndex ? -1 : static_cast<int>(e));
  EXPECT_EQ(check_compaction(r, same, m.rotations()), std::nullopt);
  LinearMesh gaps = cube_with_gaps();  // not compacted: its bounds pass its live counts
  EXPECT_VIOLATION(check_compaction(r, same, gaps.rotations()), "compaction", "dense_ids",
                   "id bounds are 10 vertices and 12 edges for 9 and 11 live ones");
}

TEST(CompactionRules, FaceIdsKept) {
  LinearMesh m = cube_with_gaps();
  FaceIds before;
  record_face_ids(m.rotations(), m.faces(), before);
  const Renaming r = m.compact();
  EXPECT_EQ(check_face_ids_kept(before, r, m.faces(), "linear"), std::nullopt);
  FaceIds edited = before;
  Index d = 0;
  while (edited.of_dart[d] == kNoIndex) ++d;
  edited.of_dart[d] += 1;  // the record says the dart was on another face
  EXPECT_VIOLATION(check_face_ids_kept(edited, r, m.faces(), "linear"), "compaction",
                   "face_ids_kept", "dart " + to_string(Dart{d}));
  edited = before;
  edited.count += 1;
  EXPECT_VIOLATION(check_face_ids_kept(edited, r, m.faces(), "linear"), "compaction",
                   "face_ids_kept", "face count");
}

// ---- CheckedMesh: the lockstep rules, the inverse operators, the queries ------------------------

/// A stand-in kernel for CheckedMesh: Mesh<RogueKernel> (below) forwards to a real
/// ImplicitMesh and misbehaves in one way at a time, as a buggy kernel could.
struct RogueKernel {
  static constexpr bool stores_faces = false;
};
enum class Fault {
  none,
  reject_valid_insert,       // INSERTEDGE throws TopologyError on a valid call
  change_then_reject,        // INSERTEDGE changes the mesh, then throws TopologyError
  accept_vertex_with_darts,  // DELETEVERTEX of a vertex with darts returns as if it worked
  wrong_edge_id,             // INSERTEDGE reports the id after the new edge's
  delete_keeps_edge,         // DELETEEDGE returns without removing the edge
  swap_left_corners,         // DELETEEDGE reports left_plus and left_minus swapped
  miscount_faces,            // face_count() is one too many
};
Fault rogue_fault = Fault::none;

/// Sets the fault for one scope.
struct FaultScope {
  explicit FaultScope(Fault f) { rogue_fault = f; }
  ~FaultScope() { rogue_fault = Fault::none; }
  FaultScope(const FaultScope&) = delete;
  FaultScope& operator=(const FaultScope&) = delete;
};

}  // namespace

// CheckedMesh<P> drives Mesh<P>; this explicit specialization is the only way to hand it a
// kernel that misbehaves without a mutation build.
template <>
class Mesh<RogueKernel> {
 public:
  VertexId create_vertex() { return real_.create_vertex(); }
  void delete_vertex(VertexId v) {
    const RotationSystem& rs = real_.rotations();
    if (rogue_fault == Fault::accept_vertex_with_darts && rs.has_vertex(v) && !rs.is_isolated(v))
      return;
    real_.delete_vertex(v);
  }
  InsertResult insert_edge(Corner c1, Corner c2) {
    if (rogue_fault == Fault::reject_valid_insert)
      throw TopologyError(ErrorCode::no_such_edge, "rogue: a valid INSERTEDGE rejected");
    if (rogue_fault == Fault::change_then_reject) {
      ++scribbled_;
      throw TopologyError(ErrorCode::no_such_edge, "rogue: rejected after a change");
    }
    InsertResult r = real_.insert_edge(c1, c2);
    if (rogue_fault == Fault::wrong_edge_id) r.edge = EdgeId{r.edge.value + 1};
    return r;
  }
  DeleteResult delete_edge(EdgeId e) {
    if (rogue_fault == Fault::delete_keeps_edge) {
      real_.rotations().require_edge(e);
      return DeleteResult{DeleteCase::unknown, Corner{}, Corner{}};
    }
    DeleteResult r = real_.delete_edge(e);
    if (rogue_fault == Fault::swap_left_corners) std::swap(r.left_plus, r.left_minus);
    return r;
  }
  [[nodiscard]] const RotationSystem& rotations() const { return real_.rotations(); }
  [[nodiscard]] std::size_t vertex_count() const { return real_.vertex_count(); }
  [[nodiscard]] std::size_t edge_count() const { return real_.edge_count(); }
  [[nodiscard]] std::size_t face_count() const {
    return real_.face_count() + (rogue_fault == Fault::miscount_faces ? 1 : 0);
  }
  [[nodiscard]] std::size_t component_count() const { return real_.component_count(); }
  bool operator==(const Mesh&) const = default;

 private:
  ImplicitMesh real_;
  int scribbled_ = 0;
};

namespace {

using RogueMesh = CheckedMesh<RogueKernel>;

TEST(LockstepRules, TheStandInKernelIsValidWithoutAFault) {
  RogueMesh m;
  apply_script(m, cube_script());
  m.create_vertex();
  m.insert_edge(after(P(0)), at(8));
  m.delete_edge(EdgeId{12});
  m.delete_edge(EdgeId{0});
  m.delete_vertex(VertexId{8});
  EXPECT_NO_THROW(m.check_now());
}

TEST(LockstepRules, RejectionChangesNothing) {
  RogueMesh m;
  m.create_vertex();
  m.create_vertex();
  const FaultScope fault(Fault::change_then_reject);
  EXPECT_VIOLATION(oracle_failure([&] { m.insert_edge(at(0), at(1)); }), "lockstep",
                   "rejection_changes_nothing", "changed the mesh");
}

TEST(LockstepRules, SameVerdict) {
  {
    RogueMesh m;  // the kernel rejects what the model accepts
    m.create_vertex();
    m.create_vertex();
    const FaultScope fault(Fault::reject_valid_insert);
    EXPECT_VIOLATION(oracle_failure([&] { m.insert_edge(at(0), at(1)); }), "lockstep",
                     "same_verdict", "the adjacency model accepted it");
  }
  {
    RogueMesh m;  // the kernel accepts what the model rejects
    m.create_vertex();
    m.create_vertex();
    m.insert_edge(at(0), at(1));
    const FaultScope fault(Fault::accept_vertex_with_darts);
    EXPECT_VIOLATION(oracle_failure([&] { m.delete_vertex(VertexId{0}); }), "lockstep",
                     "same_verdict", "the adjacency model rejected it");
  }
}

TEST(LockstepRules, SameIds) {
  RogueMesh m;
  m.create_vertex();
  m.create_vertex();
  const FaultScope fault(Fault::wrong_edge_id);
  EXPECT_VIOLATION(oracle_failure([&] { m.insert_edge(at(0), at(1)); }), "lockstep", "same_ids",
                   "made edge 1 in the kernel, 0 in the model");
}

TEST(LockstepRules, InverseOfInsert) {
  RogueMesh m;
  apply_script(m, cube_script());
  const FaultScope fault(Fault::delete_keeps_edge);  // the undoing DELETEEDGE does nothing
  const auto chord = chord_corners(m.mesh().rotations(), P(0));
  EXPECT_VIOLATION(oracle_failure([&] { m.insert_edge(chord.first, chord.second); }), "inverse",
                   "same_rotations", "after it and DELETEEDGE");
}

TEST(LockstepRules, InverseOfDelete) {
  RogueMesh m;
  apply_script(m, cube_script());
  const FaultScope fault(Fault::swap_left_corners);  // re-inserted, edge 0 comes back reversed
  EXPECT_VIOLATION(oracle_failure([&] { m.delete_edge(EdgeId{0}); }), "inverse", "same_rotations",
                   "after it and INSERTEDGE at its corners");
}

TEST(CheckEverythingRules, QueriesAgree) {
  RogueMesh m;
  apply_script(m, cube_script());
  EXPECT_NO_THROW(m.check_now());
  const FaultScope fault(Fault::miscount_faces);
  EXPECT_VIOLATION(oracle_failure([&] { m.create_vertex(); }), "counts", "queries_agree", "F=8");
}

TEST(CheckEverythingRules, ModelHasTheSameRotations) {
  // a star at v0: the kernel puts edge 2 after 0+, the model after 1+
  LinearMesh mesh;
  model::AdjacencyModel same, other;
  for (int i = 0; i < 4; ++i) {
    mesh.create_vertex();
    same.create_vertex();
    other.create_vertex();
  }
  mesh.insert_edge(at(0), at(1));
  mesh.insert_edge(after(P(0)), at(2));
  mesh.insert_edge(after(P(0)), at(3));
  for (auto* m : {&same, &other}) {
    m->insert_edge(to_gap(at(0)), to_gap(at(1)));
    m->insert_edge(to_gap(after(P(0))), to_gap(at(2)));
  }
  same.insert_edge(to_gap(after(P(0))), to_gap(at(3)));
  other.insert_edge(to_gap(after(P(1))), to_gap(at(3)));
  EXPECT_HOLDS(check_everything(mesh, same));
  EXPECT_VIOLATION(check_everything(mesh, other), "model", "same_rotations", "rotation at v0");
}

// ====== behaviours no oracle watches =============================================================

// ---- every builder keeps the polygons' orientation ----------------------------------------------

struct PolygonMesh {
  std::string name;
  Index vertices;
  std::vector<std::vector<Index>> polygons;
};

std::vector<PolygonMesh> polygon_meshes() {
  auto open_cube = platonic_faces("cube");
  open_cube.erase(open_cube.begin() + 1);  // without {4 5 6 7}: one boundary loop
  return {{"tetrahedron", 4, platonic_faces("tetrahedron")},
          {"cube", 8, platonic_faces("cube")},
          {"open cube", 8, open_cube},
          {"two triangles sharing an edge and an unused vertex", 5, {{0, 1, 2}, {0, 2, 3}}}};
}

/// A vertex cycle as text, rotated to its lexicographically smallest rotation, e.g. "(0 3 2 1)".
std::string cycle_text(std::vector<Index> cycle) {
  std::vector<Index> best = cycle;
  for (std::size_t k = 1; k < cycle.size(); ++k) {
    std::rotate(cycle.begin(), cycle.begin() + 1, cycle.end());
    best = std::min(best, cycle);
  }
  std::string s = "(";
  for (std::size_t i = 0; i < best.size(); ++i) s += (i ? " " : "") + std::to_string(best[i]);
  return s + ")";
}
std::string point_text(Index v) { return "point-sphere v" + std::to_string(v); }

/// The boundary loops of an oriented polygon list, each as the hole face that closes it: the
/// reverses of the directed edges used once, chained head to tail.
std::vector<std::vector<Index>> hole_faces(const std::vector<std::vector<Index>>& polygons) {
  std::map<std::pair<Index, Index>, int> used;
  for (const auto& f : polygons)
    for (std::size_t i = 0; i < f.size(); ++i) ++used[{f[i], f[(i + 1) % f.size()]}];
  std::map<Index, Index> hole_next;  // hole dart b->a, keyed by b
  for (const auto& entry : used) {
    const auto [a, b] = entry.first;
    if (!used.count({b, a})) hole_next[b] = a;
  }
  std::vector<std::vector<Index>> holes;
  while (!hole_next.empty()) {
    std::vector<Index> loop;
    for (Index v = hole_next.begin()->first; hole_next.count(v);) {
      loop.push_back(v);
      const Index w = hole_next[v];
      hole_next.erase(v);
      v = w;
    }
    holes.push_back(loop);
  }
  return holes;
}

/// Every face the mesh must have: each polygon with its own cyclic order, each boundary loop
/// reversed, a point-sphere for each vertex no polygon uses.
std::vector<std::string> expected_faces(const PolygonMesh& pm) {
  std::vector<std::string> out;
  std::vector<bool> used(pm.vertices, false);
  for (const auto& f : pm.polygons) {
    out.push_back(cycle_text(f));
    for (Index v : f) used[v] = true;
  }
  for (const auto& h : hole_faces(pm.polygons)) out.push_back(cycle_text(h));
  for (Index v = 0; v < pm.vertices; ++v)
    if (!used[v]) out.push_back(point_text(v));
  std::sort(out.begin(), out.end());
  return out;
}

/// The faces algorithm Facing traces, as vertex cycles.
std::vector<std::string> traced_faces(const RotationSystem& rs) {
  std::vector<std::string> out;
  for (const CanonicalFace& f : facing(rs)) {
    if (f.darts.empty()) {
      out.push_back(point_text(f.point_sphere));
      continue;
    }
    std::vector<Index> cycle;
    for (Index d : f.darts) cycle.push_back(rs.origin(Dart{d}).value);
    out.push_back(cycle_text(cycle));
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The faces a storing policy holds, each read from its own record (the tree policies'
/// sequence, the linear policy's representative followed along phi).
template <class P>
std::vector<std::string> stored_faces(const Mesh<P>& m) {
  const RotationSystem& rs = m.rotations();
  std::vector<std::string> out;
  for (Index i = 0; i < m.faces().face_id_bound(); ++i) {
    const FaceId f{i};
    if (!m.faces().has_face(f)) continue;
    if (m.faces().is_point_sphere(f)) {
      out.push_back(point_text(m.faces().point_sphere_vertex(f).value));
      continue;
    }
    std::vector<Dart> darts;
    if constexpr (requires { m.faces().boundary(rs, f); })
      darts = m.faces().boundary(rs, f);
    else
      rs.for_each_dart_of_face(m.faces().some_dart(f), [&](Dart d) { darts.push_back(d); });
    std::vector<Index> cycle;
    for (Dart d : darts) cycle.push_back(rs.origin(d).value);
    out.push_back(cycle_text(cycle));
  }
  std::sort(out.begin(), out.end());
  return out;
}

Soup soup_of(const PolygonMesh& pm) {
  Soup s;
  s.format = "off";
  s.positions.assign(pm.vertices, {0, 0, 0});
  for (const auto& f : pm.polygons) {
    s.faces.emplace_back(f.begin(), f.end());
    s.face_lines.push_back(static_cast<int>(s.faces.size()) + 2);
  }
  return s;
}

RotationSystem from_target(const RotationTarget& t) {
  std::vector<Index> origin(2 * std::size_t{t.edge_count}, kNoIndex), next(origin.size(), kNoIndex);
  for (Index v = 0; v < t.rotation.size(); ++v) {
    const auto& rot = t.rotation[v];
    for (std::size_t i = 0; i < rot.size(); ++i) {
      origin[rot[i].value] = v;
      next[rot[i].value] = rot[(i + 1) % rot.size()].value;
    }
  }
  return RotationSystem::from_arrays(static_cast<Index>(t.rotation.size()), origin, next);
}

RotationSystem from_script(const Script& s) {
  ImplicitMesh m;
  apply_script(m, s);
  return m.rotations();
}

TEST(BuilderOrientation, EveryBuilderKeepsEachPolygonsCyclicOrder) {
  for (const PolygonMesh& pm : polygon_meshes()) {
    SCOPED_TRACE(pm.name);
    const auto expected = expected_faces(pm);
    const Soup soup = soup_of(pm);
    const SoupManifold strict = analyse_soup(soup);
    ASSERT_TRUE(strict.valid);
    // rotations_from_polygons reads closed polygon lists only: close each loop with its hole
    auto closed = pm.polygons;
    for (const auto& h : hole_faces(pm.polygons)) closed.push_back(h);
    const RotationTarget target = rotations_from_polygons(pm.vertices, closed);

    const std::vector<std::pair<std::string, RotationSystem>> built = {
        {"bulk_build", bulk_build(strict)},
        {"operator_build_script", from_script(operator_build_script(strict))},
        {"rotations_from_polygons + script_from_rotations",
         from_script(script_from_rotations(target))},
        {"rotations_from_polygons + from_arrays", from_target(target)},
        {"the chapter-9 reader (repair_soup)", from_script(repair_soup(soup).script)},
    };
    for (const auto& builder : built) {
      SCOPED_TRACE(builder.first);
      const RotationSystem& rs = builder.second;
      EXPECT_EQ(traced_faces(rs), expected);
      for_every_policy([&](auto tag) {
        using Policy = typename decltype(tag)::type;
        SCOPED_TRACE("Mesh<" + policy_name<Policy>() + ">(RotationSystem)");
        const Mesh<Policy> m(rs);
        EXPECT_EQ(traced_faces(m.rotations()), expected);
        EXPECT_EQ(m.face_count(), expected.size());
        if constexpr (Policy::stores_faces) {
          EXPECT_EQ(stored_faces(m), expected);
          EXPECT_HOLDS(check_stored_faces(m.rotations(), m.faces()));
        }
      });
    }
  }
}

// ---- a bulk-built policy gets a point-sphere for every isolated vertex --------------------------

TEST(PolicyRebuild, EveryPointSphereWhereverItsVertexIs) {
  // two triangles of opposite orientation on three vertices are a sphere of 2 faces; the
  // fourth vertex is a point-sphere: 3 faces, with the unused vertex first, middle or last
  for (Index unused : {0u, 1u, 2u, 3u}) {
    SCOPED_TRACE("unused vertex v" + std::to_string(unused));
    std::vector<Index> tri;
    for (Index v = 0; v < 4; ++v)
      if (v != unused) tri.push_back(v);
    const RotationSystem rs = from_target(
        rotations_from_polygons(4, {{tri[0], tri[1], tri[2]}, {tri[0], tri[2], tri[1]}}));
    ASSERT_EQ(count_faces(rs), 3u);
    for_storing_policies([&](auto tag) {
      using Policy = typename decltype(tag)::type;
      SCOPED_TRACE(policy_name<Policy>());
      const Mesh<Policy> m(rs);
      EXPECT_EQ(m.face_count(), 3u);
      EXPECT_TRUE(m.faces().is_point_sphere(m.faces().point_sphere_face(VertexId{unused})));
      EXPECT_HOLDS(check_stored_faces(m.rotations(), m.faces()));
    });
  }
  // the first and the last vertex both unused: 4 faces
  const RotationSystem rs = from_target(rotations_from_polygons(5, {{1, 2, 3}, {1, 3, 2}}));
  for_storing_policies([&](auto tag) {
    using Policy = typename decltype(tag)::type;
    SCOPED_TRACE(policy_name<Policy>());
    const Mesh<Policy> m(rs);
    EXPECT_EQ(m.face_count(), 4u);
    EXPECT_HOLDS(check_stored_faces(m.rotations(), m.faces()));
  });
}

// ---- the .ops id limits (formats/src/ops.cpp) ---------------------------------------------------

/// The line of the FormatError `text` raises, after checking the message names it.
int rejected_at(const std::string& ops) {
  try {
    parse_ops(ops, "t.ops");
  } catch (const FormatError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("t.ops:" + std::to_string(e.line()) + ": ", 0), 0u)
        << e.what();
    return e.line();
  }
  ADD_FAILURE() << "accepted: " << ops;
  return -1;
}

/// The one operator of `ops`.
Op only_op(const std::string& ops) {
  try {
    const auto p = parse_ops(ops, "t.ops");
    EXPECT_EQ(p.statements.size(), 1u) << ops;
    return p.statements.empty() ? Op{} : p.statements.front().op;
  } catch (const FormatError& e) {
    ADD_FAILURE() << "rejected: " << e.what();
    return Op{};
  }
}

// Vertex ids stop below 0xFFFFFFFE (the kernel's mark of a deleted vertex, and kNoIndex
// above it); edge ids below 2^31 - 1, so that dart 2k+1 stays below kNoIndex.
constexpr Index kLargestVertex = 4294967293u;  // 0xFFFFFFFD
constexpr Index kLargestEdge = 2147483646u;    // 0x7FFFFFFE

TEST(OpsIdLimits, TheLargestIdsParse) {
  const std::string h = "topofuzz-ops 1\n";
  EXPECT_EQ(only_op(h + "X v4294967293\n"), Op::delete_vertex(VertexId{kLargestVertex}));
  EXPECT_EQ(only_op(h + "E v4294967293 v0\n"),
            Op::insert_edge(Corner::at_vertex(VertexId{kLargestVertex}), at(0)));
  EXPECT_EQ(only_op(h + "D 2147483646\n"), Op::delete_edge(EdgeId{kLargestEdge}));
  EXPECT_EQ(only_op(h + "E 2147483646- v0\n"), Op::insert_edge(after(M(kLargestEdge)), at(0)));
  EXPECT_EQ(only_op(h + "E v0 2147483646+\n"), Op::insert_edge(at(0), after(P(kLargestEdge))));
  EXPECT_EQ(Dart::minus(EdgeId{kLargestEdge}).value, 0xFFFFFFFDu);  // below kNoIndex
  const auto holes = parse_ops("topofuzz-ops 2\nH 2147483646-\n", "t.ops");
  ASSERT_EQ(holes.statements.size(), 1u);
  EXPECT_EQ(holes.statements[0].hole_dart, M(kLargestEdge));
}

TEST(OpsIdLimits, OneMoreIsRejectedNamingTheLine) {
  const std::string h = "topofuzz-ops 1\nV\n";  // the bad statement is on line 3
  EXPECT_EQ(rejected_at(h + "X v4294967294\n"), 3);
  EXPECT_EQ(rejected_at(h + "X v4294967295\n"), 3);
  EXPECT_EQ(rejected_at(h + "E v4294967294 v0\n"), 3);
  EXPECT_EQ(rejected_at(h + "E v0 v4294967294\n"), 3);
  EXPECT_EQ(rejected_at(h + "D 2147483647\n"), 3);
  EXPECT_EQ(rejected_at(h + "E 2147483647- v0\n"), 3);
  EXPECT_EQ(rejected_at(h + "E 2147483647+ v0\n"), 3);
  EXPECT_EQ(rejected_at(h + "E v0 2147483647-\n"), 3);
  EXPECT_EQ(rejected_at("topofuzz-ops 2\nV\nH 2147483647+\n"), 3);
  try {
    parse_ops(h + "D 2147483647\n", "t.ops");
  } catch (const FormatError& e) {
    EXPECT_NE(e.message().find("2147483647"), std::string::npos) << e.what();
  }
}

TEST(OpsIdLimits, TheLargestIdsRoundTrip) {
  EXPECT_EQ(to_string(Op::insert_edge(after(M(kLargestEdge)), at(0))), "E 2147483646- v0");
  const std::string ops =
      "topofuzz-ops 1\nX v4294967293\nE 2147483646- v4294967293\nE 2147483646+ 2147483646-\n"
      "D 2147483646\n";
  const OpsProgram p = parse_ops(ops, "t.ops");
  ASSERT_EQ(p.statements.size(), 4u);
  EXPECT_EQ(write_ops(p), ops);
  const OpsProgram q = parse_ops(write_ops(p), "t.ops");
  EXPECT_EQ(q.version, p.version);
  EXPECT_EQ(q.statements, p.statements);
  EXPECT_EQ(parse_ops(write_ops(p.script()), "t.ops").script(), p.script());
}

// ---- ids exactly at the bound are rejected ------------------------------------------------------

TEST(IdBound, DeletingAtTheBoundIsRejectedUnderEveryPolicy) {
  for_every_policy([](auto tag) {
    using Policy = typename decltype(tag)::type;
    SCOPED_TRACE(policy_name<Policy>());
    Mesh<Policy> m = cube_and_point<Policy>();
    m.delete_edge(EdgeId{3});  // a dead id below the bound too
    const RotationSystem& rs = m.rotations();
    ASSERT_EQ(rs.edge_id_bound(), 12u);
    ASSERT_EQ(rs.vertex_id_bound(), 9u);
    auto expect_rejected = [&](ErrorCode code, const std::string& what, auto&& call) {
      const Mesh<Policy> before = m;
      try {
        call();
        ADD_FAILURE() << what << " was accepted";
      } catch (const TopologyError& e) {
        EXPECT_EQ(error_code_name(e.code()), error_code_name(code)) << what << ": " << e.what();
      }
      EXPECT_TRUE(m == before) << what << " changed the mesh";
    };
    const EdgeId edge_bound{rs.edge_id_bound()};
    const VertexId vertex_bound{rs.vertex_id_bound()};
    const Dart dart_bound{rs.dart_id_bound()};
    expect_rejected(ErrorCode::no_such_edge, "D at edge_id_bound",
                    [&] { m.delete_edge(edge_bound); });
    expect_rejected(ErrorCode::no_such_vertex, "X at vertex_id_bound",
                    [&] { m.delete_vertex(vertex_bound); });
    expect_rejected(ErrorCode::no_such_edge, "E after dart_id_bound, first",
                    [&] { m.insert_edge(after(dart_bound), after(P(0))); });
    expect_rejected(ErrorCode::no_such_edge, "E after dart_id_bound, second",
                    [&] { m.insert_edge(after(P(0)), after(dart_bound)); });
    expect_rejected(ErrorCode::no_such_vertex, "E at vertex_id_bound",
                    [&] { m.insert_edge(Corner::at_vertex(vertex_bound), at(8)); });
    // the last ids below the bound are fine
    EXPECT_NO_THROW(m.insert_edge(after(Dart{rs.dart_id_bound() - 1}), at(8)));
    EXPECT_NO_THROW(m.delete_edge(EdgeId{rs.edge_id_bound() - 1}));
    EXPECT_NO_THROW(m.delete_vertex(VertexId{rs.vertex_id_bound() - 1}));
  });
}

// ---- which face id survives a DELETEEDGE merge --------------------------------------------------

// linear_faces.hpp: "the larger side keeps the face id (on a tie: … for DELETEEDGE … the face
// of k+ on a merge)"; tree_faces.hpp: the tree policies follow the same rules.
TEST(FaceIdentity, DeleteMergeKeepsTheLargerFaceAndOnATieTheFaceOfKPlus) {
  for_storing_policies([](auto tag) {
    using Policy = typename decltype(tag)::type;
    SCOPED_TRACE(policy_name<Policy>());
    // a tie on every cube edge: two quads
    bool plus_id_smaller = false, plus_id_larger = false;
    for (Index k = 0; k < 12; ++k) {
      Mesh<Policy> m = cube_and_point<Policy>();
      const FaceId fp = m.faces().face_of(P(k)), fm = m.faces().face_of(M(k));
      ASSERT_NE(fp.value, fm.value);
      ASSERT_EQ(m.faces().degree(fp), m.faces().degree(fm));
      (fp < fm ? plus_id_smaller : plus_id_larger) = true;
      const DeleteResult r = m.delete_edge(EdgeId{k});
      ASSERT_EQ(r.kind, DeleteCase::merge_faces);
      EXPECT_EQ(m.faces().face_of(m.rotations().next(r.left_plus.dart())).value, fp.value)
          << "edge " << k;
      EXPECT_FALSE(m.faces().has_face(fm)) << "edge " << k;
      EXPECT_EQ(m.faces().degree(fp), 6u) << "edge " << k;
      EXPECT_HOLDS(check_stored_faces(m.rotations(), m.faces()));
    }
    EXPECT_TRUE(plus_id_smaller && plus_id_larger)
        << "the ties do not tell the k+ rule from an id order";
    // no tie: a diagonal makes one side a triangle; the quad keeps its id, on either side
    for (bool cut_plus_side : {false, true}) {
      Mesh<Policy> m = cube_and_point<Policy>();
      const Dart cut = cut_plus_side ? P(0) : M(0), kept = cut.rev();
      const auto chord = chord_corners(m.rotations(), cut);
      m.insert_edge(chord.first, chord.second);
      const FaceId triangle = m.faces().face_of(cut), quad = m.faces().face_of(kept);
      ASSERT_EQ(m.faces().degree(triangle), 3u);
      ASSERT_EQ(m.faces().degree(quad), 4u);
      const DeleteResult r = m.delete_edge(EdgeId{0});
      EXPECT_EQ(m.faces().face_of(m.rotations().next(r.left_plus.dart())).value, quad.value);
      EXPECT_FALSE(m.faces().has_face(triangle));
      EXPECT_EQ(m.faces().degree(quad), 5u);
    }
  });
}

}  // namespace
// A point-sphere face has no boundary darts in a policy that keeps boundaries (a source
// mutant of tree_faces.cpp that survived the suite walked one)
TEST(PolicyRebuild, APointSphereHasAnEmptyBoundary) {
  BalancedMesh m;
  const VertexId a = m.create_vertex(), b = m.create_vertex();
  m.create_vertex();
  m.insert_edge(Corner::at_vertex(a), Corner::at_vertex(b));
  const FaceId ps = m.faces().point_sphere_face(VertexId{2});
  ASSERT_TRUE(ps.valid());
  EXPECT_TRUE(m.faces().boundary(m.rotations(), ps).empty());
  const FaceId edge_face = m.faces().face_of(Dart::plus(EdgeId{0}));
  EXPECT_EQ(m.faces().boundary(m.rotations(), edge_face).size(), 2u);
  // ids that name no face: nothing, never a read past the records
  EXPECT_TRUE(m.faces().boundary(m.rotations(), FaceId{}).empty());
  EXPECT_TRUE(m.faces().boundary(m.rotations(), FaceId{m.faces().face_id_bound()}).empty());
}

}  // namespace topofuzz
