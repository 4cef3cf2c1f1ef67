#include "topofuzz/kernel/tree_faces.hpp"

#include <algorithm>
#include <utility>

#include "topofuzz/kernel/detail/reserve.hpp"
#include "topofuzz/kernel/walk_guard.hpp"

namespace topofuzz {

namespace {
/// A fixed pseudo-random priority per dart id: deterministic trees, expected O(log s) depth.
std::uint32_t priority_of(Index d) {
  std::uint64_t x = d + 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return static_cast<std::uint32_t>(x ^ (x >> 31));
}
}  // namespace

// ---- face records ---------------------------------------------------------------------

template <Index T>
void TreeFaces<T>::reserve_face() {
  if (free_faces_.empty()) detail::reserve_more(faces_, 1);
  if (free_faces_.capacity() < faces_.capacity()) free_faces_.reserve(faces_.capacity());
}

template <Index T>
FaceId TreeFaces<T>::allocate_face() noexcept {
  Index id;
  if (!free_faces_.empty()) {
    id = free_faces_.back();
    free_faces_.pop_back();
  } else {
    id = static_cast<Index>(faces_.size());
    faces_.emplace_back();
  }
  faces_[id] = FaceRecord{0, kNoIndex, true, false, false};
  ++live_faces_;
  return FaceId{id};
}

template <Index T>
void TreeFaces<T>::free_face(FaceId f) noexcept {
  if (!has_face(f)) return;
  faces_[f.value] = FaceRecord{};
  if (!TOPOFUZZ_MUTANT(79)) free_faces_.push_back(f.value);
  --live_faces_;
}

template <Index T>
void TreeFaces<T>::make_point_sphere(FaceId f, VertexId v) noexcept {
  faces_[f.value].degree = 0;
  faces_[f.value].rep = v.value;
  faces_[f.value].point_sphere = true;
  faces_[f.value].tree = false;
  if (v.value < vertex_face_.size()) vertex_face_[v.value] = f.value;
}

template <Index T>
void TreeFaces<T>::make_list(FaceId f, Dart rep, Index degree) noexcept {
  faces_[f.value].degree = degree;
  faces_[f.value].rep = rep.value;
  faces_[f.value].point_sphere = false;
  faces_[f.value].tree = false;
}

template <Index T>
void TreeFaces<T>::make_tree(FaceId f, Index root) noexcept {
  faces_[f.value].degree = sz(root);
  faces_[f.value].rep = root;
  faces_[f.value].point_sphere = false;
  faces_[f.value].tree = true;
  nodes_[root].root_face = f.value;
}

// ---- the treap ------------------------------------------------------------------------

template <Index T>
void TreeFaces<T>::make_node(Index d) noexcept {
  nodes_[d].left = nodes_[d].right = nodes_[d].parent = kNil;
  nodes_[d].size = 1;
  nodes_[d].root_face = kNoIndex;
}

template <Index T>
void TreeFaces<T>::ensure_nodes(Index bound) {
  if (nodes_.size() >= bound) return;
  detail::reserve_more(nodes_, bound - nodes_.size());
  for (Index d = static_cast<Index>(nodes_.size()); d < bound; ++d) {
    nodes_.emplace_back();
    nodes_.back().prio = priority_of(d);
  }
}

template <Index T>
typename TreeFaces<T>::Node TreeFaces<T>::node_or_clean(Index d) const noexcept {
  if (d < nodes_.size()) return nodes_[d];
  Node x;
  x.prio = priority_of(d);
  return x;
}

template <Index T>
void TreeFaces<T>::pull(Index x) noexcept {
  // a node that becomes a child stops naming a face: only a root holds root_face, so no
  // split, join or rotation can leave a stale face id inside a tree
  nodes_[x].size = 1 + sz(nodes_[x].left) + sz(nodes_[x].right);
  for (Index c : {nodes_[x].left, nodes_[x].right})
    if (c != kNil) {
      nodes_[c].parent = x;
      nodes_[c].root_face = kNoIndex;
    }
}

template <Index T>
void TreeFaces<T>::split(Index t, Index k, Index& a, Index& b) noexcept {
  if (t == kNil) {
    a = b = kNil;
    return;
  }
  ++counters_.tree_nodes_visited;
  if (sz(nodes_[t].left) < k) {
    Index r1, r2;
    split(nodes_[t].right, k - sz(nodes_[t].left) - 1, r1, r2);
    nodes_[t].right = r1;
    pull(t);
    a = t;
    b = r2;
  } else {
    Index l1, l2;
    split(nodes_[t].left, k, l1, l2);
    nodes_[t].left = l2;
    pull(t);
    a = l1;
    b = t;
  }
  if (a != kNil) nodes_[a].parent = kNil;
  if (b != kNil) nodes_[b].parent = kNil;
}

template <Index T>
Index TreeFaces<T>::join(Index a, Index b) noexcept {
  if (a == kNil) return b;
  if (b == kNil) return a;
  ++counters_.tree_nodes_visited;
  if (nodes_[a].prio > nodes_[b].prio || TOPOFUZZ_MUTANT(78)) {
    nodes_[a].right = join(nodes_[a].right, b);
    if (!TOPOFUZZ_MUTANT(33))
      pull(a);
    else if (nodes_[a].right != kNil)
      nodes_[nodes_[a].right].parent = a;
    nodes_[a].parent = kNil;
    return a;
  }
  nodes_[b].left = join(a, nodes_[b].left);
  pull(b);
  nodes_[b].parent = kNil;
  return b;
}

template <Index T>
Index TreeFaces<T>::root_of(Index x) const noexcept {
  detail::WalkGuard guard("TreeFaces::root_of", nodes_.size());
  while (nodes_[x].parent != kNil && guard.step()) {
    x = nodes_[x].parent;
    ++counters_.tree_nodes_visited;
  }
  return x;
}

template <Index T>
Index TreeFaces<T>::position(Index x) const noexcept {
  Index pos = sz(nodes_[x].left);
  detail::WalkGuard guard("TreeFaces::position", nodes_.size());
  while (nodes_[x].parent != kNil && guard.step()) {
    const Index p = nodes_[x].parent;
    if (nodes_[p].right == x) pos += sz(nodes_[p].left) + (TOPOFUZZ_MUTANT(31) ? 0 : 1);
    x = p;
    ++counters_.tree_nodes_visited;
  }
  return pos;
}

template <Index T>
Index TreeFaces<T>::rotate_to_front(Index root, Index x) noexcept {
  const Index pos = position(x);
  if (pos == 0) return root;
  Index a, b;
  split(root, pos, a, b);
  return join(b, a);
}

template <Index T>
Index TreeFaces<T>::tree_of_run(const RotationSystem& rs, Dart first, Dart stop) noexcept {
  Index root = kNil;
  detail::WalkGuard guard("TreeFaces::tree_of_run", rs.dart_id_bound());
  Dart d = first;
  do {
    make_node(d.value);
    root = join(root, d.value);
    d = rs.phi(d);
    ++counters_.darts_visited;
  } while (d != stop && d.valid() && guard.step());
  return root;
}

// ---- queries --------------------------------------------------------------------------

template <Index T>
FaceId TreeFaces<T>::face_of(Dart d) const {
  if (d.value >= dart_face_.size()) return FaceId{};
  const Index label = dart_face_[d.value];
  if (label != kInTree) return FaceId{label};
  return FaceId{nodes_[root_of(d.value)].root_face};
}

template <Index T>
std::vector<Dart> TreeFaces<T>::boundary(const RotationSystem& rs, FaceId f) const {
  std::vector<Dart> out;
  boundary(rs, f, out);
  return out;
}

template <Index T>
void TreeFaces<T>::boundary(const RotationSystem& rs, FaceId f, std::vector<Dart>& out) const {
  out.clear();
  if (!has_face(f) || faces_[f.value].point_sphere) return;
  if (!faces_[f.value].tree) {
    rs.for_each_dart_of_face(Dart{faces_[f.value].rep}, [&](Dart d) { out.push_back(d); });
    return;
  }
  // in-order walk with an explicit stack: one step per push and per pop
  static thread_local std::vector<Index> stack;  // reused between calls
  stack.clear();
  Index x = faces_[f.value].rep;
  detail::WalkGuard guard("TreeFaces::boundary (in-order)", 2 * nodes_.size());
  while ((x != kNil || !stack.empty()) && guard.step()) {
    if (x != kNil) {
      stack.push_back(x);
      x = nodes_[x].left;
    } else {
      x = stack.back();
      stack.pop_back();
      out.push_back(Dart{x});
      x = nodes_[x].right;
    }
  }
}

// ---- plain cycles (as LinearFaces) ----------------------------------------------------

template <Index T>
void TreeFaces<T>::relabel_run(const RotationSystem& rs, Dart first, Dart stop, FaceId f) noexcept {
  detail::WalkGuard guard("TreeFaces::relabel_run", rs.dart_id_bound());
  for (Dart d = first; d != stop && d.valid() && guard.step(); d = rs.phi(d)) {
    dart_face_[d.value] = f.value;
    ++counters_.darts_visited;
    ++counters_.darts_relabelled;
  }
}

template <Index T>
bool TreeFaces<T>::list_split(const RotationSystem& rs, FaceId old, Dart a, VertexId va, Dart b,
                              VertexId vb, Index total) noexcept {
  bool a_smaller;
  Index small = 0;
  if (!a.valid()) {
    a_smaller = true;
  } else if (!b.valid()) {
    a_smaller = false;
  } else {
    Dart x = a, y = b;
    for (;;) {
      if (small > rs.dart_id_bound()) {  // only a corrupted rotation gets here
        detail::walk_overrun("TreeFaces::list_split (both orbits)", rs.dart_id_bound());
        a_smaller = true;
        break;
      }
      ++small;
      x = rs.phi(x);
      y = rs.phi(y);
      counters_.darts_visited += 2;
      if (x == a) {
        a_smaller = true;
        break;
      }
      if (y == b) {
        a_smaller = false;
        break;
      }
    }
  }
  const Dart small_dart = a_smaller ? a : b, large_dart = a_smaller ? b : a;
  const VertexId small_vertex = a_smaller ? va : vb, large_vertex = a_smaller ? vb : va;
  const FaceId fresh = allocate_face();
  if (small_dart.valid()) {
    dart_face_[small_dart.value] = fresh.value;
    ++counters_.darts_relabelled;
    relabel_run(rs, rs.phi(small_dart), small_dart, fresh);
    make_list(fresh, small_dart, small);
  } else {
    make_point_sphere(fresh, small_vertex);
  }
  if (large_dart.valid())
    make_list(old, large_dart, total - small);
  else
    make_point_sphere(old, large_vertex);
  normalise(rs, fresh);
  normalise(rs, old);
  return !small_dart.valid() || !large_dart.valid();
}

template <Index T>
Index TreeFaces<T>::tree_from_list(const RotationSystem& rs, FaceId f, Dart start) noexcept {
  const Index root = tree_of_run(rs, start, start);
  detail::WalkGuard guard("TreeFaces::tree_from_list", rs.dart_id_bound());
  Dart d = start;
  do {
    dart_face_[d.value] = kInTree;
    d = rs.phi(d);
  } while (d != start && d.valid() && guard.step());
  make_tree(f, root);
  return root;
}

template <Index T>
Index TreeFaces<T>::tree_starting_at(FaceId f, Dart start) noexcept {
  const Index root = rotate_to_front(faces_[f.value].rep, start.value);
  faces_[f.value].rep = root;
  nodes_[root].root_face = f.value;
  return root;
}

template <Index T>
void TreeFaces<T>::normalise(const RotationSystem& rs, FaceId f) noexcept {
  if constexpr (T == 0) {
    (void)rs;
    (void)f;
  } else {
    if (!has_face(f) || faces_[f.value].point_sphere) return;
    FaceRecord& r = faces_[f.value];
    if (r.tree && r.degree <= T / 2) {  // flatten: label every dart, drop the tree
      const std::vector<Dart> darts = boundary(rs, f);
      for (Dart d : darts) {
        make_node(d.value);
        dart_face_[d.value] = TOPOFUZZ_MUTANT(34) ? kInTree : f.value;
      }
      make_list(f, darts.front(), static_cast<Index>(darts.size()));
    } else if (!r.tree && r.degree > T) {
      tree_from_list(rs, f, Dart{r.rep});
    }
  }
}

template <Index T>
void TreeFaces<T>::assign_split(const RotationSystem& rs, FaceId old, Index root_a, Dart a,
                                VertexId va, Index root_b, Dart b, VertexId vb) noexcept {
  (void)a;
  (void)b;
  bool a_smaller = root_a == kNil ? true : root_b == kNil ? false : sz(root_a) <= sz(root_b);
  if (TOPOFUZZ_MUTANT(32) && root_a != kNil && root_b != kNil) a_smaller = !a_smaller;
  const FaceId fresh = allocate_face();
  const FaceId id_a = a_smaller ? fresh : old, id_b = a_smaller ? old : fresh;
  if (root_a == kNil)
    make_point_sphere(id_a, va);
  else
    make_tree(id_a, root_a);
  if (root_b == kNil)
    make_point_sphere(id_b, vb);
  else
    make_tree(id_b, root_b);
  normalise(rs, fresh);
  normalise(rs, old);
}

// ---- rebuild and vertices -------------------------------------------------------------

template <Index T>
void TreeFaces<T>::rebuild(const RotationSystem& rs) {
  *this = TreeFaces{};
  const Index n = rs.dart_id_bound();
  dart_face_.assign(n, kNoIndex);
  vertex_face_.assign(rs.vertex_id_bound(), kNoIndex);
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.is_isolated(VertexId{v})) {
      reserve_face();
      make_point_sphere(allocate_face(), VertexId{v});
    }
  for (Index i = 0; i < n; ++i) {
    const Dart start{i};
    if (!rs.has_dart(start) || dart_face_[i] != kNoIndex) continue;
    reserve_face();
    const FaceId f = allocate_face();
    Index degree = 0;
    rs.for_each_dart_of_face(start, [&](Dart d) {
      dart_face_[d.value] = f.value;
      ++degree;
    });
    make_list(f, start, degree);
    if (degree > T) {
      ensure_nodes(n);  // the first tree face: from here on every dart id has a node
      tree_from_list(rs, f, start);
    }
  }
}

