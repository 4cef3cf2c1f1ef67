// RotationSystem: vertices, edges and, for every vertex, the counter-clockwise cyclic order
// of the darts leaving it (book ch. 3 and 19). Faces are the orbits of phi(d) = next(rev(d));
// an isolated vertex is a point-sphere with one face. Every state is a closed orientable
// 2-manifold (Theorem 19.3.1), so the structure cannot represent an invalid mesh.
//
// This class holds only the rotations. Face bookkeeping is a policy layered on top
// (see mesh.hpp); operators are applied through Mesh<Policy>, which validates arguments
// and keeps the policy in step.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "topofuzz/kernel/error.hpp"
#include "topofuzz/kernel/handles.hpp"
#include "topofuzz/kernel/mutation.hpp"
#include "topofuzz/kernel/renaming.hpp"
#include "topofuzz/kernel/walk_guard.hpp"

namespace topofuzz {

template <class Faces>
class Mesh;

class RotationSystem {
 public:
  RotationSystem() = default;

  /// The bulk builder: a rotation system set directly from arrays over darts 0 … 2m-1 (edge
  /// k's darts are 2k and 2k+1): `origin[d]` below `vertex_count`, `next[d]` the rotation
  /// successor. Throws std::invalid_argument naming the first dart or vertex where `next` is
  /// not a permutation, leaves its vertex, or splits a vertex's darts into several cycles.
  static RotationSystem from_arrays(Index vertex_count, std::vector<Index> origin,
                                    std::vector<Index> next);

  // ---- counts -------------------------------------------------------------------------
  [[nodiscard]] std::size_t vertex_count() const { return live_vertices_; }
  [[nodiscard]] std::size_t edge_count() const { return live_edges_; }
  [[nodiscard]] std::size_t dart_count() const { return 2 * live_edges_; }
  /// Isolated vertices, i.e. point-spheres.
  [[nodiscard]] std::size_t isolated_vertex_count() const { return isolated_vertices_; }

  /// One past the largest vertex id ever created (ids below may be deleted).
  [[nodiscard]] Index vertex_id_bound() const { return static_cast<Index>(first_.size()); }
  /// One past the largest edge id ever created (ids below may be deleted).
  [[nodiscard]] Index edge_id_bound() const { return static_cast<Index>(next_.size() / 2); }
  /// One past the largest dart id ever created.
  [[nodiscard]] Index dart_id_bound() const { return static_cast<Index>(next_.size()); }

  // ---- liveness -----------------------------------------------------------------------
  [[nodiscard]] bool has_vertex(VertexId v) const {
    return v.value < first_.size() && first_[v.value] != kDeadVertex;
  }
  [[nodiscard]] bool has_edge(EdgeId e) const {
    return e.value < edge_id_bound() && origin_[2 * std::size_t{e.value}] != kNoIndex;
  }
  [[nodiscard]] bool has_dart(Dart d) const {
    return d.value < next_.size() && origin_[d.value] != kNoIndex;
  }

  // ---- navigation -----------------------------------------------------------------------
  // Total functions: a dead or out-of-range argument gives a null handle (or 0), never
  // undefined behaviour. Use require_* to turn a bad argument into a TopologyError.

