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
#include "topofuzz/oracles/compaction.hpp"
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

/// What the shared whole-mesh oracles computed: Facing's faces and the Euler counts.
struct SharedTruth {
  FaceSet traced;  ///< Facing's faces (when `with_facing`)
  bool with_facing = false;
  /// check_policy compares each policy's stored faces with `traced` as sets (when
  /// `with_facing`); the other stored-faces rules imply that they are equal.
  bool stored_sets = true;
  Counts totals;
};

/// What check_shared runs beyond its core (the kernel's arrays, §4.2.1 on the model, the
/// rotations of kernel and model, Euler per component, the counts).
struct SharedLevel {
  /// Facing on the kernel against the model's own faces, and (in check_policy) each policy's
  /// stored faces against Facing as sets. With the rotations equal these check the oracles'
  /// two tracings against each other more than the kernel.
  bool facing = true;
  /// E-Validity, F-Validity and the half-edge validator on the winged-edge, DLFL and
  /// half-edge exports.
  bool exports = true;
  /// With `facing`: each policy's stored faces against Facing as sets as well (implied by the
  /// other stored-faces rules: every live dart on one live face whose walk is exactly its
  /// labelled darts, every isolated vertex with its own point-sphere).
  bool stored_sets = true;
};

/// True when the adjacency model's rotation at `v` is the kernel's at `v` up to where it
/// starts (both dead, or both empty at an isolated vertex, count as equal). O(valence), no
/// allocation: the per-vertex step of check_shared's model comparison, and the Lockstep's at
/// the vertices an operator touches.
bool same_model_rotation(const RotationSystem& rs, const model::AdjacencyModel& model, VertexId v);

/// The whole-mesh oracles that depend only on the rotation system and the model (they run
/// once per state, whatever the number of policies): the kernel's arrays, §4.2.1 on the
/// model, the rotations of kernel and model, Facing against the model's faces, E-Validity,
/// F-Validity and the half-edge validator on exports, Euler per component, and the model's
/// counts. Fills `truth` for check_policy. `exports`: storage for the exports kept by the
/// caller from check to check (null: built for this call).
Verdict check_shared(const RotationSystem& rs, const model::AdjacencyModel& model,
                     SharedTruth& truth, SharedLevel level = {}, ExportBuffers* exports = nullptr);

/// The whole-mesh oracles of one policy: its stored faces against Facing, and its count
/// queries against the Euler counts (without `component_query`, not component_count(), which
/// reads the rotations only: a caller with several policies on equal arrays asks it once).
template <class P>
Verdict check_policy(const Mesh<P>& mesh, const SharedTruth& truth, bool component_query = true);

/// Runs every whole-mesh oracle on a kernel mesh and its model: check_shared, then
/// check_policy.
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

  /// Mesh::compact() on the kernel and the model's own compaction; checks the `compaction`
  /// rules (the same renaming, dense ids, every face id kept) and then every oracle.
  Renaming compact();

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