template <Index T>
void TreeFaces<T>::prepare_vertex(const RotationSystem&) {
  reserve_face();
  detail::reserve_more(vertex_face_, 1);
}

template <Index T>
void TreeFaces<T>::after_create_vertex(const RotationSystem&, VertexId v) noexcept {
  vertex_face_.push_back(kNoIndex);
  make_point_sphere(allocate_face(), v);
}

template <Index T>
void TreeFaces<T>::before_delete_vertex(const RotationSystem&, VertexId v) noexcept {
  free_face(FaceId{vertex_face_[v.value]});
  vertex_face_[v.value] = kNoIndex;
}

// ---- INSERTEDGE -----------------------------------------------------------------------

template <Index T>
typename TreeFaces<T>::InsertPlan TreeFaces<T>::prepare_insert(const RotationSystem& rs, Corner c1,
                                                               Corner c2) {
  InsertPlan plan{face_of(rs, c1), face_of(rs, c2), c1.is_vertex() ? Dart{} : rs.next(c1.dart()),
                  c2.is_vertex() ? Dart{} : rs.next(c2.dart())};
  detail::reserve_more(dart_face_, 2);
  // Tree nodes for every dart id the insert can put into a tree (the new edge's included):
  // a tree face, a loop on a point-sphere (two 1-gon trees, flattened by the hybrid), or a
  // plain cycle that may grow beyond the threshold. Plain cycles that stay plain need none.
  const FaceId f1 = plan.face1, f2 = plan.face2;
  const bool tree = f1 == f2 ? is_tree(f1) || is_point_sphere(f1) || degree(f1) + 2 > T
                             : merge_is_tree(f1, f2, degree(f1) + degree(f2) + 2);
  if (tree) ensure_nodes(rs.dart_id_bound() + 2);
  if (f1 == f2) reserve_face();
  return plan;
}

