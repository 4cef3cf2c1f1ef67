// Hole flags: which faces of a rotation system are holes (borders: a library's border loops),
// as the `H` and `U` statements of .ops version 2 set them, a strict polygon import makes them
// for its boundary loops, and the composite operators make_hole, fill_hole, remove_face,
// add_face_to_border and add_vertex_and_face_to_border change them. The flag changes no count;
// polygon writers leave hole faces out (docs/conventions.md, "Holes").
//
// The flag lives on darts: every dart of a face carries the face's flag. How the operators
// carry it (docs/ops-format.md):
// - INSERTEDGE that splits a face: both parts keep the face's flag (the new darts take it).
// - INSERTEDGE that merges two faces, and DELETEEDGE that merges two faces: the merged face is
//   a hole when either face was one (as deleting a border edge widens the hole).
// - DELETEEDGE with the same face on both sides: every part keeps the flag.
// - A point-sphere face has no dart and is never a hole; a face that shrinks to a point-sphere
//   loses its flag. CREATEVERTEX and DELETEVERTEX touch no flag.
// The rule depends on the rotation system only, so every face policy gives the same flags.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "topofuzz/kernel/mesh.hpp"
#include "topofuzz/kernel/script.hpp"

namespace topofuzz {

class HoleFlags {
 public:
  /// True when some face is (or was) marked; while false, apply() costs nothing extra.
  [[nodiscard]] bool any() const { return any_; }
  /// Per dart id: on a hole face (empty when no face was ever marked).
  [[nodiscard]] const std::vector<bool>& per_dart() const { return flag_; }
  [[nodiscard]] bool is_hole(Dart d) const { return d.value < flag_.size() && flag_[d.value]; }

  /// Marks (or unmarks) the face of `d`, a live dart. O(face size).
  void set_face(const RotationSystem& rs, Dart d, bool hole) {
    if (!hole && !any_) return;
    grow(rs);
    any_ = true;
    for_face(rs, d, [&](Dart x) { flag_[x.value] = hole; });
  }

  /// Applies `op` to `mesh` (a Mesh<P> or a CheckedMesh<P>) and carries the flags. A rejected
  /// operator throws before anything changes.
  template <class M>
  void apply(M& mesh, const Op& op) {
    if (!any_) {
      apply_op(mesh, op);
      return;
    }
    const RotationSystem& rs = rotations_of_mesh(mesh);
    switch (op.kind) {
      case OpKind::insert_edge: {
        const bool h1 = corner_hole(rs, op.c1), h2 = corner_hole(rs, op.c2);
        const EdgeId e = mesh.insert_edge(op.c1, op.c2).edge;
        grow(rs);
        const bool h = h1 || h2;
        flag_[Dart::plus(e).value] = h;
        flag_[Dart::minus(e).value] = h;
        if (h1 != h2) for_face(rs, Dart::plus(e), [&](Dart x) { flag_[x.value] = true; });
        return;
      }
      case OpKind::delete_edge: {
        const bool hp = is_hole(Dart::plus(op.edge)), hm = is_hole(Dart::minus(op.edge));
        const DeleteResult r = mesh.delete_edge(op.edge);
        flag_[Dart::plus(op.edge).value] = false;
        flag_[Dart::minus(op.edge).value] = false;
        if (hp != hm) {
          // different faces merged; mark the merged face from a dart that is still there
          for (Corner c : {r.left_plus, r.left_minus})
            if (!c.is_vertex()) {
              for_face(rs, rs.next(c.dart()), [&](Dart x) { flag_[x.value] = true; });
              break;
            }
        }
        return;
      }
      default: apply_op(mesh, op);
    }
  }

  /// The number of hole faces. O(V + E).
  [[nodiscard]] std::size_t count(const RotationSystem& rs) const {
    if (!any_) return 0;
    std::vector<bool> seen(rs.dart_id_bound(), false);
    std::size_t holes = 0;
    for (Index i = 0; i < rs.dart_id_bound() && i < flag_.size(); ++i) {
      const Dart d{i};
      if (!flag_[i] || seen[i] || !rs.has_edge(d.edge())) continue;
      ++holes;
      for_face(rs, d, [&](Dart x) { seen[x.value] = true; });
    }
    return holes;
  }

  /// Follows Mesh::compact(): each dart's flag moves to its new id.
  void rename(const Renaming& r) {
    if (TOPOFUZZ_MUTANT(86)) {
      flag_.resize(2 * (r.edge.size() - std::count(r.edge.begin(), r.edge.end(), kNoIndex)));
      return;
    }
    std::vector<bool> moved;
    moved.reserve(flag_.size());
    for (Index e = 0; e < r.edge.size(); ++e)
      if (r.edge[e] != kNoIndex)
        for (Index side = 0; side < 2; ++side) {
          const Index d = 2 * e + side;
          moved.push_back(d < flag_.size() && flag_[d]);
        }
    flag_ = std::move(moved);
  }

 private:
  /// The flag of the face a corner lies on: the face of next(d) for the corner after d.
  bool corner_hole(const RotationSystem& rs, Corner c) const {
    if (c.is_vertex()) return false;
    rs.require_corner(c);
    return is_hole(rs.next(c.dart()));
  }
  void grow(const RotationSystem& rs) {
    if (flag_.size() < rs.dart_id_bound()) flag_.resize(rs.dart_id_bound(), false);
  }
  template <class F>
  static void for_face(const RotationSystem& rs, Dart start, F&& f) {
    Dart d = start;
    do {
      f(d);
      d = rs.phi(d);
    } while (d != start);
  }

  std::vector<bool> flag_;
  bool any_ = false;
};

}  // namespace topofuzz
