// RapidCheck stateful commands: the adjacency-list model against a face policy, commands for
// the four operators with corners drawn from the current mesh (isolated vertices, every dart
// gap, same-gap pairs, same-face and different-face pairs). Every command asserts every oracle
// after it runs; preconditions live in checkPreconditions so shrinking stays valid; `show`
// prints each command as an .ops statement, so a shrunk counterexample reads as .ops text.
// Used by tests/test_properties.cpp and by `topofuzz mutants`.
#pragma once

#include <rapidcheck.h>
#include <rapidcheck/state.h>

#include <algorithm>
#include <ostream>
#include <vector>

#include "topofuzz/oracles/checked_mesh.hpp"

namespace topofuzz::properties {

using Model = model::AdjacencyModel;

inline Corner to_corner(const model::Gap& g) {
  if (g.isolated) return Corner::at_vertex(VertexId{static_cast<Index>(g.vertex)});
  const EdgeId e{static_cast<Index>(g.after.edge)};
  return Corner::after(g.after.plus ? Dart::plus(e) : Dart::minus(e));
}

/// Every corner of the model: isolated vertices and the gap after every directed edge.
inline std::vector<model::Gap> corners_of(const Model& m) {
  std::vector<model::Gap> out;
  for (int v = 0; v < m.vertex_bound(); ++v)
    if (m.has_vertex(v) && m.rotation(v).empty()) out.push_back(model::Gap{true, v, {}});
  for (int e = 0; e < m.edge_bound(); ++e)
    if (m.has_edge(e))
      for (bool plus : {true, false}) out.push_back(model::Gap{false, -1, model::End{e, plus}});
  return out;
}

inline bool gap_exists(const Model& m, const model::Gap& g) {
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
  [[nodiscard]] Op op() const { return Op::create_vertex(); }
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
  [[nodiscard]] Op op() const { return Op::delete_vertex(VertexId{static_cast<Index>(v)}); }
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
  [[nodiscard]] Op op() const { return Op::insert_edge(to_corner(a), to_corner(b)); }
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
  [[nodiscard]] Op op() const { return Op::delete_edge(EdgeId{static_cast<Index>(e)}); }
};

/// Mesh::compact(), when some id is dead: the kernel's renaming against the model's own
/// compaction, every face id kept, then every oracle on the renumbered mesh. The commands
/// after it draw the new ids from the compacted model.
template <class P>
struct Compact : rc::state::Command<Model, Sut<P>> {
  explicit Compact(const Model& m) { RC_PRE(has_dead_id(m)); }
  static bool has_dead_id(const Model& m) {
    return m.vertex_bound() != m.vertex_count() || m.edge_bound() != m.edge_count();
  }
  void checkPreconditions(const Model& m) const override { RC_PRE(has_dead_id(m)); }
  void apply(Model& m) const override { (void)m.compact(); }
  void run(const Model& m, Sut<P>& sut) const override {
    Model after = m;
    const Model::Renumbering expected = after.compact();
    FaceIds before;
    if constexpr (P::stores_faces) record_face_ids(sut.mesh.rotations(), sut.mesh.faces(), before);
    const Renaming r = sut.mesh.compact();
    RC_ASSERT(!check_compaction(r, expected, sut.mesh.rotations()).has_value());
    if constexpr (P::stores_faces)
      RC_ASSERT(!check_face_ids_kept(before, r, sut.mesh.faces(), P::name.data()).has_value());
    assert_oracles(sut, after);
  }
  void show(std::ostream& os) const override { os << "compact"; }
};

/// The stateful property: random command sequences from the empty mesh (inserts weighted
/// three times, creations twice), every oracle after every command, a compaction now and then.
template <class P>
void stateful() {
  Model initial;
  Sut<P> sut;
  rc::state::check(initial, sut,
                   rc::state::gen::execOneOfWithArgs<CreateVertex<P>, CreateVertex<P>,
                                                     DeleteVertex<P>, InsertEdge<P>, InsertEdge<P>,
                                                     InsertEdge<P>, DeleteEdge<P>, Compact<P>>());
}

}  // namespace topofuzz::properties