template <Index T>
InsertCase TreeFaces<T>::after_insert(const RotationSystem& rs, EdgeId e,
                                      InsertPlan& plan) noexcept {
  const Dart plus = Dart::plus(e), minus = Dart::minus(e);
  dart_face_.push_back(kNoIndex);  // reserved; the nodes (if a tree needs them) are too
  dart_face_.push_back(kNoIndex);
  const FaceId f1 = plan.face1, f2 = plan.face2;
  const bool had_point_sphere = is_point_sphere(f1) || is_point_sphere(f2);
  vertex_face_[rs.origin(plus).value] = kNoIndex;
  vertex_face_[rs.origin(minus).value] = kNoIndex;

  if (f1 == f2) {               // a split
    if (is_point_sphere(f1)) {  // a loop on a point-sphere: two 1-gons
      dart_face_[plus.value] = dart_face_[minus.value] = kInTree;
      assign_split(rs, f1, plus.value, plus, {}, minus.value, minus, {});
    } else if (faces_[f1.value].tree) {
      // the boundary from n1 reads [n1 .. rev d2][n2 .. rev d1]; k+ closes the second part
      const Index root = tree_starting_at(f1, plan.n1);
      Index a, b;
      split(root, position(plan.n2.value), a, b);
      dart_face_[plus.value] = dart_face_[minus.value] = kInTree;
      if (TOPOFUZZ_MUTANT(29)) std::swap(a, b);
      assign_split(rs, f1, join(b, plus.value), plus, {}, join(a, minus.value), minus, {});
    } else {
      dart_face_[plus.value] = dart_face_[minus.value] = f1.value;
      list_split(rs, f1, plus, {}, minus, {}, static_cast<Index>(degree(f1) + 2));
    }
    return InsertCase::split_face;
  }
  // a merge: [n1 .. rev d1] k+ [n2 .. rev d2] k-
  const Index d1 = faces_[f1.value].degree, d2 = faces_[f2.value].degree;
  const bool keep1 = d1 >= d2;
  const FaceId kept = keep1 ? f1 : f2, gone = keep1 ? f2 : f1;
  const bool tree = merge_is_tree(f1, f2, d1 + d2 + 2) &&
                    !(TOPOFUZZ_MUTANT(77) && T > 0 && !is_tree(f1) && !is_tree(f2));
  if (!tree) {
    if (keep1)
      relabel_run(rs, rs.phi(plus), minus, kept);
    else
      relabel_run(rs, rs.phi(minus), plus, kept);
    dart_face_[plus.value] = dart_face_[minus.value] = kept.value;
    free_face(gone);
    make_list(kept, plus, d1 + d2 + 2);
  } else {
    auto part = [&](FaceId f, Dart first, Dart stop) -> Index {
      if (is_point_sphere(f)) return kNil;
      if (faces_[f.value].tree) return tree_starting_at(f, first);
      const Index r = tree_of_run(rs, first, stop);
      const Dart until = TOPOFUZZ_MUTANT(36) && d1 + d2 + 2 >= 9 ? first.rev() : stop;
      detail::WalkGuard guard("TreeFaces::after_insert (merge: run into the tree)",
                              rs.dart_id_bound());
      for (Dart d = first; d != until && d.valid() && guard.step(); d = rs.phi(d))
        dart_face_[d.value] = kInTree;
      return r;
    };
    const Index t1 = part(f1, plan.n1, plus), t2 = part(f2, plan.n2, minus);
    if (TOPOFUZZ_MUTANT(35) && is_point_sphere(f2) && d1 >= 12) nodes_[t2].root_face = kNoIndex;
    dart_face_[plus.value] = dart_face_[minus.value] = kInTree;
    const Index root = TOPOFUZZ_MUTANT(30) ? join(join(join(t2, plus.value), t1), minus.value)
                                           : join(join(join(t1, plus.value), t2), minus.value);
    free_face(gone);
    make_tree(kept, root);
    normalise(rs, kept);
  }
  return had_point_sphere ? InsertCase::join_components : InsertCase::merge_faces;
}

