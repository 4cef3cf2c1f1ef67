// RapidCheck stateful commands with composite operators: sequences that mix the four minimal
// operators (properties.hpp) and compaction with every composite of the catalog that needs no
// hole, against the adjacency-list model. A composite command draws one instance among every
// instance of its kind on the current mesh (composite_checks::instances), runs it on the policy
// under test with
// its own postcondition (apply_composite: the prediction of counts, ids and faces) and then
// every oracle against the model, which applies the composite's minimal-operator program. `show`
// prints a composite as its .ops v2 statement, so a shrunk counterexample reads as .ops text.
// Used by tests/test_composite.cpp.
#pragma once

#include <rapidcheck.h>
#include <rapidcheck/state.h>

#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "topofuzz/fuzz/composite_checks.hpp"
#include "topofuzz/fuzz/properties.hpp"

namespace topofuzz::properties {

/// The model's state, and a reference mesh (linear faces) in step with it: the composites'
/// operands and programs are drawn from it.
struct CompositeState {
  Model model;
  LinearMesh reference;
};

/// A minimal operator applied to the model.
inline void apply_to_model(Model& m, const Op& op) {
  switch (op.kind) {
    case OpKind::create_vertex: m.create_vertex(); break;
    case OpKind::delete_vertex: m.delete_vertex(static_cast<int>(op.vertex.value)); break;
    case OpKind::insert_edge: m.insert_edge(to_gap(op.c1), to_gap(op.c2)); break;
    case OpKind::delete_edge: m.delete_edge(static_cast<int>(op.edge.value)); break;
  }
}

/// A minimal command of properties.hpp on CompositeState: the reference follows the model.
template <class Inner, class P>
struct Minimal : rc::state::Command<CompositeState, Sut<P>> {
  Inner inner;
  explicit Minimal(const CompositeState& s) : inner(make(s)) {}
  static Inner make(const CompositeState& s) {
    if constexpr (std::is_constructible_v<Inner, const Model&>)
      return Inner(s.model);
    else
      return Inner();
  }
  void checkPreconditions(const CompositeState& s) const override {
    inner.checkPreconditions(s.model);
  }
  void apply(CompositeState& s) const override {
    inner.apply(s.model);
    apply_op(s.reference, inner.op());
  }
  void run(const CompositeState& s, Sut<P>& sut) const override { inner.run(s.model, sut); }
  void show(std::ostream& os) const override { inner.show(os); }
};

/// The composites a closed surface (no hole) can take: all but the hole operators.
inline std::vector<CompositeKind> closed_surface_composites() {
  std::vector<CompositeKind> out;
  for (const CompositeSpec& s : composite_catalog())
    if (s.kind < CompositeKind::make_hole) out.push_back(s.kind);
  return out;
}

template <class P>
struct CompositeStep : rc::state::Command<CompositeState, Sut<P>> {
  CompositeOp op;
  explicit CompositeStep(const CompositeState& s) {
    const CompositeKind kind = *rc::gen::elementOf(closed_surface_composites());
    const std::vector<CompositeOp> all =
        composite_checks::instances(s.reference.rotations(), kind, 400);
    RC_PRE(!all.empty());
    op = *rc::gen::elementOf(all);
    checkPreconditions(s);
  }
  /// The operands are live and the composite's preconditions hold (shrinking may have removed
  /// what they name).
  void checkPreconditions(const CompositeState& s) const override {
    bool holds = true;
    try {
      (void)expand(s.reference.rotations(), op);
    } catch (const TopologyError&) {
      holds = false;
    }
    RC_PRE(holds);
  }
  void apply(CompositeState& s) const override {
    for (const Op& o : expand(s.reference.rotations(), op)) {
      apply_to_model(s.model, o);
      apply_op(s.reference, o);
    }
  }
  void run(const CompositeState& s, Sut<P>& sut) const override {
    CompositeState after = s;
    apply(after);
    std::string failure;
    try {
      apply_composite(sut.mesh, op);
    } catch (const OracleFailure& e) {  // its own postcondition
      failure = e.what();
    } catch (const TopologyError& e) {  // a precondition the reference says holds
      failure = e.what();
    }
    if (!failure.empty()) RC_FAIL(to_string(op) + ": " + failure);
    RC_ASSERT(sut.mesh.rotations().edge_id_bound() == after.reference.rotations().edge_id_bound());
    assert_oracles(sut, after.model);
  }
  void show(std::ostream& os) const override { os << to_string(op); }
};

/// Mesh::compact() between composites (Compact of properties.hpp): the model and the
/// reference compact alike (the live ids in their old order), so later composites are drawn
/// on the new ids.
template <class P>
struct CompositeCompact : rc::state::Command<CompositeState, Sut<P>> {
  explicit CompositeCompact(const CompositeState& s) { checkPreconditions(s); }
  void checkPreconditions(const CompositeState& s) const override {
    RC_PRE(Compact<P>::has_dead_id(s.model));
  }
  void apply(CompositeState& s) const override {
    (void)s.model.compact();
    (void)s.reference.compact();
  }
  void run(const CompositeState& s, Sut<P>& sut) const override {
    Compact<P>(s.model).run(s.model, sut);
  }
  void show(std::ostream& os) const override { os << "compact"; }
};

/// The stateful property with composites: random sequences from the empty mesh of the four
/// minimal operators and the composites (a composite as likely as an insertion), a compaction
/// now and then, every oracle and each composite's postcondition after every command.
template <class P>
void composite_stateful() {
  CompositeState initial;
  Sut<P> sut;
  rc::state::check(
      initial, sut,
      rc::state::gen::execOneOfWithArgs<Minimal<CreateVertex<P>, P>, Minimal<CreateVertex<P>, P>,
                                        Minimal<DeleteVertex<P>, P>, Minimal<InsertEdge<P>, P>,
                                        Minimal<InsertEdge<P>, P>, Minimal<InsertEdge<P>, P>,
                                        Minimal<DeleteEdge<P>, P>, CompositeStep<P>,
                                        CompositeStep<P>, CompositeStep<P>, CompositeCompact<P>>());
}

}  // namespace topofuzz::properties
