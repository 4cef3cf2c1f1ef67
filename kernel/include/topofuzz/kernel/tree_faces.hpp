// TreeFaces: the DLFL with balanced face trees (Theorem 6.3.1; book ch. 6.3 and the DLFL of
// ch. 19). Each face boundary is a sequence of darts held in a treap with parent pointers,
// keyed by position (an implicit treap written for this purpose: no Debian library offers
// positional split and join with node-to-root queries). The same-face test is a root lookup,
// the face size sits at the root, and INSERTEDGE / DELETEEDGE split or join boundaries with
// O(log s) expected tree-node visits.
//
// With Threshold > 0 it is the hybrid mode: a face of at most Threshold darts is a plain
// cycle of the rotation system with a face id on each dart (as LinearFaces, relabelling the
// smaller side), and becomes a tree when it grows beyond Threshold; a tree face that shrinks
// to Threshold / 2 darts or fewer becomes a plain cycle again. Small-face meshes pay no tree
// overhead, in time or memory (tree nodes are stored only up to the highest dart id that has
// been in a tree); large faces cost O(log s).
//
// Identity: exactly as LinearFaces (the larger side keeps the id, with the same tie rules),
// so all policies that store faces number them alike. Ids of dead faces are reused.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "topofuzz/kernel/cost_counters.hpp"
#include "topofuzz/kernel/face_policy.hpp"

namespace topofuzz {

template <Index Threshold>
class TreeFaces {
 public:
  static constexpr std::string_view name = Threshold == 0 ? "balanced" : "hybrid";
  static constexpr bool stores_faces = true;
  /// Faces up to this many darts are plain cycles (0: every face is a tree).
  static constexpr Index threshold = Threshold;

  struct InsertPlan {
    FaceId face1, face2;  // faces of c1 and c2 before the insert
    Dart n1, n2;          // the darts after the corners on their faces (null at a point-sphere)
  };
  struct DeletePlan {
    FaceId face_plus, face_minus;
    FaceId kept;        // list-mode merge: the id that survives
    bool done = false;  // tree mode: before_delete did all the work
    DeleteCase kind = DeleteCase::unknown;
  };

  // ---- queries (the same as LinearFaces) ------------------------------------------------
  [[nodiscard]] std::size_t face_count() const { return live_faces_; }
  [[nodiscard]] Index face_id_bound() const { return static_cast<Index>(faces_.size()); }
  [[nodiscard]] bool has_face(FaceId f) const {
    return f.value < faces_.size() && faces_[f.value].alive;
  }
  /// The face whose boundary contains `d`: O(1) for a plain cycle, a root lookup in a tree.
  [[nodiscard]] FaceId face_of(Dart d) const;
  [[nodiscard]] FaceId point_sphere_face(VertexId v) const {
    return FaceId{v.value < vertex_face_.size() ? vertex_face_[v.value] : kNoIndex};
  }
  [[nodiscard]] FaceId face_of(const RotationSystem& rs, Corner c) const {
    return c.is_vertex() ? point_sphere_face(c.vertex()) : face_of(rs.next(c.dart()));
  }
  [[nodiscard]] std::size_t degree(FaceId f) const {
    return has_face(f) ? faces_[f.value].degree : 0;
  }
  [[nodiscard]] bool is_point_sphere(FaceId f) const {
    return has_face(f) && faces_[f.value].point_sphere;
  }
  [[nodiscard]] Dart some_dart(FaceId f) const {
    return has_face(f) && !faces_[f.value].point_sphere ? Dart{faces_[f.value].rep} : Dart{};
  }
  [[nodiscard]] VertexId point_sphere_vertex(FaceId f) const {
    return is_point_sphere(f) ? VertexId{faces_[f.value].rep} : VertexId{};
  }
  /// True when `f` is held in a tree (always, for the balanced policy, unless a point-sphere).
  [[nodiscard]] bool is_tree(FaceId f) const { return has_face(f) && faces_[f.value].tree; }
  /// The darts of `f` in boundary order, read from its tree or its cycle (for oracles).
  [[nodiscard]] std::vector<Dart> boundary(const RotationSystem& rs, FaceId f) const;
  /// The same into `out` (its storage reused: the oracles call it once per face and state).
  void boundary(const RotationSystem& rs, FaceId f, std::vector<Dart>& out) const;
  /// The policy's own bookkeeping, checked in O(darts) for the oracles: every treap is
  /// well formed (sizes, parent links, heap order of the fixed priorities), only a tree root
  /// names a face and that face names it back, every live dart is labelled as its face is held
  /// (a face id on a plain cycle, "in a tree" in a tree), every face is held as the
  /// threshold promises (a tree above Threshold darts, a plain cycle at Threshold / 2 or
  /// fewer), and every dead dart's record is cleared. Returns the first problem found, naming the dart or face; empty when there is
  /// none. Stale state in dead slots is harmless only as long as slots are never reused.
  [[nodiscard]] std::string internal_problem(const RotationSystem& rs) const;
  /// Tree nodes stored (one per dart id up to the highest dart that has been in a tree; a
  /// hybrid mesh whose faces all stayed at or below the threshold stores none).
  [[nodiscard]] std::size_t stored_tree_nodes() const { return nodes_.size(); }
  [[nodiscard]] const CostCounters& counters() const { return counters_; }
  void reset_counters() { counters_ = {}; }