// ---- DELETEEDGE -----------------------------------------------------------------------

template <Index T>
typename TreeFaces<T>::DeletePlan TreeFaces<T>::prepare_delete(const RotationSystem& rs,
                                                               const DeleteContext& ctx) {
  DeletePlan plan{face_of(Dart::plus(ctx.edge)), face_of(Dart::minus(ctx.edge)), FaceId{}, false,
                  DeleteCase::unknown};
  const FaceId fp = plan.face_plus, fm = plan.face_minus;
  // A merge into a tree makes tree nodes of the plain side's darts (see before_delete); a
  // split only cuts trees whose darts have nodes already.
  if (fp != fm && merge_is_tree(fp, fm, degree(fp) + degree(fm) - 2))
    ensure_nodes(rs.dart_id_bound());
  if (fp == fm) reserve_face();
  return plan;
}

template <Index T>
void TreeFaces<T>::before_delete(const RotationSystem& rs, const DeleteContext& ctx,
                                 DeletePlan& plan) noexcept {
  const Dart plus = Dart::plus(ctx.edge), minus = Dart::minus(ctx.edge);
  const FaceId fp = plan.face_plus, fm = plan.face_minus;
  if (fp != fm) {
    const Index dp = faces_[fp.value].degree, dm = faces_[fm.value].degree;
    const bool keep_plus = dp >= dm;
    plan.kept = keep_plus ? fp : fm;
    const bool tree = merge_is_tree(fp, fm, dp + dm - 2);
    if (!tree) {  // as LinearFaces: relabel the smaller face while it is still its own orbit
      const Dart start = keep_plus ? minus : plus;
      dart_face_[start.value] = plan.kept.value;
      ++counters_.darts_relabelled;
      relabel_run(rs, rs.phi(start), start, plan.kept);
      return;
    }
    // [k+][A] and [k-][B] become [A][B]
    auto rest = [&](FaceId f, Dart first) -> Index {
      Index r;
      if (faces_[f.value].tree) {
        r = rotate_to_front(faces_[f.value].rep, first.value);
      } else {
        r = tree_of_run(rs, first, first);
        rs.for_each_dart_of_face(first, [&](Dart d) { dart_face_[d.value] = kInTree; });
      }
      Index head, tail;
      split(r, 1, head, tail);
      return tail;
    };
    const Index a = rest(fp, plus), b = rest(fm, minus);
    const Index merged = join(a, b);
    free_face(plan.kept == fp ? fm : fp);
    if (merged == kNil)
      make_point_sphere(plan.kept, rs.corner_vertex(ctx.left_plus));
    else
      make_tree(plan.kept, merged);
    plan.done = true;
    plan.kind = DeleteCase::merge_faces;
    return;
  }
  if (!faces_[fp.value].tree) return;  // a plain cycle splits after the change
  // [k+][A][k-][B]: cut into A and B now; which is which is decided after the change
  const Index root = rotate_to_front(faces_[fp.value].rep, plus.value);
  Index head, rest, a, rest2, head2, b;
  split(root, 1, head, rest);
  split(rest, position(minus.value), a, rest2);
  split(rest2, 1, head2, b);
  // park the two pieces' roots in the edge's own nodes until after_delete
  nodes_[plus.value].left = a;
  nodes_[plus.value].right = b;
  plan.done = true;
}