  /// The dart after `d` in the rotation at its origin.
  [[nodiscard]] Dart next(Dart d) const { return Dart{at(next_, d.value)}; }
  /// The dart before `d` in the rotation at its origin.
  [[nodiscard]] Dart prev(Dart d) const { return Dart{at(prev_, d.value)}; }
  [[nodiscard]] VertexId origin(Dart d) const { return VertexId{at(origin_, d.value)}; }
  [[nodiscard]] VertexId target(Dart d) const { return origin(d.rev()); }
  /// The face successor of `d`: next(rev(d)).
  [[nodiscard]] Dart phi(Dart d) const { return next(d.rev()); }
  /// The face predecessor of `d`: rev(prev(d)).
  [[nodiscard]] Dart phi_inverse(Dart d) const {
    const Dart p = prev(d);
    return p.valid() ? p.rev() : Dart{};
  }
  /// Some dart leaving `v`, or a null dart when `v` is isolated or not a live vertex.
  [[nodiscard]] Dart first_dart(VertexId v) const {
    const Index d = at(first_, v.value);
    return d == kDeadVertex ? Dart{} : Dart{d};
  }
  /// No further edge id fits (dart ids 2k + 1 must stay below kNoIndex).
  [[nodiscard]] bool edge_ids_exhausted() const noexcept {
    return next_.size() + 2 >= std::numeric_limits<Index>::max();
  }
  /// A live vertex without darts (a point-sphere).
  [[nodiscard]] bool is_isolated(VertexId v) const {
    return at(first_, v.value) == kNoDartAtVertex && has_vertex(v);
  }
  /// Number of darts leaving `v` (a self-loop counts twice); 0 for a dead vertex.
  [[nodiscard]] std::size_t valence(VertexId v) const {
    return has_vertex(v) ? valence_[v.value] : 0;
  }

  /// The vertex a corner lies at.
  [[nodiscard]] VertexId corner_vertex(Corner c) const {
    return c.is_vertex() ? c.vertex() : origin(c.dart());
  }

  // ---- argument checks without a message: the error code, or nullopt when valid --------
  [[nodiscard]] std::optional<ErrorCode> check_vertex(VertexId v) const noexcept;
  [[nodiscard]] std::optional<ErrorCode> check_edge(EdgeId e) const noexcept;
  [[nodiscard]] std::optional<ErrorCode> check_dart(Dart d) const noexcept;
  /// A corner must name an isolated live vertex or a live dart.
  [[nodiscard]] std::optional<ErrorCode> check_corner(Corner c) const noexcept;

  // ---- argument checks: throw TopologyError naming the element --------------------------
  // (the checks inline, the messages out of line: every operator runs them)
  void require_vertex(VertexId v) const {
    if (v.value < first_.size() && first_[v.value] != kDeadVertex) [[likely]]
      return;
    fail_vertex(v);
  }
  void require_edge(EdgeId e) const {
    if (e.value < edge_id_bound() && origin_[2 * std::size_t{e.value}] != kNoIndex) [[likely]]
      return;
    fail_edge(e);
  }
  void require_dart(Dart d) const {
    if (d.value < next_.size() && origin_[d.value] != kNoIndex) [[likely]]
      return;
    fail_dart(d);
  }
  /// A corner must name an isolated live vertex or a live dart.
  void require_corner(Corner c) const {
    if (!c.is_vertex()) [[likely]]
      require_dart(c.dart());
    else
      require_isolated_corner(c);
  }

  // ---- ranges -------------------------------------------------------------------------
  /// Visits the darts of the rotation at `v`, starting at first_dart(v).
  template <class F>
  void for_each_dart_at(VertexId v, F&& f) const {
    const Dart start = first_dart(v);
    if (!start.valid()) return;
    Dart d = start;
    detail::WalkGuard guard("for_each_dart_at", next_.size());  // a valid rotation closes
    do {
      f(d);
      d = next(d);
    } while (d != start && d.valid() && guard.step());
  }
  /// Visits the boundary of the face containing `d`, starting at `d`, following phi.
  template <class F>
  void for_each_dart_of_face(Dart start, F&& f) const {
    if (!has_dart(start)) return;
    Dart d = start;
    detail::WalkGuard guard("for_each_dart_of_face", next_.size());  // a valid face closes
    do {
      f(d);
      d = phi(d);
    } while (d != start && d.valid() && guard.step());
  }
  /// The number of darts on the boundary of the face containing `d`, by tracing.
  /// 0 for a dead dart.
  [[nodiscard]] std::size_t face_degree_by_tracing(Dart d) const;

