// The composite operators' postcondition (oracle `composite`): a composite, applied as its
// minimal-operator program, must do what its prediction (composite/composite.hpp) says:
// every count changes as predicted, exactly the predicted ids die and the predicted number
// of new ones live, and the faces are the faces before with the replaced ones swapped for the
// predicted ones, as cyclic vertex sequences. Rules are listed in docs/oracle-rules.md.
#pragma once

#include "topofuzz/composite/composite.hpp"
#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/violation.hpp"

namespace topofuzz {

/// Checks `after` against the prediction `p` made on `before` for `op`.
Verdict check_composite(const RotationSystem& before, const RotationSystem& after,
                        const CompositeOp& op, const CompositePrediction& p);

/// The rotation system of a Mesh or a CheckedMesh.
template <class M>
const RotationSystem& rotations_of_mesh(const M& mesh) {
  if constexpr (requires { mesh.mesh().rotations(); })
    return mesh.mesh().rotations();
  else
    return mesh.rotations();
}

/// Applies `op` to `mesh` (a Mesh<P> or CheckedMesh<P>, whose own oracles run after every
/// minimal operator of the program) and checks the postcondition, throwing OracleFailure when
/// it does not hold. A failed precondition throws TopologyError before anything is applied.
/// `apply_one(op)` applies one minimal operator (to carry hole flags along, say). Returns the
/// program that was applied.
template <class M, class ApplyOne>
Script apply_composite(M& mesh, const CompositeOp& op, ApplyOne&& apply_one) {
  const RotationSystem& rs = rotations_of_mesh(mesh);
  Script program = expand(rs, op);
  const CompositePrediction p = predict(rs, op);
  const RotationSystem before = rs;
  for (std::size_t i = 0; i < program.size(); ++i) {
    try {
      apply_one(program[i]);
    } catch (const TopologyError& e) {  // the program itself is wrong: never a user error
      if (rule_disabled("composite", "program_runs")) throw;
      throw OracleFailure(Violation{"composite", "program_runs",
                                    to_string(op) + ": operator " + std::to_string(i + 1) + " (" +
                                        to_string(program[i]) +
                                        ") of its program was rejected: " + e.what()});
    }
  }
  if (Verdict v = check_composite(before, rotations_of_mesh(mesh), op, p)) throw OracleFailure(*v);
  return program;
}

template <class M>
Script apply_composite(M& mesh, const CompositeOp& op) {
  return apply_composite(mesh, op, [&](const Op& o) { apply_op(mesh, o); });
}

}  // namespace topofuzz