template <Index T>
DeleteCase TreeFaces<T>::after_delete(const RotationSystem& rs, const DeleteContext& ctx,
                                      DeletePlan& plan) noexcept {
  const Dart plus = Dart::plus(ctx.edge), minus = Dart::minus(ctx.edge);
  const auto seed = [&](Corner c) { return c.is_vertex() ? Dart{} : rs.next(c.dart()); };
  const Dart a = seed(ctx.left_plus), b = seed(ctx.left_minus);
  const FaceId fp = plan.face_plus, fm = plan.face_minus;
  DeleteCase kind = plan.kind;
  if (fp != fm) {
    if (!plan.done) {  // plain cycles, as LinearFaces
      const Index total = faces_[fp.value].degree + faces_[fm.value].degree - 2;
      free_face(plan.kept == fp ? fm : fp);
      if (total == 0)
        make_point_sphere(plan.kept, rs.corner_vertex(ctx.left_plus));
      else
        make_list(plan.kept, a.valid() ? a : b, total);
    }
    kind = DeleteCase::merge_faces;
    normalise(rs, plan.kept);
  } else if (plan.done) {  // a tree cut in before_delete
    const Index p = nodes_[plus.value].left, q = nodes_[plus.value].right;
    // piece of seed a: found by a root lookup
    Index side_a, side_b;
    if (a.valid()) {
      side_a = root_of(a.value) == p ? p : q;
    } else if (b.valid()) {
      side_a = root_of(b.value) == p ? q : p;
    } else {
      side_a = p;
    }
    side_b = side_a == p ? q : p;
    assign_split(rs, fp, side_a, a, ctx.left_plus.vertex(), side_b, b, ctx.left_minus.vertex());
    kind = side_a == kNil || side_b == kNil ? DeleteCase::split_component : DeleteCase::split_face;
  } else {
    const bool point_sphere = list_split(rs, fp, a, ctx.left_plus.vertex(), b,
                                         ctx.left_minus.vertex(), faces_[fp.value].degree - 2);
    kind = point_sphere ? DeleteCase::split_component : DeleteCase::split_face;
  }
  for (Dart d : {plus, minus}) {
    // a plain-cycle dart's node is clean or not stored (made clean when its face was
    // flattened): only a tree dart's node is cleared, so that a delete on a plain cycle
    // touches no tree node at all (a cache line and a page less per deleted dart)
    if (dart_face_[d.value] == kInTree && !TOPOFUZZ_MUTANT(80)) make_node(d.value);
    dart_face_[d.value] = kNoIndex;
  }
  return kind;
}

