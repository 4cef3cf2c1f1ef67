#include "topofuzz/oracles/scheme_reference.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "topofuzz/oracles/canonical.hpp"

namespace topofuzz {

namespace {

/// The old mesh as the references read it: dense numbers for its live vertices, edges, darts
/// and faces, traced here (not by the schemes' reader).
struct Old {
  std::vector<Index> vertex;  // per vertex id: dense index (kNoIndex: dead)
  std::vector<Index> edge;    // per edge id: dense index
  std::vector<Index> dart;    // per dart id: dense index
  std::vector<Index> face;    // per dart id: face index
  std::vector<Dart> darts;    // dense index -> dart
  std::vector<VertexId> isolated;
  Index vertices = 0, edges = 0, faces = 0;
};

Old read_old(const RotationSystem& rs) {
  Old o;
  o.vertex.assign(rs.vertex_id_bound(), kNoIndex);
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.has_vertex(VertexId{v})) {
      o.vertex[v] = o.vertices++;
      if (rs.is_isolated(VertexId{v})) o.isolated.push_back(VertexId{v});
    }
  o.edge.assign(rs.edge_id_bound(), kNoIndex);
  o.dart.assign(rs.dart_id_bound(), kNoIndex);
  o.face.assign(rs.dart_id_bound(), kNoIndex);
  for (Index e = 0; e < rs.edge_id_bound(); ++e)
    if (rs.has_edge(EdgeId{e})) {
      o.edge[e] = o.edges++;
      for (Dart d : {Dart::plus(EdgeId{e}), Dart::minus(EdgeId{e})}) {
        o.dart[d.value] = static_cast<Index>(o.darts.size());
        o.darts.push_back(d);
      }
    }
  for (Dart d : o.darts) {
    if (o.face[d.value] != kNoIndex) continue;
    for (Dart x = d; o.face[x.value] == kNoIndex; x = rs.next(x.rev())) o.face[x.value] = o.faces;
    ++o.faces;
  }
  return o;
}

/// Darts in pairs (edge k: 2k and 2k + 1), each with its origin and its rotation successor.
struct Builder {
  std::vector<Index> origin, next;
  Index vertices = 0;
  explicit Builder(std::size_t edges) {
    origin.assign(2 * edges, kNoIndex);
    next.assign(2 * edges, kNoIndex);
  }
  void edge(Index k, Index from, Index to) {
    origin[2 * k] = from;
    origin[2 * k + 1] = to;
  }
  void cycle(std::initializer_list<Index> darts) {
    const Index* p = darts.begin();
    for (std::size_t i = 0; i < darts.size(); ++i) next[p[i]] = p[(i + 1) % darts.size()];
  }
  RotationSystem build() {
    return RotationSystem::from_arrays(vertices, std::move(origin), std::move(next));
  }
};

Dart phi(const RotationSystem& rs, Dart d) { return rs.next(d.rev()); }
Dart phi_inverse(const RotationSystem& rs, Dart d) { return rs.prev(d).rev(); }

/// The Loop split (every edge split, in every face the edge points of consecutive darts
/// joined), defined for any face; the scheme restricts it to triangles.
RotationSystem reference_loop(const RotationSystem& rs) {
  const Old o = read_old(rs);
  const Index D = static_cast<Index>(o.darts.size());
  Builder b(2 * std::size_t{D});
  b.vertices = o.vertices + o.edges;  // old vertices, then one per edge
  auto mid = [&](Dart d) { return o.vertices + o.edge[d.edge().value]; };
  auto H_out = [&](Dart d) { return 2 * o.dart[d.value]; };
  auto H_in = [&](Dart d) { return 2 * o.dart[d.value] + 1; };
  auto I_plus = [&](Dart x) { return 2 * (D + o.dart[x.value]); };
  auto I_minus = [&](Dart x) { return 2 * (D + o.dart[x.value]) + 1; };
  for (Dart d : o.darts) {
    b.edge(o.dart[d.value], o.vertex[rs.origin(d).value], mid(d));
    b.edge(D + o.dart[d.value], mid(d), mid(phi(rs, d)));
    b.next[H_out(d)] = H_out(rs.next(d));
  }
  for (Dart d : o.darts) {
    if (!d.is_plus()) continue;
    const Dart r = d.rev();
    b.cycle({H_in(d), I_minus(phi_inverse(rs, d)), I_plus(d), H_in(r), I_minus(phi_inverse(rs, r)),
             I_plus(r)});
  }
  return b.build();
}

/// Catmull-Clark: old vertices, a point per edge and per face; per old dart d the half-edge
/// H_d from origin(d) to its edge point and the spoke S_d from its face point to it.
RotationSystem reference_catmull_clark(const RotationSystem& rs) {
  const Old o = read_old(rs);
  const Index D = static_cast<Index>(o.darts.size());
  Builder b(2 * std::size_t{D});
  b.vertices = o.vertices + o.edges + o.faces;
  auto mid = [&](Dart d) { return o.vertices + o.edge[d.edge().value]; };
  auto center = [&](Dart d) { return o.vertices + o.edges + o.face[d.value]; };
  auto H_out = [&](Dart d) { return 2 * o.dart[d.value]; };
  auto H_in = [&](Dart d) { return 2 * o.dart[d.value] + 1; };
  auto S_c = [&](Dart d) { return 2 * (D + o.dart[d.value]); };
  auto S_m = [&](Dart d) { return 2 * (D + o.dart[d.value]) + 1; };
  for (Dart d : o.darts) {
    b.edge(o.dart[d.value], o.vertex[rs.origin(d).value], mid(d));
    b.edge(D + o.dart[d.value], center(d), mid(d));
    b.next[H_out(d)] = H_out(rs.next(d));
    b.next[S_c(d)] = S_c(phi_inverse(rs, d));
  }
  for (Dart d : o.darts)
    if (d.is_plus()) b.cycle({H_in(d), S_m(d), H_in(d.rev()), S_m(d.rev())});
  return b.build();
}

/// Applies `f` `k` times.
template <class F>
RotationSystem iterate(const RotationSystem& rs, unsigned k, F&& f) {
  RotationSystem r = rs;
  for (unsigned i = 0; i < k; ++i) r = f(r);
  return r;
}

long long mul(long long a, long long b) {
  long long r = 0;
  if (__builtin_mul_overflow(a, b, &r))
    throw std::overflow_error("the predicted counts leave 63 bits");
  return r;
}
long long power(long long base, unsigned k) {
  long long r = 1;
  for (unsigned i = 0; i < k; ++i) r = mul(r, base);
  return r;
}

}  // namespace

