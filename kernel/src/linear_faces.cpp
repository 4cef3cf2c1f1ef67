#include "topofuzz/kernel/linear_faces.hpp"

#include "topofuzz/kernel/detail/reserve.hpp"
#include "topofuzz/kernel/walk_guard.hpp"

namespace topofuzz {

// ---- face records ---------------------------------------------------------------------

void LinearFaces::reserve_face() {
  if (free_faces_.empty()) detail::reserve_more(faces_, 1);
  // Invariant: free_faces_ can hold every id, so free_face() never allocates.
  if (free_faces_.capacity() < faces_.capacity()) free_faces_.reserve(faces_.capacity());
}

FaceId LinearFaces::allocate_face() noexcept {
  Index id;
  if (!free_faces_.empty()) {
    id = free_faces_.back();
    free_faces_.pop_back();
  } else {
    id = static_cast<Index>(faces_.size());
    faces_.emplace_back();  // reserved by reserve_face()
  }
  faces_[id] = FaceRecord{0, kNoIndex, true, false};
  ++live_faces_;
  return FaceId{id};
}

void LinearFaces::free_face(FaceId f) noexcept {
  if (!has_face(f)) return;  // only a mutant frees a dead face
  faces_[f.value] = FaceRecord{};
  free_faces_.push_back(f.value);  // capacity kept >= faces_.size()
  if (!TOPOFUZZ_MUTANT(27)) --live_faces_;
}

void LinearFaces::make_point_sphere(FaceId f, VertexId v) noexcept {
  faces_[f.value].degree = 0;
  faces_[f.value].rep = v.value;
  faces_[f.value].point_sphere = true;
  if (v.value < vertex_face_.size()) vertex_face_[v.value] = f.value;
}

void LinearFaces::make_polygon(FaceId f, Dart rep, Index degree) noexcept {
  faces_[f.value].degree = degree;
  faces_[f.value].rep = rep.value;
  faces_[f.value].point_sphere = false;
}

void LinearFaces::relabel_run(const RotationSystem& rs, Dart first, Dart stop,
                              FaceId f) noexcept {
  // a valid face reaches `stop`; the guard only stops a corrupted one
  detail::WalkGuard guard("LinearFaces::relabel_run", rs.dart_id_bound());
  for (Dart d = first; d != stop && d.valid() && guard.step(); d = rs.phi(d)) {
    dart_face_[d.value] = f.value;
    ++counters_.darts_visited;
    ++counters_.darts_relabelled;
  }
}

bool LinearFaces::split(const RotationSystem& rs, FaceId old, Dart a, VertexId va, Dart b,
                        VertexId vb, Index total) noexcept {
  // Walk both orbits in lockstep until one closes: O(min(s1, s2)).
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
        detail::walk_overrun("LinearFaces::split (both orbits)", rs.dart_id_bound());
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
  if (TOPOFUZZ_MUTANT(15) && a.valid() && b.valid()) a_smaller = !a_smaller;
  const Dart small_dart = a_smaller ? a : b, large_dart = a_smaller ? b : a;
  const VertexId small_vertex = a_smaller ? va : vb, large_vertex = a_smaller ? vb : va;

  const FaceId fresh = allocate_face();
  if (small_dart.valid()) {
    dart_face_[small_dart.value] = fresh.value;
    ++counters_.darts_relabelled;
    relabel_run(rs, rs.phi(small_dart), small_dart, fresh);
    make_polygon(fresh, small_dart, small);
  } else {
    make_point_sphere(fresh, small_vertex);
  }
  if (large_dart.valid())
    make_polygon(old, large_dart, total - small + (TOPOFUZZ_MUTANT(18) ? 1 : 0));
  else
    make_point_sphere(old, large_vertex);
  return !small_dart.valid() || !large_dart.valid();
}

void LinearFaces::rebuild(const RotationSystem& rs) {
  *this = LinearFaces{};
  dart_face_.assign(rs.dart_id_bound(), kNoIndex);
  vertex_face_.assign(rs.vertex_id_bound(), kNoIndex);
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.is_isolated(VertexId{v})) {
      reserve_face();
      make_point_sphere(allocate_face(), VertexId{v});
    }
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    const Dart start{i};
    if (!rs.has_dart(start) || dart_face_[i] != kNoIndex) continue;
    reserve_face();
    const FaceId f = allocate_face();
    Index degree = 0;
    rs.for_each_dart_of_face(start, [&](Dart d) {
      dart_face_[d.value] = f.value;
      ++degree;
    });
    make_polygon(f, start, degree);
  }
}