template <Index T>
std::string TreeFaces<T>::internal_problem(const RotationSystem& rs) const {
  const Index n = static_cast<Index>(dart_face_.size());
  const auto dart = [](Index d) { return to_string(Dart{d}); };
  const auto face = [](Index f) { return to_string(FaceId{f}); };
  if (n < rs.dart_id_bound() || nodes_.size() > n)
    return "the per-dart arrays hold " + std::to_string(n) + " labels and " +
           std::to_string(nodes_.size()) + " nodes for " + std::to_string(rs.dart_id_bound()) +
           " dart ids";
  for (Index d = 0; d < n; ++d) {
    const Node x = node_or_clean(d);
    const bool live = rs.has_dart(Dart{d});
    if (!live) {
      if (dart_face_[d] != kNoIndex || x.left != kNil || x.right != kNil || x.parent != kNil ||
          x.size != 1 || x.root_face != kNoIndex)
        return "dead dart " + dart(d) + " keeps a face label or tree links";
      continue;
    }
    if (x.prio != priority_of(d)) return "dart " + dart(d) + " has a changed tree priority";
    for (Index c : {x.left, x.right}) {
      if (c == kNil) continue;
      if (c >= nodes_.size() || nodes_[c].parent != d)
        return "tree node " + dart(d) + " has a child whose parent link is not " + dart(d);
      if (nodes_[c].prio > x.prio)
        return "tree node " + dart(d) + " has a child of higher priority (heap order broken)";
    }
    if (x.size != 1 + sz(x.left) + sz(x.right))
      return "tree node " + dart(d) + " records size " + std::to_string(x.size) +
             ", its subtrees hold " + std::to_string(sz(x.left) + sz(x.right)) + " + 1";
    if (x.parent != kNil &&
        (x.parent >= nodes_.size() || (nodes_[x.parent].left != d && nodes_[x.parent].right != d)))
      return "tree node " + dart(d) + " names a parent that does not hold it";
    if (x.root_face != kNoIndex) {
      const Index f = x.root_face;
      if (x.parent != kNil) return "tree node " + dart(d) + " is not a root but names " + face(f);
      if (f >= faces_.size() || !faces_[f].alive || !faces_[f].tree || faces_[f].rep != d)
        return "tree root " + dart(d) + " names " + face(f) + ", which does not hold it";
    }
    const Index label = dart_face_[d];
    if (label == kInTree && d >= nodes_.size()) return "tree dart " + dart(d) + " has no tree node";
    if (label == kInTree) {
      // With the parent and child links consistent and the sizes adding up, the links form a
      // forest (a cycle of parent links would need sizes growing around it), every root of
      // a tree dart is a tree dart too (a plain-cycle dart keeps no links), so checking each
      // root here covers every dart's root in O(1) (face_of() walks it).
      if (x.parent == kNil && x.root_face == kNoIndex)
        return "tree root " + dart(d) + " names no face";
    } else {
      if (label >= faces_.size() || !faces_[label].alive || faces_[label].tree)
        return "dart " + dart(d) + " is labelled " + face(label) + ", not a live plain cycle";
      if (x.left != kNil || x.right != kNil || x.parent != kNil || x.root_face != kNoIndex)
        return "dart " + dart(d) + " is on plain cycle " + face(label) + " but keeps tree links";
    }
  }
  for (Index f = 0; f < faces_.size(); ++f) {
    const FaceRecord& r = faces_[f];
    if (!r.alive || r.point_sphere) continue;
    // the hybrid's promise: a plain cycle up to T darts, a tree above, a tree shrunk to T / 2
    // or fewer a plain cycle again (the balanced policy, T = 0: always a tree)
    if (T == 0 ? !r.tree : (r.degree > T && !r.tree) || (r.degree <= T / 2 && r.tree))
      return face(f) + " of " + std::to_string(r.degree) + " darts is held as a " +
             (r.tree ? "tree" : "plain cycle") + " (threshold " + std::to_string(T) + ")";
    if (!r.tree) continue;
    if (r.rep >= nodes_.size() || nodes_[r.rep].parent != kNil || nodes_[r.rep].root_face != f)
      return "tree face " + face(f) + " names root " + dart(r.rep) + ", which does not name it";
    if (nodes_[r.rep].size != r.degree)
      return "tree face " + face(f) + " records degree " + std::to_string(r.degree) +
             ", its tree holds " + std::to_string(nodes_[r.rep].size) + " darts";
  }
  return {};
}

