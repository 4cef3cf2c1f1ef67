// Algorithm Facing (Fig. 19.4): rebuild the faces from the rotations alone, and compare them
// with what a face policy maintains, as canonical cyclic dart sequences.
#pragma once

#include <compare>
#include <optional>
#include <string>
#include <vector>

#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/adjacency_model.hpp"
#include "topofuzz/oracles/violation.hpp"

namespace topofuzz {

/// A face boundary as a cyclic dart sequence rotated to start at its smallest dart id; a
/// point-sphere has no darts and names its vertex.
struct CanonicalFace {
  std::vector<Index> darts;
  Index point_sphere = kNoIndex;
  auto operator<=>(const CanonicalFace&) const = default;
};

/// All faces of a mesh, sorted.
using FaceSet = std::vector<CanonicalFace>;

std::string to_string(const CanonicalFace& f);

/// Rotates `darts` so the smallest comes first.
CanonicalFace canonical(std::vector<Index> darts);

/// Algorithm Facing on the kernel's rotations: one degenerate face per isolated vertex, then
/// FaceTrace from every untraced dart. Every dart is traced exactly once (Lemma A.1).
FaceSet facing(const RotationSystem& rs);

/// The same faces read off the adjacency model (its own tracing code).
FaceSet model_faces(const model::AdjacencyModel& m);

/// Names the first face in one set and not the other.
Verdict compare_faces(const FaceSet& expected, const FaceSet& actual, const std::string& oracle,
                      const std::string& expected_name, const std::string& actual_name);

/// A policy that stores faces exposes these queries (LinearFaces, and later the DLFL).
template <class P>
concept StoredFaces = requires(const P p, FaceId f, Dart d, VertexId v) {
  { p.face_count() } -> std::convertible_to<std::size_t>;
  { p.face_id_bound() } -> std::convertible_to<Index>;
  { p.has_face(f) } -> std::convertible_to<bool>;
  { p.face_of(d) } -> std::same_as<FaceId>;
  { p.point_sphere_face(v) } -> std::same_as<FaceId>;
  { p.degree(f) } -> std::convertible_to<std::size_t>;
  { p.is_point_sphere(f) } -> std::convertible_to<bool>;
  { p.some_dart(f) } -> std::same_as<Dart>;
  { p.point_sphere_vertex(f) } -> std::same_as<VertexId>;
};

/// Checks a stored-face policy against Facing: every live dart carries a live face id, each
/// face id is exactly one phi-orbit of the recorded degree, each isolated vertex owns one
/// point-sphere face, and the face sets are equal. `traced` (when given) is facing(rs),
/// already computed by the caller; without `against_facing` the sets are not compared (the
/// other rules imply that they are equal).
template <StoredFaces P>
Verdict check_stored_faces(const RotationSystem& rs, const P& faces,
                           const FaceSet* traced = nullptr, bool against_facing = true);

/// True when two face-storing policies on the same rotation system `rs` name the same face
/// for every live dart and every vertex's point-sphere, and count as many faces (policies that
/// follow the same identity rules: linear, balanced and hybrid). O(darts × face_of).
template <StoredFaces A, StoredFaces B>
bool same_face_ids(const RotationSystem& rs, const A& a, const B& b) {
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d}) && a.face_of(Dart{d}) != b.face_of(Dart{d})) return false;
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (a.point_sphere_face(VertexId{v}) != b.point_sphere_face(VertexId{v})) return false;
  return a.face_count() == b.face_count();
}

}  // namespace topofuzz

#include "topofuzz/oracles/facing_impl.hpp"