// ---- vertices -------------------------------------------------------------------------

void LinearFaces::prepare_vertex(const RotationSystem&) {
  reserve_face();
  detail::reserve_more(vertex_face_, 1);
}

void LinearFaces::after_create_vertex(const RotationSystem&, VertexId v) noexcept {
  vertex_face_.push_back(kNoIndex);  // reserved
  if (TOPOFUZZ_MUTANT(20)) return;
  make_point_sphere(allocate_face(), v);
  if (TOPOFUZZ_MUTANT(21)) {
    reserve_face();
    make_point_sphere(allocate_face(), v);
  }
}

void LinearFaces::before_delete_vertex(const RotationSystem&, VertexId v) noexcept {
  if (!TOPOFUZZ_MUTANT(19)) free_face(FaceId{vertex_face_[v.value]});
  if (TOPOFUZZ_MUTANT(72)) free_faces_.push_back(vertex_face_[v.value]);
  vertex_face_[v.value] = kNoIndex;
}

// ---- INSERTEDGE -----------------------------------------------------------------------

LinearFaces::InsertPlan LinearFaces::prepare_insert(const RotationSystem& rs, Corner c1,
                                                    Corner c2) {
  InsertPlan plan{face_of(rs, c1), face_of(rs, c2)};
  detail::reserve_more(dart_face_, 2);
  if (plan.face1 == plan.face2) reserve_face();
  return plan;
}

InsertCase LinearFaces::after_insert(const RotationSystem& rs, EdgeId e,
                                     InsertPlan& plan) noexcept {
  const Dart plus = Dart::plus(e), minus = Dart::minus(e);
  dart_face_.push_back(plan.face1.value);  // reserved
  dart_face_.push_back(plan.face1.value);
  const bool had_point_sphere = is_point_sphere(plan.face1) || is_point_sphere(plan.face2);
  // The ends are no longer isolated.
  if (!TOPOFUZZ_MUTANT(23)) {
    vertex_face_[rs.origin(plus).value] = kNoIndex;
    vertex_face_[rs.origin(minus).value] = kNoIndex;
  }

  if (plan.face1 == plan.face2) {
    // One face becomes the orbits of k+ and k-.
    split(rs, plan.face1, plus, VertexId{}, minus, VertexId{},
          static_cast<Index>(degree(plan.face1) + 2));
    return InsertCase::split_face;
  }
  // Two faces become one: rev(d1) k+ [face2's darts] k- [face1's darts].
  const Index d1 = faces_[plan.face1.value].degree, d2 = faces_[plan.face2.value].degree;
  const bool keep1 = d1 >= d2;
  const FaceId kept = keep1 ? plan.face1 : plan.face2, gone = keep1 ? plan.face2 : plan.face1;
  if (keep1 != TOPOFUZZ_MUTANT(16))
    relabel_run(rs, rs.phi(plus), minus, kept);  // face2's darts
  else
    relabel_run(rs, rs.phi(minus), plus, kept);  // face1's darts
  dart_face_[plus.value] = dart_face_[minus.value] = kept.value;
  if (TOPOFUZZ_MUTANT(73) && has_face(gone)) {
    faces_[gone.value] = FaceRecord{};
    --live_faces_;
  } else {
    free_face(gone);
  }
  make_polygon(kept, plus, d1 + d2 + (TOPOFUZZ_MUTANT(17) ? 1 : 2));
  if (had_point_sphere && TOPOFUZZ_MUTANT(24)) return InsertCase::add_handle;
  return had_point_sphere ? InsertCase::join_components : InsertCase::merge_faces;
}

