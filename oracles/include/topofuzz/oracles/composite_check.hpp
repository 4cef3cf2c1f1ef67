// The composite operators' postcondition (oracle `composite`): a composite, applied as its
// minimal-operator program, must do what its prediction (composite/composite.hpp) says:
// every count changes as predicted, exactly the predicted ids die and the predicted number
// of new ones live, and the faces are the faces before with the replaced ones swapped for the
// predicted ones, as cyclic vertex sequences. Rules are listed in docs/oracle-rules.md.
#pragma once

#include <utility>

#include "topofuzz/composite/composite.hpp"
#include "topofuzz/kernel/holes.hpp"
#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/violation.hpp"

namespace topofuzz {

/// Checks `after` against the prediction `p` made on `before` for `op`; with hole flags, each
/// face's flag is part of what is compared (a hole and a face with one cycle differ).
Verdict check_composite(const RotationSystem& before, const RotationSystem& after,
                        const CompositeOp& op, const CompositePrediction& p,
                        const HoleFlags& holes_before = HoleFlags{},
                        const HoleFlags& holes_after = HoleFlags{});

/// Applies `op` to `mesh` (a Mesh<P> or CheckedMesh<P>, whose own oracles run after every
/// minimal operator of the program) with the hole flags `holes`, and checks the
/// postcondition, throwing OracleFailure when it does not hold. A failed precondition throws
/// TopologyError before anything is applied. `apply_one(op)` applies one minimal operator and
/// carries the flags (fault injection replaces it). Returns the program that was applied.
/// apply_planned_composite takes the program and the prediction already made on the mesh as
/// it is (by draw_applicable, say), so that expand() and predict() do not run again.
template <class M, class ApplyOne>
Expansion apply_planned_composite(M& mesh, const CompositeOp& op, HoleFlags& holes,
                                  Expansion program, const CompositePrediction& p,
                                  ApplyOne&& apply_one) {
  const RotationSystem before = rotations_of_mesh(mesh);
  const HoleFlags holes_before = holes;
  std::size_t i = 0;  // the operator of the program being applied
  run_program(
      program, holes, [&]() -> const RotationSystem& { return rotations_of_mesh(mesh); },
      [&](const Op& o) {
        try {
          apply_one(o);
        } catch (const TopologyError& e) {  // the program itself is wrong: never a user error
          if (rule_disabled("composite", "program_runs")) throw;
          throw OracleFailure(Violation{"composite", "program_runs",
                                        to_string(op) + ": operator " + std::to_string(i + 1) +
                                            " (" + to_string(o) +
                                            ") of its program was rejected: " + e.what()});
        }
        ++i;
      });
  if (Verdict v = check_composite(before, rotations_of_mesh(mesh), op, p, holes_before, holes))
    throw OracleFailure(*v);
  return program;
}

/// Applies `op` (see apply_planned_composite) after expanding and predicting it.
template <class M, class ApplyOne>
Expansion apply_composite(M& mesh, const CompositeOp& op, HoleFlags& holes, ApplyOne&& apply_one) {
  const RotationSystem& rs = rotations_of_mesh(mesh);
  Expansion program = expand(rs, op, holes);
  const CompositePrediction p = predict(rs, op, holes);
  return apply_planned_composite(mesh, op, holes, std::move(program), p,
                                 std::forward<ApplyOne>(apply_one));
}

/// The same, each operator applied by holes.apply (which carries the flags).
template <class M>
Expansion apply_composite(M& mesh, const CompositeOp& op, HoleFlags& holes) {
  return apply_composite(mesh, op, holes, [&](const Op& o) { holes.apply(mesh, o); });
}

/// The same on a mesh without holes (a composite that makes one marks a flag that is then
/// dropped: use the overload with HoleFlags to keep it).
template <class M>
Expansion apply_composite(M& mesh, const CompositeOp& op) {
  HoleFlags holes;
  return apply_composite(mesh, op, holes);
}

}  // namespace topofuzz
