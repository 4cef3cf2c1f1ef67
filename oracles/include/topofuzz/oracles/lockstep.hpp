// Lockstep: the chosen face policies and the adjacency model driven through one operator
// sequence, with the oracles shared between them (the campaign's engine).
//
// CheckedMesh<P> checks one policy against the model with every whole-mesh oracle after every
// operator. Lockstep runs up to four policies at once and checks each state once:
//
// - After every operator, incremental checks at what it touched, allocation-free (reused
//   buffers; a message is built only on a failure): the same verdict from every policy and the
//   model (a rejection must leave every mesh bit for bit unchanged), the same ids, the case
//   predicted by tracing the faces of the corners (split or merge; a point-sphere's join or
//   split-off) and each policy's report compatible with it, the running counts (V, E, F and
//   C - G from the predicted case) against the kernel's, the model's and each stored policy's
//   queries, the degrees of the faces made, the rotation and valence at the touched vertices in
//   every policy and in the model, each stored policy's face id, degree and representative
//   dart along the touched faces (and the same face ids in every stored policy), the touched
//   vertices' point-sphere faces, and the inverse operator on a scratch copy, compared at the
//   touched vertices. Their cost is O(valence + touched face size) (`local_visits()` counts it).
// - After every K-th operator (`check_every`): the whole-mesh oracles once per state
//   (check_shared: kernel arrays, §4.2.1, model rotations, Euler), then each policy's own
//   (check_policy: its stored faces, with the trees' own bookkeeping, and its count queries),
//   the policies' rotation arrays compared bit for bit, every stored policy's face ids
//   compared with the linear policy's, and the running counts against Euler's (then
//   re-synchronised).
// - After every operator when K = 1: all of the above and also Facing against the model's own
//   faces and E-Validity, F-Validity and the half-edge validator on the exports.
// - At finish() (the end of a sequence): all of that and each policy's stored faces against
//   Facing as sets (which the other stored-faces rules imply: every live dart on one live
//   face whose walk is exactly the darts labelled with it, every isolated vertex with its own
//   point-sphere).
//
// With K = 1 this checks what CheckedMesh checks for each policy, the implied set comparison
// aside (it runs once per sequence). Larger K trades
// detection latency (a corruption away from the touched elements is found at the next whole
// check) for speed; reports/mutants.md measures the latency per mutant.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/kernel/script.hpp"
#include "topofuzz/oracles/adjacency_model.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/euler.hpp"
#include "topofuzz/oracles/violation.hpp"

namespace topofuzz {

struct LockstepOptions {
  /// Run the whole-mesh oracles after every K-th accepted operator (and at finish()); 0: only
  /// at finish().
  unsigned check_every = 1;
  /// false: no oracle and no model at all, only the policies (`topofuzz fuzz --unchecked`,
  /// the measure of what the oracles cost).
  bool checked = true;
  /// Apply the inverse operator on a scratch copy and compare the touched vertices.
  bool verify_inverse = true;
};

class Lockstep {
 public:
  /// `policies`: names among implicit, linear, balanced, hybrid (at least one; an unknown
  /// name throws std::invalid_argument).
  explicit Lockstep(const std::vector<std::string>& policies, LockstepOptions options = {});

  // The four operators, applied to every policy and the model. A rejected operator throws the
  // first policy's TopologyError (after checking that all rejected it and nothing changed); a
  // failed oracle throws OracleFailure.
  VertexId create_vertex();
  void delete_vertex(VertexId v);
  InsertResult insert_edge(Corner c1, Corner c2);
  DeleteResult delete_edge(EdgeId e);

  /// The non-throwing rejection path: when the argument checks reject `op`, checks that every
  /// policy (through the kernel's try_ API) and the model reject it and that no mesh changed,
  /// and returns the first policy's error code; nullopt when `op` is valid. Nothing is applied
  /// either way.
  [[nodiscard]] std::optional<ErrorCode> rejection(const Op& op);

  /// Mesh::compact() in every policy and the model's own compaction; checks the `compaction`
  /// rules (one renaming in every policy and the model, dense ids, face ids kept) and then
  /// every whole-mesh oracle. Returns the renaming (hole flags follow it: HoleFlags::rename).
  Renaming compact();

  /// The rotation system of the first policy (every policy's is the same).
  [[nodiscard]] const RotationSystem& rotations() const;
  /// Runs the whole-mesh oracles now; throws OracleFailure.
  void check_now();
  /// Runs the whole-mesh oracles unless nothing changed since they last ran.
  void finish();

  /// Operators applied and accepted so far.
  [[nodiscard]] std::uint64_t operators() const { return operators_; }
  /// Whole-mesh checks run so far.
  [[nodiscard]] std::uint64_t full_checks() const { return full_checks_; }
  /// Darts, rotation entries and list entries the incremental checks visited (the
  /// complexity gate's counter; the whole-mesh checks are not counted).
  [[nodiscard]] std::uint64_t local_visits() const { return visits_; }
  void reset_local_visits() { visits_ = 0; }
  [[nodiscard]] const LockstepOptions& options() const { return options_; }

 private:
  struct Running {                         // counts kept from the predicted cases
    long long V = 0, E = 0, F = 0, X = 0;  // X = C - G
  };

  template <class F>
  void each(F&& f);
  template <class F>
  void each_stored(F&& f);
  void after_operator();
  void check_whole(SharedLevel level);
  void check_running_counts(const char* what);
  void check_vertex_local(VertexId v, const char* what);
  void check_face_local(Dart seed, std::size_t degree, const char* what);
  void record_rotation(VertexId v, std::vector<Index>& out);
  [[nodiscard]] bool same_rotation(const RotationSystem& rs, VertexId v,
                                   const std::vector<Index>& expected);
  std::size_t trace(Dart seed, Dart other, bool* contains);

  LockstepOptions options_;
  std::optional<Mesh<ImplicitFaces>> implicit_;
  std::optional<Mesh<LinearFaces>> linear_;
  std::optional<Mesh<BalancedFaces>> balanced_;
  std::optional<Mesh<HybridFaces4>> hybrid_;
  model::AdjacencyModel model_;
  Mesh<ImplicitFaces> scratch_;  // the inverse operator runs here
  // each policy's mesh before a rejected operator (copy-assigned: storage reused)
  std::tuple<Mesh<ImplicitFaces>, Mesh<LinearFaces>, Mesh<BalancedFaces>, Mesh<HybridFaces4>>
      saved_;
  Running running_;
  std::uint64_t operators_ = 0, full_checks_ = 0, since_full_ = 0, visits_ = 0;
  bool last_was_complete_ = false;                   // the last whole check ran every level
  std::vector<Index> before_u_, before_w_, buffer_;  // reused
  std::array<FaceIds, 3> face_ids_;                  // per stored policy, before compact()
  ExportBuffers exports_;                            // the whole checks' exports, reused
};

}  // namespace topofuzz