// ---- DELETEEDGE -----------------------------------------------------------------------

LinearFaces::DeletePlan LinearFaces::prepare_delete(const RotationSystem&,
                                                    const DeleteContext& ctx) {
  DeletePlan plan{face_of(Dart::plus(ctx.edge)), face_of(Dart::minus(ctx.edge)), FaceId{}};
  if (plan.face_plus == plan.face_minus) reserve_face();
  return plan;
}

void LinearFaces::before_delete(const RotationSystem& rs, const DeleteContext& ctx,
                                DeletePlan& plan) noexcept {
  if (plan.face_plus == plan.face_minus) return;
  // Merge: relabel the smaller face while it is still its own orbit.
  const bool keep_plus = degree(plan.face_plus) >= degree(plan.face_minus);
  plan.kept = keep_plus ? plan.face_plus : plan.face_minus;
  const Dart start = keep_plus ? Dart::minus(ctx.edge) : Dart::plus(ctx.edge);
  dart_face_[start.value] = plan.kept.value;
  ++counters_.darts_relabelled;
  relabel_run(rs, rs.phi(start), start, plan.kept);
}

DeleteCase LinearFaces::after_delete(const RotationSystem& rs, const DeleteContext& ctx,
                                     DeletePlan& plan) noexcept {
  const auto seed = [&](Corner c) { return c.is_vertex() ? Dart{} : rs.next(c.dart()); };
  const Dart a = seed(ctx.left_plus), b = seed(ctx.left_minus);
  dart_face_[Dart::plus(ctx.edge).value] = kNoIndex;
  dart_face_[Dart::minus(ctx.edge).value] = kNoIndex;

  if (plan.face_plus != plan.face_minus) {
    const Index total =
        faces_[plan.face_plus.value].degree + faces_[plan.face_minus.value].degree - 2;
    free_face(plan.kept == plan.face_plus ? plan.face_minus : plan.face_plus);
    if (total == 0 || (TOPOFUZZ_MUTANT(22) && total == 1))  // a lone self-loop went
      make_point_sphere(plan.kept, rs.corner_vertex(ctx.left_plus));
    else
      make_polygon(plan.kept, TOPOFUZZ_MUTANT(26) ? Dart::plus(ctx.edge) : (a.valid() ? a : b), total);
    return DeleteCase::merge_faces;
  }
  const Index total = faces_[plan.face_plus.value].degree - 2;
  const Dart b_seed = TOPOFUZZ_MUTANT(28) ? a : b;
  const bool point_sphere = split(rs, plan.face_plus, a, ctx.left_plus.vertex(), b_seed,
                                  ctx.left_minus.vertex(), total);
  if (TOPOFUZZ_MUTANT(25)) return DeleteCase::merge_faces;
  return point_sphere ? DeleteCase::split_component : DeleteCase::split_face;
}

void LinearFaces::after_compact(const RotationSystem& rs, const Renaming& r) noexcept {
  // ids only move down: one forward pass per array
  for (Index e = 0; e < r.edge.size(); ++e) {
    if (r.edge[e] == kNoIndex) continue;
    for (Index side = 0; side < 2; ++side)
      dart_face_[2 * r.edge[e] + side] = dart_face_[2 * e + side];
  }
  dart_face_.resize(rs.dart_id_bound());
  for (Index v = 0; v < r.vertex.size(); ++v)
    if (r.vertex[v] != kNoIndex) vertex_face_[r.vertex[v]] = vertex_face_[v];
  vertex_face_.resize(rs.vertex_id_bound());
  for (FaceRecord& f : faces_) {
    if (!f.alive) continue;
    if (f.point_sphere)
      f.rep = r(VertexId{f.rep}).value;
    else if (!TOPOFUZZ_MUTANT(84))
      f.rep = r(Dart{f.rep}).value;
  }
}

}  // namespace topofuzz