template <Index T>
void TreeFaces<T>::after_compact(const RotationSystem& rs, const Renaming& r) noexcept {
  const auto moved = [&](Index d) { return d == kNil ? kNil : r(Dart{d}).value; };
  // The stored nodes shrink with the ids (never grow: no allocation here). A new id below
  // the new size whose old id had no stored node gets a clean one.
  const Index node_count = std::min<Index>(static_cast<Index>(nodes_.size()), rs.dart_id_bound());
  // ids only move down: one forward pass moves every record after it has been read
  for (Index e = 0; e < r.edge.size(); ++e) {
    if (r.edge[e] == kNoIndex) continue;
    for (Index side = 0; side < 2; ++side) {
      const Index od = 2 * e + side, nd = 2 * r.edge[e] + side;
      dart_face_[nd] = dart_face_[od];
      if (nd >= node_count) continue;  // then od >= nd lies beyond the stored nodes: clean
      Node x = node_or_clean(od);
      x.left = moved(x.left);
      x.right = moved(x.right);
      x.parent = moved(x.parent);
      x.prio = priority_of(nd);  // a tree's shape is then rebuilt below
      nodes_[nd] = x;
    }
  }
  dart_face_.resize(rs.dart_id_bound());
  nodes_.resize(node_count);
  for (Index v = 0; v < r.vertex.size(); ++v)
    if (r.vertex[v] != kNoIndex) vertex_face_[r.vertex[v]] = vertex_face_[v];
  vertex_face_.resize(rs.vertex_id_bound());
  for (Index f = 0; f < faces_.size(); ++f) {
    FaceRecord& rec = faces_[f];
    if (!rec.alive) continue;
    if (rec.point_sphere) {
      rec.rep = r(VertexId{rec.rep}).value;
      continue;
    }
    rec.rep = moved(rec.rep);
    if (!rec.tree || TOPOFUZZ_MUTANT(85)) continue;
    // The treap's shape rests on priorities that are a function of the dart id: rebuild the
    // tree from its boundary, read from its first node (the phi-cycle, now renamed).
    Index first = rec.rep;
    while (nodes_[first].left != kNil) first = nodes_[first].left;
    const Index root = tree_of_run(rs, Dart{first}, Dart{first});
    make_tree(FaceId{f}, root);
  }
}

template <Index T>
bool TreeFaces<T>::operator==(const TreeFaces& o) const {
  // nodes beyond the stored ones are clean: two policies equal up to where they store nodes
  // hold the same trees
  const std::size_t n = std::max(nodes_.size(), o.nodes_.size());
  for (Index d = 0; d < n; ++d)
    if (!(node_or_clean(d) == o.node_or_clean(d))) return false;
  return dart_face_ == o.dart_face_ && vertex_face_ == o.vertex_face_ && faces_ == o.faces_ &&
         free_faces_ == o.free_faces_ && live_faces_ == o.live_faces_;
}

template class TreeFaces<0>;
template class TreeFaces<4>;
template class TreeFaces<64>;

}  // namespace topofuzz