  // ---- policy hooks (face_policy.hpp) ---------------------------------------------------
  void rebuild(const RotationSystem& rs);
  void prepare_vertex(const RotationSystem& rs);
  void after_create_vertex(const RotationSystem& rs, VertexId v) noexcept;
  void before_delete_vertex(const RotationSystem& rs, VertexId v) noexcept;
  InsertPlan prepare_insert(const RotationSystem& rs, Corner c1, Corner c2);
  void before_insert(const RotationSystem&, InsertPlan&) noexcept {}
  InsertCase after_insert(const RotationSystem& rs, EdgeId e, InsertPlan& plan) noexcept;
  DeletePlan prepare_delete(const RotationSystem& rs, const DeleteContext& ctx);
  void before_delete(const RotationSystem& rs, const DeleteContext& ctx, DeletePlan& plan) noexcept;
  DeleteCase after_delete(const RotationSystem& rs, const DeleteContext& ctx,
                          DeletePlan& plan) noexcept;

  void prepare_compact(const RotationSystem&, const Renaming&) {}
  /// Moves the records to the new ids and rebuilds each face's tree from its boundary (the
  /// priorities are a function of the dart id): O(darts) plus O(s log s) per tree face.
  void after_compact(const RotationSystem& rs, const Renaming& r) noexcept;

  bool operator==(const TreeFaces& o) const;

 private:
  /// Fault injection for tests (tests/test_oracle_rules.cpp defines it): corrupts the
  /// internals that no operator can reach, so that internal_problem() is tested on them.
  friend struct TreeFacesFaults;

  static constexpr Index kNil = kNoIndex;
  static constexpr Index kInTree = 0xFFFFFFFDu;  // dart_face_ of a dart held in a tree

  struct FaceRecord {
    Index degree = 0;
    Index rep = kNoIndex;  // list: a dart on it; tree: the root dart; point-sphere: the vertex
    bool alive = false, point_sphere = false, tree = false;
    bool operator==(const FaceRecord&) const = default;
  };

  /// A tree node per dart id, in one array (one allocation, one cache line), stored up to
  /// the highest dart that has been in a tree (ensure_nodes); later darts' nodes are clean.
  struct Node {
    Index left = kNoIndex, right = kNoIndex, parent = kNoIndex, size = 1;
    Index root_face = kNoIndex;  // at a root: the face the tree holds
    std::uint32_t prio = 0;
    bool operator==(const Node&) const = default;
  };

  // face records
  void reserve_face();
  FaceId allocate_face() noexcept;
  void free_face(FaceId f) noexcept;
  void make_point_sphere(FaceId f, VertexId v) noexcept;
  void make_list(FaceId f, Dart rep, Index degree) noexcept;
  void make_tree(FaceId f, Index root) noexcept;

