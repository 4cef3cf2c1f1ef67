// CheckedMesh<Policy>: a kernel mesh and the adjacency-list model driven in lockstep, with
// every oracle run after every operator. The first disagreement throws OracleFailure.
//
// After each operator it checks: the kernel's arrays; the §4.2.1 rules on the model; the
// rotations of kernel and model; Facing against the model's faces and against the policy's
// stored faces; E-Validity, F-Validity and the half-edge validator on exports; Euler per
// component; the operator's predicted case, counts and face degrees; and that the inverse
// operator restores the rotation system. A rejected operator must be rejected by both, and
// leave the mesh bit-for-bit unchanged.
#pragma once

#include <cstdint>
#include <optional>

#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/adjacency_model.hpp"
#include "topofuzz/oracles/euler.hpp"
#include "topofuzz/oracles/exports.hpp"
#include "topofuzz/oracles/facing.hpp"
#include "topofuzz/oracles/postconditions.hpp"
#include "topofuzz/oracles/snapshot.hpp"
#include "topofuzz/oracles/validity.hpp"

namespace topofuzz {

struct CheckOptions {
  /// Run the whole-mesh oracles after every operator (they are O(V + E)).
  bool full_check_every_op = true;
  /// Apply the inverse operator to a copy and compare the rotations.
  bool verify_inverse = true;
};

/// Runs every whole-mesh oracle on a kernel mesh and its model.
template <class P>
Verdict check_everything(const Mesh<P>& mesh, const model::AdjacencyModel& model);

/// The corner as the adjacency model names it.
model::Gap to_gap(Corner c);

template <class P>
class CheckedMesh {
 public:
  explicit CheckedMesh(CheckOptions options = {}) : options_(options) {}

  VertexId create_vertex();
  void delete_vertex(VertexId v);
  InsertResult insert_edge(Corner c1, Corner c2);
  DeleteResult delete_edge(EdgeId e);

  /// Throws OracleFailure unless every oracle holds now.
  void check_now() const;

  [[nodiscard]] const Mesh<P>& mesh() const { return mesh_; }
  [[nodiscard]] const model::AdjacencyModel& model() const { return model_; }
  /// Operators applied and accepted so far.
  [[nodiscard]] std::uint64_t operators_checked() const { return operators_; }

 private:
  template <class Kernel, class Model>
  auto lockstep(const char* what, Kernel&& kernel, Model&& model);
  void after_operator() const;
  /// Throws the lockstep violation (unless a rule mutant disables the rule: then goes on).
  static void fail(const char* rule, std::string msg) {
    if (!rule_disabled("lockstep", rule)) throw OracleFailure(Violation{"lockstep", rule, std::move(msg)});
  }

  CheckOptions options_;
  Mesh<P> mesh_;
  model::AdjacencyModel model_;
  std::uint64_t operators_ = 0;
};

}  // namespace topofuzz

#include "topofuzz/oracles/checked_mesh_impl.hpp"