  /// Makes room for vertex ids below `vertex_bound` and edge ids below `edge_bound` without
  /// creating any: a program that knows how far it will grow (a remeshing scheme) avoids the
  /// arrays' regrowth. Only the capacity changes; may throw std::bad_alloc.
  void reserve(std::size_t vertex_bound, std::size_t edge_bound) {
    first_.reserve(vertex_bound);
    valence_.reserve(vertex_bound);
    next_.reserve(2 * edge_bound);
    prev_.reserve(2 * edge_bound);
    origin_.reserve(2 * edge_bound);
  }

  // ---- the raw arrays, read-only, for validators that must be fast ---------------------
  /// Per dart id: rotation successor, predecessor, origin (kNoIndex for a deleted edge).
  [[nodiscard]] const std::vector<Index>& raw_next() const { return next_; }
  [[nodiscard]] const std::vector<Index>& raw_prev() const { return prev_; }
  [[nodiscard]] const std::vector<Index>& raw_origin() const { return origin_; }
  /// Per vertex id: a dart leaving it, kNoIndex when isolated, 0xFFFFFFFE when deleted.
  [[nodiscard]] const std::vector<Index>& raw_first() const { return first_; }
  [[nodiscard]] const std::vector<Index>& raw_valence() const { return valence_; }

  /// Bit-for-bit equality of the whole state, including dead ids.
  bool operator==(const RotationSystem&) const = default;

 private:
  template <class Faces>
  friend class Mesh;

  static constexpr Index kDeadVertex = 0xFFFFFFFEu;
  static constexpr Index kNoDartAtVertex = kNoIndex;

  /// `v[i]`, or kNoIndex when `i` is out of range.
  static Index at(const std::vector<Index>& v, Index i) { return i < v.size() ? v[i] : kNoIndex; }

  // Unchecked mutations, called by Mesh after validation. Each either throws before
  // changing anything (allocation) or cannot fail.
  void reserve_vertex() {
    if (first_.size() < first_.capacity() && valence_.size() < valence_.capacity() &&
        first_.size() < kDeadVertex) [[likely]]
      return;
    grow_vertices();
  }
  VertexId add_vertex() noexcept;
  void remove_vertex(VertexId v) noexcept;
  void reserve_edge() {
    if (next_.size() + 2 <= next_.capacity() && prev_.size() + 2 <= prev_.capacity() &&
        origin_.size() + 2 <= origin_.capacity() && !edge_ids_exhausted()) [[likely]]
      return;
    grow_edges();
  }
  void grow_vertices();
  void grow_edges();
  [[noreturn]] void fail_vertex(VertexId v) const;
  [[noreturn]] void fail_edge(EdgeId e) const;
  [[noreturn]] void fail_dart(Dart d) const;
  void require_isolated_corner(Corner c) const;
  /// Splices a new edge: k+ right after the dart of c1, k- right after the dart of c2;
  /// when both corners are the same gap the rotation reads d, k+, k-, old next(d).
  EdgeId add_edge(Corner c1, Corner c2) noexcept;
  void remove_edge(EdgeId e) noexcept;

  /// The renaming compaction would make (allocates; may throw std::bad_alloc).
  [[nodiscard]] Renaming plan_compaction() const;
  /// Moves every live vertex and edge to its id in `r` (from plan_compaction() on this
  /// state) and drops the dead slots; the arrays keep their capacity, so the ids freed are
  /// reused without allocation. O(V + E).
  void apply_compaction(const Renaming& r) noexcept;

  void link_after(Dart d, Dart after, VertexId at) noexcept;
  void unlink(Dart d) noexcept;

  // Per vertex: a dart leaving it, kNoDartAtVertex when isolated, kDeadVertex when deleted.
  std::vector<Index> first_;
  std::vector<Index> valence_;
  // Per dart: rotation successor, predecessor, origin (kNoIndex once the edge is deleted).
  std::vector<Index> next_;
  std::vector<Index> prev_;
  std::vector<Index> origin_;
  std::size_t live_vertices_ = 0;
  std::size_t live_edges_ = 0;
  std::size_t isolated_vertices_ = 0;
};

}  // namespace topofuzz