RotationSystem reference_dual(const RotationSystem& rs) {
  const Old o = read_old(rs);
  Builder b(o.edges);
  b.vertices = o.faces + static_cast<Index>(o.isolated.size());
  auto D = [&](Dart x) { return 2 * o.edge[x.edge().value] + (x.is_plus() ? 0u : 1u); };
  for (Dart d : o.darts) {
    if (d.is_plus()) b.edge(o.edge[d.edge().value], o.face[d.value], o.face[d.rev().value]);
    b.next[D(d)] = D(phi_inverse(rs, d));
  }
  return b.build();
}

RotationSystem reference_ambo(const RotationSystem& rs) {
  const Old o = read_old(rs);
  Builder b(o.darts.size());
  b.vertices = o.edges + static_cast<Index>(o.isolated.size());
  auto plus = [&](Dart x) { return 2 * o.dart[x.value]; };
  auto minus = [&](Dart x) { return 2 * o.dart[x.value] + 1; };
  for (Dart d : o.darts)
    b.edge(o.dart[d.value], o.edge[d.edge().value], o.edge[phi_inverse(rs, d).edge().value]);
  for (Dart d : o.darts) {
    if (!d.is_plus()) continue;
    const Dart r = d.rev();
    b.cycle({plus(d), minus(phi(rs, d)), plus(r), minus(phi(rs, r))});
  }
  return b.build();
}

RotationSystem reference_kis(const RotationSystem& rs) {
  const Old o = read_old(rs);
  const Index D = static_cast<Index>(o.darts.size());
  Builder b(std::size_t{o.edges} + D);
  b.vertices = o.vertices + o.faces;
  auto old_dart = [&](Dart x) { return 2 * o.edge[x.edge().value] + (x.is_plus() ? 0u : 1u); };
  auto K_c = [&](Dart d) { return 2 * (o.edges + o.dart[d.value]); };
  auto K_v = [&](Dart d) { return 2 * (o.edges + o.dart[d.value]) + 1; };
  for (Dart d : o.darts) {
    if (d.is_plus())
      b.edge(o.edge[d.edge().value], o.vertex[rs.origin(d).value], o.vertex[rs.target(d).value]);
    b.edge(o.edges + o.dart[d.value], o.vertices + o.face[d.value], o.vertex[rs.origin(d).value]);
    b.next[old_dart(d)] = K_v(rs.next(d));
    b.next[K_v(d)] = old_dart(d);
    b.next[K_c(d)] = K_c(phi_inverse(rs, d));
  }
  return b.build();
}

