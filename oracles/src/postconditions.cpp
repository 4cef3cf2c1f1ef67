#include "topofuzz/oracles/postconditions.hpp"

#include <vector>

namespace topofuzz {

namespace {

Verdict fail(const char* rule, std::string msg) {
  return violated("postcondition", rule, std::move(msg));
}

std::string n(std::size_t x) { return std::to_string(x); }

}  // namespace

std::size_t trace_degree(const RotationSystem& rs, Dart seed, Dart other, bool* contains) {
  if (contains) *contains = false;
  if (!seed.valid()) return 0;
  std::size_t n = 0;
  Dart d = seed;
  do {
    if (contains && d == other) *contains = true;
    ++n;
    d = rs.phi(d);
  } while (d != seed && d.valid() && n <= rs.dart_count());
  return n;
}

Dart corner_seed(const RotationSystem& rs, Corner c) {
  return c.is_vertex() ? Dart{} : rs.next(c.dart());
}

bool connected_without(const RotationSystem& rs, VertexId from, VertexId to, EdgeId skip) {
  std::vector<bool> seen(rs.vertex_id_bound(), false);
  std::vector<VertexId> stack{from};
  seen[from.value] = true;
  while (!stack.empty()) {
    const VertexId v = stack.back();
    stack.pop_back();
    if (v == to) return true;
    rs.for_each_dart_at(v, [&](Dart d) {
      if (d.edge() == skip) return;
      const VertexId w = rs.target(d);
      if (!seen[w.value]) {
        seen[w.value] = true;
        stack.push_back(w);
      }
    });
  }
  return false;
}

Counts counts_of(const RotationSystem& rs) { return euler_summary(rs).totals; }

namespace {
/// The checks both operators share: the counts as predicted, the policy's report
/// compatible with the truth.
template <class Case>
Verdict check_counts_and_case(const RotationSystem& rs, const std::string& what, Case truth,
                              Case reported, const Counts& predicted) {
  const Counts now = counts_of(rs);
  if (now != predicted)
    return fail("counts", what + " (" + std::string(to_string(truth)) + ") should give " +
                              to_string(predicted) + ", gave " + to_string(now));
  if (!compatible(reported, truth))
    return fail("reported_case", what + " is a " + std::string(to_string(truth)) +
                                     " but the policy reported " + std::string(to_string(reported)));
  return std::nullopt;
}

}  // namespace

InsertPrediction predict_insert(const RotationSystem& rs, Corner c1, Corner c2) {
  InsertPrediction p;
  p.c1 = c1;
  p.c2 = c2;
  p.before = counts_of(rs);
  const Dart s1 = corner_seed(rs, c1), s2 = corner_seed(rs, c2);
  bool same = false;
  if (c1.is_vertex() || c2.is_vertex()) {
    same = c1 == c2;  // the same isolated vertex; else a point-sphere meets another face
    p.degree1 = trace_degree(rs, s1, Dart{}, nullptr);
    p.degree2 = trace_degree(rs, s2, Dart{}, nullptr);
  } else {
    p.degree1 = trace_degree(rs, s1, s2, &same);
    p.degree2 = same ? p.degree1 : trace_degree(rs, s2, Dart{}, nullptr);
  }
  p.after = p.before;
  p.after.E += 1;
  if (same) {
    p.kind = InsertCase::split_face;
    p.after.F += 1;
  } else {
    const VertexId u = rs.corner_vertex(c1), w = rs.corner_vertex(c2);
    const bool one_component = connected_without(rs, u, w, EdgeId{});
    p.kind = one_component ? InsertCase::add_handle : InsertCase::join_components;
    p.after.F -= 1;
    if (one_component)
      p.after.G += 1;
    else
      p.after.C -= 1;
  }
  return p;
}

Verdict check_insert(const RotationSystem& rs, const InsertPrediction& p, const InsertResult& r) {
  const std::string what = "INSERTEDGE " + to_string(p.c1) + " " + to_string(p.c2);
  if (auto v = check_counts_and_case(rs, what, p.kind, r.kind, p.after)) return v;
  const Dart plus = Dart::plus(r.edge), minus = Dart::minus(r.edge);
  bool together = false;
  const std::size_t dp = trace_degree(rs, plus, minus, &together);
  if (p.kind == InsertCase::split_face) {
    const std::size_t dm = trace_degree(rs, minus, Dart{}, nullptr);
    if (together || dp + dm != p.degree1 + 2)
      return fail("split_degrees", what + " split a face of degree " + n(p.degree1) +
                                       " into faces of degree " + n(dp) + " and " + n(dm) +
                                       (together ? " (the same face)" : ""));
  } else if (!together || dp != p.degree1 + p.degree2 + 2) {
    return fail("merge_degree", what + " merged faces of degree " + n(p.degree1) + " and " +
                                    n(p.degree2) + " into degree " + n(dp) +
                                    (together ? "" : " (k+ and k- on different faces)"));
  }
  return std::nullopt;
}

DeletePrediction predict_delete(const RotationSystem& rs, EdgeId e) {
  DeletePrediction p;
  p.edge = e;
  p.before = counts_of(rs);
  const Dart plus = Dart::plus(e), minus = Dart::minus(e);
  bool same = false;
  p.degree_plus = trace_degree(rs, plus, minus, &same);
  p.degree_minus = same ? p.degree_plus : trace_degree(rs, minus, Dart{}, nullptr);
  p.after = p.before;
  p.after.E -= 1;
  if (!same) {
    p.kind = DeleteCase::merge_faces;
    p.after.F -= 1;
  } else {
    const bool still = connected_without(rs, rs.origin(plus), rs.origin(minus), e);
    p.kind = still ? DeleteCase::remove_handle : DeleteCase::split_component;
    p.after.F += 1;
    if (still)
      p.after.G -= 1;
    else
      p.after.C += 1;
  }
  return p;
}

Verdict check_delete(const RotationSystem& rs, const DeletePrediction& p, const DeleteResult& r) {
  const std::string what = "DELETEEDGE " + std::to_string(p.edge.value);
  if (auto v = check_counts_and_case(rs, what, p.kind, r.kind, p.after)) return v;
  const Dart a = corner_seed(rs, r.left_plus), b = corner_seed(rs, r.left_minus);
  bool together = false;
  const std::size_t da = trace_degree(rs, a, b, &together);
  if (p.kind == DeleteCase::merge_faces) {
    const std::size_t expect = p.degree_plus + p.degree_minus - 2;
    const bool same_face = (a.valid() && together) || r.left_plus == r.left_minus;
    if (da != expect || !same_face)
      return fail("merge_degree", what + " merged faces of degree " + n(p.degree_plus) + " and " +
                                      n(p.degree_minus) + " into degree " + n(da) +
                                      (same_face ? "" : " (its corners on different faces)"));
  } else {
    const std::size_t db = trace_degree(rs, b, Dart{}, nullptr);
    const bool distinct = !(a.valid() && together) && !(r.left_plus == r.left_minus);
    if (!distinct || da + db + 2 != p.degree_plus)
      return fail("split_degrees", what + " split a face of degree " + n(p.degree_plus) +
                                       " into faces of degree " + n(da) + " and " + n(db) +
                                       (distinct ? "" : " (the same face)"));
  }
  return std::nullopt;
}

}  // namespace topofuzz
