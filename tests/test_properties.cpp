// RapidCheck properties. Stateful: the adjacency-list model against each face policy, with
// commands for the four operators whose corners are drawn from the current mesh (isolated
// vertices, every dart gap, same-gap pairs, same-face and different-face pairs); every command
// asserts every oracle after it runs, and preconditions live in checkPreconditions so that
// shrinking stays valid. A failure prints RapidCheck's RC_PARAMS reproduce string and the
// shrunk command sequence, which reads as .ops statements.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>
#include <rapidcheck/state.h>

#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/fuzz/random_ops.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"

namespace topofuzz {
namespace {

using Model = model::AdjacencyModel;

Corner to_corner(const model::Gap& g) {
  if (g.isolated) return Corner::at_vertex(VertexId{static_cast<Index>(g.vertex)});
  const EdgeId e{static_cast<Index>(g.after.edge)};
  return Corner::after(g.after.plus ? Dart::plus(e) : Dart::minus(e));
}

/// Every corner of the model: isolated vertices and the gap after every directed edge.
std::vector<model::Gap> corners_of(const Model& m) {
  std::vector<model::Gap> out;
  for (int v = 0; v < m.vertex_bound(); ++v)
    if (m.has_vertex(v) && m.rotation(v).empty()) out.push_back(model::Gap{true, v, {}});
  for (int e = 0; e < m.edge_bound(); ++e)
    if (m.has_edge(e))
      for (bool plus : {true, false}) out.push_back(model::Gap{false, -1, model::End{e, plus}});
  return out;
}

bool gap_exists(const Model& m, const model::Gap& g) {
  if (g.isolated) return m.has_vertex(g.vertex) && m.rotation(g.vertex).empty();
  return m.has_edge(g.after.edge);
}

/// The system under test: a kernel mesh under policy P.
template <class P>
struct Sut {
  Mesh<P> mesh;
};

template <class P>
void assert_oracles(const Sut<P>& sut, const Model& expected) {
  const auto verdict = check_everything(sut.mesh, expected);
  RC_ASSERT(!verdict.has_value());
}

template <class P>
struct CreateVertex : rc::state::Command<Model, Sut<P>> {
  void apply(Model& m) const override { m.create_vertex(); }
  void run(const Model& m, Sut<P>& sut) const override {
    Model after = m;
    apply(after);
    RC_ASSERT(sut.mesh.create_vertex() == VertexId{static_cast<Index>(after.vertex_bound() - 1)});
    assert_oracles(sut, after);
  }
  void show(std::ostream& os) const override { os << "V"; }
};

template <class P>
struct DeleteVertex : rc::state::Command<Model, Sut<P>> {
  int v;
  explicit DeleteVertex(const Model& m) {
    std::vector<int> isolated;
    for (int i = 0; i < m.vertex_bound(); ++i)
      if (m.has_vertex(i) && m.rotation(i).empty()) isolated.push_back(i);
    RC_PRE(!isolated.empty());
    v = *rc::gen::elementOf(isolated);
  }
  void checkPreconditions(const Model& m) const override {
    RC_PRE(m.has_vertex(v) && m.rotation(v).empty());
  }
  void apply(Model& m) const override { m.delete_vertex(v); }
  void run(const Model& m, Sut<P>& sut) const override {
    Model after = m;
    apply(after);
    sut.mesh.delete_vertex(VertexId{static_cast<Index>(v)});
    assert_oracles(sut, after);
  }
  void show(std::ostream& os) const override { os << "X v" << v; }
};

template <class P>
struct InsertEdge : rc::state::Command<Model, Sut<P>> {
  model::Gap a, b;
  explicit InsertEdge(const Model& m) {
    const auto corners = corners_of(m);
    RC_PRE(!corners.empty());
    a = *rc::gen::elementOf(corners);
    switch (*rc::gen::inRange(0, 3)) {
      case 0: b = a; break;  // the same gap
      case 1: {              // a corner on the same face, some steps along it
        b = a;
        if (!a.isolated) {
          model::End x = m.next(a.after);  // on a's face
          for (int k = *rc::gen::inRange(0, 8); k > 0; --k) x = m.next(model::End{x.edge, !x.plus});
          // the corner before x lies on x's face: after the directed edge before x at its origin
          const auto& rot = m.rotation(m.origin(x));
          const auto it = std::find(rot.begin(), rot.end(), x);
          const auto pos = static_cast<std::size_t>(it - rot.begin());
          b = model::Gap{false, -1, rot[(pos + rot.size() - 1) % rot.size()]};
        }
        break;
      }
      default: b = *rc::gen::elementOf(corners);
    }
  }
  void checkPreconditions(const Model& m) const override {
    RC_PRE(gap_exists(m, a) && gap_exists(m, b));
  }
  void apply(Model& m) const override { m.insert_edge(a, b); }
  void run(const Model& m, Sut<P>& sut) const override {
    Model after = m;
    apply(after);
    const auto prediction = predict_insert(sut.mesh.rotations(), to_corner(a), to_corner(b));
    const auto r = sut.mesh.insert_edge(to_corner(a), to_corner(b));
    RC_ASSERT(static_cast<int>(r.edge.value) == after.edge_bound() - 1);
    RC_ASSERT(!check_insert(sut.mesh.rotations(), prediction, r).has_value());
    assert_oracles(sut, after);
  }
  void show(std::ostream& os) const override {
    os << "E " << to_string(to_corner(a)) << " " << to_string(to_corner(b));
  }
};

template <class P>
struct DeleteEdge : rc::state::Command<Model, Sut<P>> {
  int e;
  explicit DeleteEdge(const Model& m) {
    std::vector<int> edges;
    for (int i = 0; i < m.edge_bound(); ++i)
      if (m.has_edge(i)) edges.push_back(i);
    RC_PRE(!edges.empty());
    e = *rc::gen::elementOf(edges);
  }
  void checkPreconditions(const Model& m) const override { RC_PRE(m.has_edge(e)); }
  void apply(Model& m) const override { m.delete_edge(e); }
  void run(const Model& m, Sut<P>& sut) const override {
    Model after = m;
    apply(after);
    const auto prediction = predict_delete(sut.mesh.rotations(), EdgeId{static_cast<Index>(e)});
    const auto r = sut.mesh.delete_edge(EdgeId{static_cast<Index>(e)});
    RC_ASSERT(!check_delete(sut.mesh.rotations(), prediction, r).has_value());
    assert_oracles(sut, after);
  }
  void show(std::ostream& os) const override { os << "D " << e; }
};

template <class P>
void stateful() {
  Model initial;
  Sut<P> sut;
  rc::state::check(initial, sut,
                   rc::state::gen::execOneOfWithArgs<CreateVertex<P>, CreateVertex<P>, DeleteVertex<P>,
                                                     InsertEdge<P>, InsertEdge<P>, InsertEdge<P>,
                                                     DeleteEdge<P>>());
}

RC_GTEST_PROP(Stateful, ImplicitPolicyAgainstTheModel, ()) { stateful<ImplicitFaces>(); }
RC_GTEST_PROP(Stateful, LinearPolicyAgainstTheModel, ()) { stateful<LinearFaces>(); }

// ---- properties beyond single steps -----------------------------------------------------

/// A random mesh from a generated seed and length (RandomOps, valid operators only), with
/// at least one edge.
LinearMesh random_mesh(std::uint64_t seed, int length) {
  gen::RandomOps ops(seed);
  LinearMesh m;
  for (int i = 0; i < length; ++i) {
    bool invalid = false;
    const Op op = ops.next(m.rotations(), &invalid);
    if (!invalid) apply_op(m, op);
  }
  if (m.edge_count() == 0) {
    const VertexId v = m.create_vertex();
    m.insert_edge(Corner::at_vertex(v), Corner::at_vertex(v));
  }
  return m;
}

RC_GTEST_PROP(Properties, InsertThenDeleteRestores, (std::uint64_t seed, std::uint8_t length, std::uint16_t pick)) {
  LinearMesh m = random_mesh(seed, length);
  std::vector<Corner> corners;
  const auto& rs = m.rotations();
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.is_isolated(VertexId{v})) corners.push_back(Corner::at_vertex(VertexId{v}));
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d})) corners.push_back(Corner::after(Dart{d}));
  RC_PRE(!corners.empty());
  const auto before = snapshot(rs);
  const Corner a = corners[pick % corners.size()], b = corners[(pick / 7u) % corners.size()];
  const EdgeId e = m.insert_edge(a, b).edge;
  m.delete_edge(e);
  RC_ASSERT(snapshot(m.rotations()) == before);
}

