// Operator postconditions: before each INSERTEDGE / DELETEEDGE, predict from an independent
// trace which case will happen and how (V, E, F, C, G) change; afterwards check the
// prediction, the policy's report and the degrees of the faces involved.
#pragma once

#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/euler.hpp"
#include "topofuzz/oracles/violation.hpp"

namespace topofuzz {

struct InsertPrediction {
  Corner c1, c2;
  InsertCase kind = InsertCase::unknown;  ///< split_face, add_handle or join_components
  Counts before, after;
  std::size_t degree1 = 0, degree2 = 0;  ///< the faces of c1 and c2 (equal on a split)
};

struct DeletePrediction {
  EdgeId edge;
  DeleteCase kind = DeleteCase::unknown;  ///< merge_faces, remove_handle or split_component
  Counts before, after;
  std::size_t degree_plus = 0, degree_minus = 0;  ///< the faces of k+ and k-
};

/// The dart whose face a corner lies on; a null dart for an isolated vertex's corner.
Dart corner_seed(const RotationSystem& rs, Corner c);
/// The degree of the face of `seed` by tracing phi (0 for a null seed: a point-sphere), and
/// in `*contains` (when given) whether `other` is on it. The walk stops after every live dart
/// (a broken phi cannot make it loop).
std::size_t trace_degree(const RotationSystem& rs, Dart seed, Dart other, bool* contains);

/// Whether `to` is reachable from `from` without edge `skip` (a search: O(component)).
bool connected_without(const RotationSystem& rs, VertexId from, VertexId to, EdgeId skip);

/// Counts of a mesh (faces by tracing, components by union-find).
Counts counts_of(const RotationSystem& rs);

/// The corners must be valid.
InsertPrediction predict_insert(const RotationSystem& rs, Corner c1, Corner c2);
/// After the insert: counts as predicted, the policy's report compatible, a merged face of
/// degree d1 + d2 + 2 or split faces whose degrees sum to d + 2.
Verdict check_insert(const RotationSystem& rs, const InsertPrediction& p, const InsertResult& r);

/// The edge must be live.
DeletePrediction predict_delete(const RotationSystem& rs, EdgeId e);
/// After the delete: counts as predicted, the report compatible, a merged face of degree
/// d1 + d2 - 2 or split faces whose degrees sum to d - 2.
Verdict check_delete(const RotationSystem& rs, const DeletePrediction& p, const DeleteResult& r);

}  // namespace topofuzz
