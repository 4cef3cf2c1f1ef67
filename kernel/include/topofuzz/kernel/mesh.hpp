// Mesh<Faces>: the four minimal operators of chapter 5 on a rotation system, with a face
// policy kept in step. Every operator checks all of its preconditions first; a rejected call
// throws TopologyError and leaves the mesh bit-for-bit unchanged.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include "topofuzz/kernel/face_policy.hpp"
#include "topofuzz/kernel/queries.hpp"
#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz {

/// Result of INSERTEDGE.
struct InsertResult {
  EdgeId edge;      ///< the new edge; its dart k+ leaves c1's vertex, k- leaves c2's
  InsertCase kind;  ///< what happened to the faces, as far as the policy knows
};

/// Result of DELETEEDGE.
struct DeleteResult {
  DeleteCase kind;  ///< what happened to the faces, as far as the policy knows
  /// The corners the edge's darts left (see DeleteContext). insert_edge(left_plus,
  /// left_minus) restores every rotation, with one exception: a self-loop whose darts sat
  /// side by side as k-, k+ in a rotation with other darts comes back as k+, k- — the
  /// same surface with the loop's orientation reversed.
  Corner left_plus, left_minus;
};

template <class Faces>
class Mesh {
  static_assert(FacePolicy<Faces>, "Faces must model the FacePolicy concept");

 public:
  using FacePolicyType = Faces;

  Mesh() = default;
  /// Adopts a bulk-built rotation system (RotationSystem::from_arrays) and builds the
  /// policy's records for it.
  explicit Mesh(RotationSystem rs) : rot_(std::move(rs)) { faces_.rebuild(rot_); }

  /// Replaces the surface by a copy of `rs` and rebuilds the policy's records, as the
  /// constructor does, reusing this mesh's storage (no allocation once it is large enough:
  /// oracles keep a scratch mesh this way).
  void assign(const RotationSystem& rs) {
    rot_ = rs;
    faces_.rebuild(rot_);
  }

  /// CREATEVERTEX: a new point-sphere. Ids are 0, 1, 2, … in creation order.
  VertexId create_vertex() {
    rot_.reserve_vertex();
    faces_.prepare_vertex(rot_);
    VertexId v = rot_.add_vertex();
    faces_.after_create_vertex(rot_, v);
    return v;
  }

  /// DELETEVERTEX: removes an isolated vertex and its point-sphere.
  void delete_vertex(VertexId v) {
    rot_.require_vertex(v);
    if (delete_vertex_refused(v))
      throw TopologyError(ErrorCode::vertex_not_isolated,
                          "cannot delete vertex " + to_string(v) + ": it has " +
                              std::to_string(rot_.valence(v)) + " darts (delete its edges first)");
    faces_.before_delete_vertex(rot_, v);
    rot_.remove_vertex(v);
  }

  /// INSERTEDGE between two corners: k+ goes right after c1's dart (or becomes the only dart
  /// of c1's isolated vertex), k- right after c2's dart. When both corners are the same gap,
  /// the rotation reads: the naming dart (if any), k+, k-, the former successor.
  InsertResult insert_edge(Corner c1, Corner c2) {
    rot_.require_corner(c1);
    rot_.require_corner(c2);
    rot_.reserve_edge();
    auto plan = faces_.prepare_insert(rot_, c1, c2);
    faces_.before_insert(rot_, plan);
    EdgeId e = rot_.add_edge(c1, c2);
    InsertCase kind = faces_.after_insert(rot_, e, plan);
    return {e, kind};
  }

  /// DELETEEDGE: removes both darts of `e` from their rotations.
  DeleteResult delete_edge(EdgeId e) {
    rot_.require_edge(e);
    const DeleteContext ctx{e, left_corner(Dart::plus(e)), left_corner(Dart::minus(e))};
    auto plan = faces_.prepare_delete(rot_, ctx);
    faces_.before_delete(rot_, ctx, plan);
    rot_.remove_edge(e);
    DeleteCase kind = faces_.after_delete(rot_, ctx, plan);
    return {kind, ctx.left_plus, ctx.left_minus};
  }

  // ---- the same operators without exceptions --------------------------------------------
  // A rejected call returns its error code and leaves the mesh bit for bit unchanged; no
  // message is built (the throwing forms above say which element and why). Running out of
  // ids is id_space_exhausted; running out of memory still throws std::bad_alloc.