RC_GTEST_PROP(Properties, DeleteThenReinsertAtTheRecordedCornersRestores,
              (std::uint64_t seed, std::uint8_t length, std::uint16_t pick)) {
  LinearMesh m = random_mesh(seed, length);
  std::vector<EdgeId> edges;
  for (Index e = 0; e < m.rotations().edge_id_bound(); ++e)
    if (m.rotations().has_edge(EdgeId{e})) edges.push_back(EdgeId{e});
  const EdgeId e = edges[pick % edges.size()];
  const RotationSystem& rs = m.rotations();
  const Dart p = Dart::plus(e), q = Dart::minus(e);
  const bool reversed_loop = rs.origin(p) == rs.origin(q) && rs.next(q) == p && rs.valence(rs.origin(p)) > 2;
  const auto before = snapshot(rs);
  const auto left = m.delete_edge(e);
  const EdgeId again = m.insert_edge(left.left_plus, left.left_minus).edge;
  RC_ASSERT(rename_edge(snapshot(m.rotations()), again.value, e.value, reversed_loop) == before);
}

RC_GTEST_PROP(Properties, BulkAndOperatorOnlyBuildersAgree, (std::uint64_t seed, std::uint8_t length)) {
  const LinearMesh m = random_mesh(seed, length);
  const RotationTarget target = rotation_target(m.rotations());
  std::vector<Index> origin(2 * std::size_t{target.edge_count}), next(origin.size());
  for (Index v = 0; v < target.rotation.size(); ++v) {
    const auto& rot = target.rotation[v];
    for (std::size_t i = 0; i < rot.size(); ++i) {
      origin[rot[i].value] = v;
      next[rot[i].value] = rot[(i + 1) % rot.size()].value;
    }
  }
  const RotationSystem bulk =
      RotationSystem::from_arrays(static_cast<Index>(target.rotation.size()), origin, next);
  std::vector<Index> reversed;
  ImplicitMesh ops;
  apply_script(ops, script_from_rotations(target, &reversed));
  RotationSnapshot expected = snapshot(bulk);
  for (Index k : reversed) expected = rename_edge(expected, k, k, true);
  RC_ASSERT(snapshot(ops.rotations()) == expected);
}