RotationSystem reference_scheme(const RotationSystem& rs, SchemeKind kind) {
  switch (kind) {
    case SchemeKind::dual: return reference_dual(rs);
    case SchemeKind::mid_edge: return reference_ambo(rs);
    case SchemeKind::catmull_clark: return reference_catmull_clark(rs);
    case SchemeKind::doo_sabin:
    case SchemeKind::doo_sabin_2: return reference_ambo(reference_ambo(rs));
    case SchemeKind::vertex_truncation: return reference_dual(reference_kis(reference_dual(rs)));
    case SchemeKind::loop: return reference_loop(rs);
    case SchemeKind::sqrt3: return reference_kis(reference_dual(rs));
  }
  return rs;
}

Counts predict_scheme_counts(SchemeKind kind, const Counts& before, long long point_spheres,
                             unsigned levels) {
  if (levels == 0) return before;
  const long long V = before.V, E = before.E, F = before.F, P = point_spheres;
  const long long chi = V - E + F, T = F - P;
  Counts c = before;
  auto from_v = [&](long long v, long long e) { c.V = v, c.E = e, c.F = chi - v + e; };
  auto from_f = [&](long long f, long long e) { c.F = f, c.E = e, c.V = chi - f + e; };
  const unsigned k = levels;
  switch (kind) {
    case SchemeKind::dual:
      if (k % 2 == 1) c.V = F, c.F = V;
      break;
    case SchemeKind::mid_edge: from_v(mul(power(2, k - 1), E) + P, mul(power(2, k), E)); break;
    case SchemeKind::catmull_clark:
      from_f(mul(2, mul(power(4, k - 1), E)) + P, mul(power(4, k), E));
      break;
    case SchemeKind::doo_sabin:
    case SchemeKind::doo_sabin_2:
      from_v(mul(2, mul(power(4, k - 1), E)) + P, mul(power(4, k), E));
      break;
    case SchemeKind::vertex_truncation:
      from_v(mul(2, mul(power(3, k - 1), E)) + P, mul(power(3, k), E));
      break;
    case SchemeKind::loop: from_f(mul(power(4, k), T) + P, mul(power(4, k), E)); break;
    case SchemeKind::sqrt3: from_f(mul(power(3, k), T) + P, mul(power(3, k), E)); break;
  }
  return c;
}

Verdict check_scheme(const RotationSystem& before, const RotationSystem& after, SchemeKind kind,
                     unsigned levels, bool reference) {
  const std::string name(scheme_spec(kind).name);
  const EulerSummary b = euler_summary(before), a = euler_summary(after);
  Counts want = predict_scheme_counts(
      kind, b.totals, static_cast<long long>(before.isolated_vertex_count()), levels);
  const std::string what = name + " x" + std::to_string(levels) + " on " + to_string(b.totals);
  if (a.totals.V != want.V || a.totals.E != want.E || a.totals.F != want.F)
    if (auto v = violated(
            "scheme", "counts",
            what + ": got " + to_string(a.totals) + ", the formula gives " + to_string(want)))
      return v;
  if (a.totals.C != b.totals.C || a.totals.G != b.totals.G)
    if (auto v = violated("scheme", "surface",
                          what + ": got " + to_string(a.totals) +
                              ", a scheme keeps the components and the genus"))
      return v;
  if (reference) {
    const RotationSystem ref =
        iterate(before, levels, [&](const RotationSystem& r) { return reference_scheme(r, kind); });
    if (!isomorphic(after, ref))
      if (auto v = violated("scheme", "reference",
                            what + ": the result (" + to_string(a.totals) +
                                ") is not isomorphic to the reference construction (" +
                                to_string(euler_summary(ref).totals) + ")"))
        return v;
  }
  return std::nullopt;
}

}  // namespace topofuzz