  [[nodiscard]] std::optional<ErrorCode> try_delete_vertex(VertexId v) {
    if (auto bad = rot_.check_vertex(v)) return bad;
    if (delete_vertex_refused(v)) return ErrorCode::vertex_not_isolated;
    faces_.before_delete_vertex(rot_, v);
    rot_.remove_vertex(v);
    return std::nullopt;
  }
  /// `*out` (when given) receives the result of an accepted call.
  [[nodiscard]] std::optional<ErrorCode> try_insert_edge(Corner c1, Corner c2,
                                                         InsertResult* out = nullptr) {
    if (auto bad = rot_.check_corner(c1)) return bad;
    if (auto bad = rot_.check_corner(c2)) return bad;
    if (rot_.edge_ids_exhausted()) return ErrorCode::id_space_exhausted;
    const InsertResult r = insert_edge(c1, c2);
    if (out) *out = r;
    return std::nullopt;
  }
  [[nodiscard]] std::optional<ErrorCode> try_delete_edge(EdgeId e, DeleteResult* out = nullptr) {
    if (auto bad = rot_.check_edge(e)) return bad;
    const DeleteResult r = delete_edge(e);
    if (out) *out = r;
    return std::nullopt;
  }

  /// Makes room for vertex ids below `vertex_bound` and edge ids below `edge_bound` in the
  /// rotations and in the policy's per-id records (policies that keep any); nothing else
  /// changes. May throw std::bad_alloc.
  void reserve(std::size_t vertex_bound, std::size_t edge_bound) {
    rot_.reserve(vertex_bound, edge_bound);
    if constexpr (requires(Faces f) { f.reserve(vertex_bound, edge_bound); })
      faces_.reserve(vertex_bound, edge_bound);
  }

  // ---- compaction -----------------------------------------------------------------------

  /// Drops the slots of deleted vertices and edges and numbers the live ones densely in
  /// their old order (as CGAL's collect_garbage): vertex ids 0 … V-1, edge ids 0 … E-1, each
  /// edge keeping its orientation. Returns the old → new ids. Every rotation, face, face id
  /// (face ids do not move) and count stays; the storage keeps its capacity, so a mesh under
  /// insert/delete churn that compacts now and then stays within a fixed working set. The
  /// next CREATEVERTEX gets id V and the next INSERTEDGE id E. O(V + E) (the DLFL trees are
  /// rebuilt: O(E log s) expected). Only std::bad_alloc can throw, before anything changes.
  Renaming compact() {
    Renaming r = rot_.plan_compaction();
    faces_.prepare_compact(rot_, r);
    rot_.apply_compaction(r);
    faces_.after_compact(rot_, r);
    return r;
  }

  // ---- queries ------------------------------------------------------------------------
  [[nodiscard]] const RotationSystem& rotations() const { return rot_; }
  [[nodiscard]] const Faces& faces() const { return faces_; }
  [[nodiscard]] std::size_t vertex_count() const { return rot_.vertex_count(); }
  [[nodiscard]] std::size_t edge_count() const { return rot_.edge_count(); }
  /// Faces of the closed surface, point-spheres included. O(1) for policies that store
  /// faces, O(V + E) by tracing otherwise.
  [[nodiscard]] std::size_t face_count() const {
    if constexpr (Faces::stores_faces)
      return faces_.face_count();
    else
      return count_faces(rot_);
  }
  /// Connected components, each point-sphere one. O(V + E).
  [[nodiscard]] std::size_t component_count() const { return count_components(rot_); }

  /// Zeroes the policy's deterministic cost counters (policies that keep them).
  void reset_cost_counters() requires requires(Faces f) { f.reset_counters(); }
  { faces_.reset_counters(); }

  /// Zeroes the cost counters if the policy keeps any (a no-op otherwise).
  void reset_cost_counters_if_any() {
    if constexpr (requires(Faces f) { f.reset_counters(); }) faces_.reset_counters();
  }

  /// Bit-for-bit equality of the whole state.
  bool operator==(const Mesh&) const = default;

 private:
  /// DELETEVERTEX's own precondition (after the vertex is known to be live).
  [[nodiscard]] bool delete_vertex_refused(VertexId v) const {
    return !rot_.is_isolated(v) && !TOPOFUZZ_MUTANT(13);
  }

  /// The corner that dart `d` leaves behind when its edge is deleted.
  [[nodiscard]] Corner left_corner(Dart d) const {
    const Dart other = d.rev();
    Dart p = rot_.prev(d);
    if (p == other && !TOPOFUZZ_MUTANT(12)) p = rot_.prev(other);
    if (p == d || p == other) return Corner::at_vertex(rot_.origin(d));
    return Corner::after(p);
  }

  RotationSystem rot_;
  Faces faces_;
};

/// The rotation system of anything the operators run on: a Mesh, or an engine that holds one
/// and has `mesh()` (CheckedMesh) or its own `rotations()` (Lockstep).
template <class M>
const RotationSystem& rotations_of_mesh(const M& mesh) {
  if constexpr (requires { mesh.mesh().rotations(); })
    return mesh.mesh().rotations();
  else
    return mesh.rotations();
}

}  // namespace topofuzz