RC_GTEST_PROP(Properties, OpsWriteReadRoundTrip, (std::uint64_t seed, std::uint8_t length)) {
  gen::RandomOps ops(seed);
  LinearMesh m;
  Script script;
  for (int i = 0; i < length; ++i) {
    bool invalid = false;
    const Op op = ops.next(m.rotations(), &invalid);
    if (!invalid) apply_op(m, op);
    // invalid statements round-trip too, as long as .ops can name their ids
    const bool nameable = op.kind == OpKind::delete_vertex ? op.vertex.valid()
                          : op.kind == OpKind::delete_edge ? op.edge.valid()
                          : op.kind == OpKind::insert_edge
                              ? (op.c1.is_vertex() ? op.c1.vertex().valid() : op.c1.dart().valid()) &&
                                    (op.c2.is_vertex() ? op.c2.vertex().valid() : op.c2.dart().valid())
                              : true;
    if (nameable) script.push_back(op);
  }
  RC_ASSERT(parse_ops(write_ops(script), "p.ops").script() == script);
}

RC_GTEST_PROP(Properties, GenusNeverNegativeEulerIntegral, (std::uint64_t seed, std::uint8_t length)) {
  const LinearMesh m = random_mesh(seed, length);
  const EulerSummary s = euler_summary(m.rotations());
  RC_ASSERT(!check_euler(s).has_value());
  for (const auto& c : s.components) {
    RC_ASSERT(c.genus >= 0);
    RC_ASSERT((2 - c.chi) % 2 == 0);
  }
}

}  // namespace
}  // namespace topofuzz
