// The compaction oracle (oracle `compaction`): Mesh::compact() against the adjacency model's
// own compaction. The kernel's renaming must be the model's (both number the live ids 0, 1, …
// in their old order), the ids dense afterwards, and every face id of a policy that stores
// faces kept on the same (renamed) darts and point-spheres. The rotations themselves are then
// compared with the compacted model by the whole-mesh oracles.
#pragma once

#include <vector>

#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/adjacency_model.hpp"
#include "topofuzz/oracles/facing.hpp"
#include "topofuzz/oracles/violation.hpp"

namespace topofuzz {

/// `compaction`/`same_renaming`: the kernel's renaming equals the model's entry by entry;
/// `compaction`/`dense_ids`: after it, the id bounds are the live counts.
Verdict check_compaction(const Renaming& kernel, const model::AdjacencyModel::Renumbering& model,
                         const RotationSystem& after);

/// A policy's face ids before a compaction: per dart id and per vertex id (kNoIndex where
/// there is none), and the face count.
struct FaceIds {
  std::vector<Index> of_dart, of_vertex;
  std::size_t count = 0;
};

template <StoredFaces P>
void record_face_ids(const RotationSystem& rs, const P& faces, FaceIds& out) {
  out.of_dart.assign(rs.dart_id_bound(), kNoIndex);
  out.of_vertex.assign(rs.vertex_id_bound(), kNoIndex);
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d})) out.of_dart[d] = faces.face_of(Dart{d}).value;
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    out.of_vertex[v] = faces.point_sphere_face(VertexId{v}).value;
  out.count = faces.face_count();
}

/// `compaction`/`face_ids_kept`: every dart and vertex carries, under its new id, the face
/// id it had before (`before`, recorded on the state before `r`), and the count is the same.
template <StoredFaces P>
Verdict check_face_ids_kept(const FaceIds& before, const Renaming& r, const P& faces,
                            const char* policy) {
  const auto fail = [&](const std::string& what) {
    return violated("compaction", "face_ids_kept",
                    std::string("compact() in the ") + policy + " policy: " + what);
  };
  for (Index d = 0; d < before.of_dart.size(); ++d) {
    if (before.of_dart[d] == kNoIndex) continue;
    const Dart now = r(Dart{d});
    if (faces.face_of(now).value != before.of_dart[d])
      return fail("dart " + to_string(Dart{d}) + " (now " + to_string(now) + ") was on face f" +
                  std::to_string(before.of_dart[d]) + ", now on " + to_string(faces.face_of(now)));
  }
  for (Index v = 0; v < before.of_vertex.size(); ++v) {
    const VertexId now = r(VertexId{v});
    if (!now.valid()) continue;
    if (faces.point_sphere_face(now).value != before.of_vertex[v])
      return fail("vertex " + to_string(VertexId{v}) + " (now " + to_string(now) +
                  ") had point-sphere face id " + std::to_string(before.of_vertex[v]) +
                  ", now " + to_string(faces.point_sphere_face(now)));
  }
  if (faces.face_count() != before.count)
    return fail("the face count went from " + std::to_string(before.count) + " to " +
                std::to_string(faces.face_count()));
  return std::nullopt;
}

}  // namespace topofuzz
