// LinearFaces: an explicit face id on every dart, as CGAL, OpenMesh and TopMod keep one.
// A split or merge relabels the darts of the smaller side only, found by walking both sides
// in lockstep, so an operator costs O(min(s1, s2)) dart visits rather than O(s).
//
// Identity: the larger side keeps the face id (on a tie: for INSERTEDGE the face of c2 on a
// split and the face of c1 on a merge; for DELETEEDGE the side of k- on a split and the face
// of k+ on a merge). Ids of dead faces are reused.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "topofuzz/kernel/cost_counters.hpp"
#include "topofuzz/kernel/face_policy.hpp"

namespace topofuzz {

class LinearFaces {
 public:
  static constexpr std::string_view name = "linear";
  static constexpr bool stores_faces = true;

  struct InsertPlan {
    FaceId face1, face2;  // faces of c1 and c2 before the insert
  };
  struct DeletePlan {
    FaceId face_plus, face_minus;  // faces of k+ and k- before the delete
    FaceId kept;                   // on a merge: the id that survives
  };

  // ---- queries ------------------------------------------------------------------------
  [[nodiscard]] std::size_t face_count() const { return live_faces_; }
  /// One past the largest face id in use or free.
  [[nodiscard]] Index face_id_bound() const { return static_cast<Index>(faces_.size()); }
  [[nodiscard]] bool has_face(FaceId f) const {
    return f.value < faces_.size() && faces_[f.value].alive;
  }
  // Total functions: a dead or out-of-range argument gives a null handle, 0 or false.
  /// The face whose boundary contains `d`.
  [[nodiscard]] FaceId face_of(Dart d) const {
    return FaceId{d.value < dart_face_.size() ? dart_face_[d.value] : kNoIndex};
  }
  /// The point-sphere face of an isolated vertex; null if `v` has darts or is not live.
  [[nodiscard]] FaceId point_sphere_face(VertexId v) const {
    return FaceId{v.value < vertex_face_.size() ? vertex_face_[v.value] : kNoIndex};
  }
  /// The face a corner lies on.
  [[nodiscard]] FaceId face_of(const RotationSystem& rs, Corner c) const {
    return c.is_vertex() ? point_sphere_face(c.vertex()) : face_of(rs.next(c.dart()));
  }
  /// Darts on the boundary of `f`; 0 for a point-sphere.
  [[nodiscard]] std::size_t degree(FaceId f) const { return has_face(f) ? faces_[f.value].degree : 0; }
  [[nodiscard]] bool is_point_sphere(FaceId f) const {
    return has_face(f) && faces_[f.value].point_sphere;
  }
  /// A dart on the boundary of `f` (null for a point-sphere).
  [[nodiscard]] Dart some_dart(FaceId f) const {
    return has_face(f) && !faces_[f.value].point_sphere ? Dart{faces_[f.value].rep} : Dart{};
  }
  /// The vertex of a point-sphere face (null otherwise).
  [[nodiscard]] VertexId point_sphere_vertex(FaceId f) const {
    return is_point_sphere(f) ? VertexId{faces_[f.value].rep} : VertexId{};
  }
  [[nodiscard]] const CostCounters& counters() const { return counters_; }
  void reset_counters() { counters_ = {}; }

  // ---- policy hooks (see face_policy.hpp) -----------------------------------------------
  /// Labels every face of `rs` from scratch, O(V + E).
  void rebuild(const RotationSystem& rs);
  /// Room for the per-id records of ids below these bounds (Mesh::reserve).
  void reserve(std::size_t vertex_bound, std::size_t edge_bound) {
    dart_face_.reserve(2 * edge_bound);
    vertex_face_.reserve(vertex_bound);
  }
  void prepare_vertex(const RotationSystem& rs);
  void after_create_vertex(const RotationSystem& rs, VertexId v) noexcept;
  void before_delete_vertex(const RotationSystem& rs, VertexId v) noexcept;
  InsertPlan prepare_insert(const RotationSystem& rs, Corner c1, Corner c2);
  void before_insert(const RotationSystem&, InsertPlan&) noexcept {}
  InsertCase after_insert(const RotationSystem& rs, EdgeId e, InsertPlan& plan) noexcept;
  DeletePlan prepare_delete(const RotationSystem& rs, const DeleteContext& ctx);
  void before_delete(const RotationSystem& rs, const DeleteContext& ctx,
                     DeletePlan& plan) noexcept;
  DeleteCase after_delete(const RotationSystem& rs, const DeleteContext& ctx,
                          DeletePlan& plan) noexcept;

  void prepare_compact(const RotationSystem&, const Renaming&) {}
  void after_compact(const RotationSystem& rs, const Renaming& r) noexcept;

  bool operator==(const LinearFaces&) const = default;

 private:
  struct FaceRecord {
    Index degree = 0;
    Index rep = kNoIndex;  // a dart on the boundary, or the vertex of a point-sphere
    bool alive = false;
    bool point_sphere = false;
    bool operator==(const FaceRecord&) const = default;
  };

  /// Makes sure one face id can be allocated without throwing.
  void reserve_face();
  FaceId allocate_face() noexcept;
  void free_face(FaceId f) noexcept;
  void make_point_sphere(FaceId f, VertexId v) noexcept;
  void make_polygon(FaceId f, Dart rep, Index degree) noexcept;
  /// Rewrites the face id of the darts from `first` up to, not including, `stop`.
  void relabel_run(const RotationSystem& rs, Dart first, Dart stop, FaceId f) noexcept;
  /// Splits one boundary into the orbits of `a` and `b` (invalid = a point-sphere at the
  /// given vertex): the smaller orbit gets a fresh id, the other keeps `old`.
  /// `total` is the sum of both orbits' sizes. Returns true when a side is a point-sphere.
  bool split(const RotationSystem& rs, FaceId old, Dart a, VertexId va, Dart b, VertexId vb,
             Index total) noexcept;

  std::vector<Index> dart_face_;    // per dart id
  std::vector<Index> vertex_face_;  // per vertex id: its point-sphere face while isolated
  std::vector<FaceRecord> faces_;
  std::vector<Index> free_faces_;
  std::size_t live_faces_ = 0;
  CostCounters counters_;
};

}  // namespace topofuzz