  // the treap (nodes are dart ids)
  [[nodiscard]] Index sz(Index x) const { return x == kNil ? 0 : nodes_[x].size; }
  void pull(Index x) noexcept;
  void split(Index t, Index k, Index& a, Index& b) noexcept;  // first k nodes into a
  Index join(Index a, Index b) noexcept;
  [[nodiscard]] Index root_of(Index x) const noexcept;
  [[nodiscard]] Index position(Index x) const noexcept;
  Index rotate_to_front(Index root, Index x) noexcept;  // x becomes the first node
  void make_node(Index d) noexcept;
  /// Makes sure every dart id below `bound` has a tree node (clean, with its priority). The
  /// hybrid keeps nodes only up to the highest dart that ever was in a tree: a mesh of small
  /// faces holds no tree nodes at all (16 bytes a dart less, no cold array to grow). May
  /// allocate: called only before an operator changes anything.
  void ensure_nodes(Index bound);
  /// The node of `d`, or the clean node a dart beyond the stored ones has.
  [[nodiscard]] Node node_or_clean(Index d) const noexcept;
  /// A tree of the phi-cycle from `first` up to (not including) `stop` (stop == first: all).
  Index tree_of_run(const RotationSystem& rs, Dart first, Dart stop) noexcept;

  // plain cycles
  void relabel_run(const RotationSystem& rs, Dart first, Dart stop, FaceId f) noexcept;
  bool list_split(const RotationSystem& rs, FaceId old, Dart a, VertexId va, Dart b, VertexId vb,
                  Index total) noexcept;
  /// Whether two faces merged into one of `merged` darts are held as a tree: the one rule
  /// that the merges (after_insert, before_delete) follow and that their prepare_* steps
  /// allocate tree nodes for.
  [[nodiscard]] bool merge_is_tree(FaceId a, FaceId b, std::size_t merged) const noexcept {
    return is_tree(a) || is_tree(b) || merged > Threshold;
  }
  /// Hybrid: a tree face of few darts becomes a plain cycle, a plain cycle of many a tree.
  void normalise(const RotationSystem& rs, FaceId f) noexcept;
  /// Makes f a tree whose sequence starts at `start` (f must be a plain cycle).
  Index tree_from_list(const RotationSystem& rs, FaceId f, Dart start) noexcept;
  /// The tree of face f rotated so that `start` is first (f must be a tree).
  Index tree_starting_at(FaceId f, Dart start) noexcept;
  /// Gives the pieces of a split their ids by the LinearFaces rules and normalises both.
  void assign_split(const RotationSystem& rs, FaceId old, Index root_a, Dart a, VertexId va,
                    Index root_b, Dart b, VertexId vb) noexcept;

  std::vector<Index> dart_face_;  // per dart: face id (plain cycle), kInTree, or kNoIndex
  std::vector<Node> nodes_;       // per dart id, up to the last one that was in a tree
  std::vector<Index> vertex_face_;
  std::vector<FaceRecord> faces_;
  std::vector<Index> free_faces_;
  std::size_t live_faces_ = 0;
  mutable CostCounters counters_;
};

/// The DLFL with balanced trees for every face.
using BalancedFaces = TreeFaces<0>;
/// Plain cycles up to 64 darts, trees above. The threshold comes from bench_faces (full
/// run, reports/summary.md): relabelling the smaller side of a merge costs about 5.5 ns a
/// dart, a tree operation about 0.4-0.6 µs at these sizes, so 64 is the largest power of two
/// where the worst plain-cycle operation (a merge relabelling 64 darts, measured 352 ns) is
/// still no slower than the tree (427 ns); at 128 it is (717 ns against 492 ns).
using HybridFaces = TreeFaces<64>;

/// A hybrid with a tiny threshold, so that tests cross it all the time.
using HybridFaces4 = TreeFaces<4>;

extern template class TreeFaces<0>;
extern template class TreeFaces<4>;
extern template class TreeFaces<64>;

}  // namespace topofuzz
