#include "topofuzz/oracles/validity.hpp"

#include <string>

#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz {

namespace {

std::string num(long long i) { return std::to_string(i); }

std::size_t sz(int i) { return static_cast<std::size_t>(i); }

bool in_range(int i, std::size_t n) { return i >= 0 && sz(i) < n; }

}  // namespace

// ---- the kernel's arrays ----------------------------------------------------------------

namespace {

/// Every rule of check_rotation_system in two tight passes over the raw arrays; false at the
/// first violation (the detailed pass then names it). About 3x faster than the named pass.
bool rotation_system_holds(const RotationSystem& rs) {
  const std::vector<Index>& next = rs.raw_next();
  const std::vector<Index>& prev = rs.raw_prev();
  const std::vector<Index>& origin = rs.raw_origin();
  const std::vector<Index>& first = rs.raw_first();
  const std::vector<Index>& valence = rs.raw_valence();
  const std::size_t n = next.size(), nv = first.size();
  constexpr Index kDead = 0xFFFFFFFEu;
  std::vector<Index> seen(nv, 0);  // darts counted per vertex
  std::size_t live = 0;
  for (std::size_t d = 0; d < n; ++d) {
    const Index o = origin[d];
    if ((o == kNoIndex) != (origin[d ^ 1] == kNoIndex)) return false;
    if (o == kNoIndex) continue;
    const Index x = next[d];
    if (o >= nv || first[o] == kDead || x >= n || prev[x] != d || origin[x] != o) return false;
    ++seen[o];
    ++live;
  }
  if (live != rs.dart_count()) return false;
  std::size_t vertices = 0, isolated = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    const Index f = first[v];
    if (f == kDead) continue;
    ++vertices;
    if (valence[v] != seen[v]) return false;
    if (f == kNoIndex) {
      ++isolated;
      if (seen[v] != 0) return false;
      continue;
    }
    if (f >= n || origin[f] != v) return false;
    Index cycle = 0, d = f;  // the rotation from the first dart must hold every dart of v
    do {
      d = next[d];
      ++cycle;
    } while (d != f && cycle <= seen[v]);
    if (cycle != seen[v]) return false;
  }
  return vertices == rs.vertex_count() && isolated == rs.isolated_vertex_count();
}

}  // namespace

Verdict check_rotation_system(const RotationSystem& rs) {
  if (rotation_system_holds(rs)) return std::nullopt;
  auto fail = [](const char* rule, std::string msg) {
    return violated("rotation_system", rule, std::move(msg));
  };
  std::vector<std::size_t> darts_at(rs.vertex_id_bound(), 0);
  std::size_t live_darts = 0;
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    const Dart d{i};
    if (rs.has_dart(d) != rs.has_dart(d.rev()))
      return fail("two_darts_per_edge", "edge " + num(d.edge().value) + " has only one live dart");
    if (!rs.has_dart(d)) continue;
    ++live_darts;
    const VertexId v = rs.origin(d);
    if (!rs.has_vertex(v))
      return fail("origin_is_live", "dart " + to_string(d) + " leaves dead vertex " + to_string(v));
    ++darts_at[v.value];
    const Dart n = rs.next(d), p = rs.prev(d);
    if (!rs.has_dart(n) || !rs.has_dart(p))
      return fail("links_are_live", "dart " + to_string(d) + " links to a dead dart");
    if (rs.prev(n) != d)
      return fail("prev_inverts_next", "prev(next(" + to_string(d) + ")) is " +
                                           to_string(rs.prev(n)));
    if (rs.origin(n) != v)
      return fail("rotation_stays_at_vertex", "next(" + to_string(d) + ") = " + to_string(n) +
                                                  " leaves " + to_string(rs.origin(n)) +
                                                  ", not " + to_string(v));
  }
  if (live_darts != rs.dart_count())
    return fail("counts", "edge count says " + num(static_cast<long long>(rs.edge_count())) +
                              " edges, " + num(static_cast<long long>(live_darts)) +
                              " darts are live");
  std::size_t live_vertices = 0, isolated = 0;
  for (Index i = 0; i < rs.vertex_id_bound(); ++i) {
    const VertexId v{i};
    if (!rs.has_vertex(v)) continue;
    ++live_vertices;
    if (rs.valence(v) != darts_at[i])
      return fail("valence", "vertex " + to_string(v) + " records valence " +
                                 num(static_cast<long long>(rs.valence(v))) + ", " +
                                 num(static_cast<long long>(darts_at[i])) + " darts leave it");
    if (rs.is_isolated(v)) {
      ++isolated;
      if (darts_at[i] != 0)
        return fail("isolated_has_no_darts", "vertex " + to_string(v) +
                                                 " has no first dart but darts leave it");
      continue;
    }
    const Dart first = rs.first_dart(v);
    if (!rs.has_dart(first) || rs.origin(first) != v)
      return fail("first_dart_at_vertex", "the first dart of " + to_string(v) + " is " +
                                              to_string(first) + ", which does not leave it");
    std::size_t cycle = 0;
    rs.for_each_dart_at(v, [&](Dart) { ++cycle; });
    if (cycle != darts_at[i])
      return fail("one_rotation_per_vertex",
                  "the rotation at " + to_string(v) + " is a cycle of " +
                      num(static_cast<long long>(cycle)) + " darts, but " +
                      num(static_cast<long long>(darts_at[i])) + " darts leave it");
  }
  if (live_vertices != rs.vertex_count() || isolated != rs.isolated_vertex_count())
    return fail("counts", "vertex counts disagree with the live vertices");
  return std::nullopt;
}

// ---- adjacency lists (§4.2.1) -----------------------------------------------------------

Verdict validate_adjacency(const model::AdjacencyLists& a) {
  auto fail = [](const char* rule, std::string msg) {
    return violated("adjacency", rule, std::move(msg));
  };
  auto name = [](model::End d) { return num(d.edge) + (d.plus ? "+" : "-"); };
  std::vector<std::array<int, 2>> seen(a.ends.size(), {0, 0});
  for (std::size_t v = 0; v < a.lists.size(); ++v) {
    if (!a.lists[v]) continue;
    for (const model::End& d : *a.lists[v]) {
      if (!in_range(d.edge, a.ends.size()) || a.ends[sz(d.edge)].first < 0)
        return fail("rule1_two_directed_edges", "the list of v" + num(static_cast<long long>(v)) +
                                                    " holds " + name(d) + " of a missing edge");
      const int from = d.plus ? a.ends[sz(d.edge)].first : a.ends[sz(d.edge)].second;
      if (from != static_cast<int>(v))
        return fail("rule2_only_own_directed_edges",
                    "the list of v" + num(static_cast<long long>(v)) + " holds " + name(d) +
                        ", which leaves v" + num(from));
      if (++seen[sz(d.edge)][d.plus ? 0 : 1] > 1)
        return fail("rule2_unique_rotation", "directed edge " + name(d) +
                                                 " appears twice in the list of v" +
                                                 num(static_cast<long long>(v)));
    }
  }
  for (std::size_t e = 0; e < a.ends.size(); ++e) {
    const auto [u, w] = a.ends[e];
    if (u < 0 && w < 0) continue;
    for (int s = 0; s < 2; ++s) {
      const int v = s == 0 ? u : w;
      if (!in_range(v, a.lists.size()) || !a.lists[sz(v)])
        return fail("rule1_two_directed_edges",
                    "edge " + num(static_cast<long long>(e)) + " ends at missing vertex v" + num(v));
      if (seen[e][sz(s)] != 1)
        return fail("rule2_all_directed_edges",
                    "directed edge " + num(static_cast<long long>(e)) + (s == 0 ? "+" : "-") +
                        " is missing from the list of v" + num(v));
    }
  }
  return std::nullopt;
}

// ---- winged-edge: E-Validity (Fig. 4.2) ---------------------------------------------------

Verdict e_validity(const WingedEdgeTable& t) {
  auto fail = [](const char* rule, std::string msg) {
    return violated("e_validity", rule, std::move(msg));
  };
  const std::size_t m = t.edges.size(), n = t.vertices.size();
  auto name = [](WingedRef r) { return "e" + num(r.edge) + (r.at_start ? "+" : "-"); };
  auto key = [](WingedRef r) { return 2 * sz(r.edge) + (r.at_start ? 0 : 1); };
  auto origin = [&](WingedRef r) {
    return r.at_start ? t.edges[sz(r.edge)].vstart : t.edges[sz(r.edge)].vend;
  };
  auto next = [&](WingedRef r) {
    return r.at_start ? t.edges[sz(r.edge)].nccw : t.edges[sz(r.edge)].ncw;
  };
  auto prev = [&](WingedRef r) {
    return r.at_start ? t.edges[sz(r.edge)].pcw : t.edges[sz(r.edge)].pccw;
  };
  auto face = [&](WingedRef r) {
    return r.at_start ? t.edges[sz(r.edge)].fccw : t.edges[sz(r.edge)].fcw;
  };
  // References must name existing elements before anything is followed.
  for (std::size_t e = 0; e < m; ++e) {
    const auto& r = t.edges[e];
    const auto en = [&] {
      return "edge node e" + num(static_cast<long long>(e));
    };  // built only on failure
    if (!in_range(r.vstart, n) || !in_range(r.vend, n))
      return fail("references_exist", en() + " names a missing end vertex");
    for (WingedRef x : {r.ncw, r.pcw, r.nccw, r.pccw})
      if (!in_range(x.edge, m)) return fail("references_exist", en() + " names a missing edge");
    if (!in_range(r.fcw, sz(t.face_count)) || !in_range(r.fccw, sz(t.face_count)))
      return fail("references_exist", en() + " names a missing face");
  }
  for (std::size_t v = 0; v < n; ++v)
    if (t.vertices[v].edge != -1 && !in_range(t.vertices[v].edge, m))
      return fail("references_exist", "vertex v" + num(static_cast<long long>(v)) +
                                          " names a missing edge");

  std::vector<bool> vertex_marked(n, false), marked(2 * m, false);
  auto vertex_trace = [&](int v0, WingedRef e0) -> Verdict {
    WingedRef e = next(e0);
    std::size_t steps = 0;
    while (!(e == e0)) {
      if (origin(e) != v0)
        return fail("rotation_at_vertex", "the rotation at v" + num(v0) + " reaches " + name(e) +
                                              ", which leaves v" + num(origin(e)));
      if (marked[key(e)] || ++steps > 2 * m)
        return fail("one_rotation_per_vertex", "directed edge " + name(e) +
                                                   " is reached twice in the rotation at v" +
                                                   num(v0) + ": not manifold");
      marked[key(e)] = true;
      e = next(e);
    }
    marked[key(e0)] = true;
    return std::nullopt;
  };
  for (std::size_t e = 0; e < m; ++e) {
    for (WingedRef r : {WingedRef{static_cast<int>(e), true}, WingedRef{static_cast<int>(e), false}}) {
      const int v = origin(r);
      if (!vertex_marked[sz(v)]) {
        vertex_marked[sz(v)] = true;
        if (auto bad = vertex_trace(v, r)) return bad;
      } else if (!marked[key(r)]) {
        return fail("one_rotation_per_vertex",
                    "vertex v" + num(v) + " is marked but directed edge " + name(r) +
                        " is not in its rotation: the darts at v" + num(v) +
                        " form more than one cycle, not manifold");
      }
    }
  }
  // The remaining components: prev, the vertex list and the faces.
  for (std::size_t e = 0; e < m; ++e)
    for (WingedRef r : {WingedRef{static_cast<int>(e), true}, WingedRef{static_cast<int>(e), false}})
      if (!(prev(next(r)) == r))
        return fail("prev_inverts_next", "prev(next(" + name(r) + ")) is " + name(prev(next(r))));
  for (std::size_t v = 0; v < n; ++v) {
    const WingedRef r = t.vertices[v];
    if (r.edge == -1) {
      if (vertex_marked[v])
        return fail("isolated_vertex", "v" + num(static_cast<long long>(v)) +
                                           " is listed as isolated but has edges");
    } else if (origin(r) != static_cast<int>(v)) {
      return fail("vertex_edge", "v" + num(static_cast<long long>(v)) + " names " + name(r) +
                                     ", which does not leave it");
    }
  }
  std::vector<std::size_t> per_face(sz(t.face_count), 0);
  for (std::size_t e = 0; e < m; ++e)
    for (WingedRef r : {WingedRef{static_cast<int>(e), true}, WingedRef{static_cast<int>(e), false}})
      ++per_face[sz(face(r))];
  std::vector<bool> traced(2 * m, false);
  for (std::size_t e = 0; e < m; ++e)
    for (WingedRef r : {WingedRef{static_cast<int>(e), true}, WingedRef{static_cast<int>(e), false}}) {
      if (traced[key(r)]) continue;
      std::size_t len = 0;
      WingedRef d = r;
      do {
        if (face(d) != face(r))
          return fail("face_components", "the face walk from " + name(r) + " (face " +
                                              num(face(r)) + ") reaches " + name(d) +
                                              " of face " + num(face(d)));
        traced[key(d)] = true;
        ++len;
        d = next(WingedRef{d.edge, !d.at_start});
      } while (!(d == r));
      if (len != per_face[sz(face(r))])
        return fail("face_components", "face " + num(face(r)) + " holds " +
                                           num(static_cast<long long>(per_face[sz(face(r))])) +
                                           " directed edges but its walk from " + name(r) +
                                           " has " + num(static_cast<long long>(len)));
    }
  for (int f = 0; f < t.face_count; ++f)
    if (per_face[sz(f)] == 0)
      return fail("face_components", "face " + num(f) + " has no directed edge");
  return std::nullopt;
}

// ---- DLFL: F-Validity (Fig. 4.4) ----------------------------------------------------------

Verdict f_validity(const DlflStructure& D) {
  auto fail = [](const char* rule, std::string msg) {
    return violated("f_validity", rule, std::move(msg));
  };
  const std::size_t nf = D.faces.size(), ne = D.edges.size(), nv = D.vertices.size();
  auto item_at = [&](DlflPointer p) -> const DlflItem& {
    return D.faces[sz(p.face)].boundary[sz(p.position)];
  };
  auto valid_item = [&](DlflPointer p) {
    return in_range(p.face, nf) && in_range(p.position, D.faces[sz(p.face)].boundary.size());
  };
  auto name = [](const DlflItem& d) { return num(d.edge) + (d.plus ? "+" : "-"); };
  auto where = [](DlflPointer p) {
    return "face " + num(p.face) + " position " + num(p.position);
  };
  auto following = [&](DlflPointer p) {
    const auto& b = D.faces[sz(p.face)].boundary;
    return DlflPointer{p.face, static_cast<int>((sz(p.position) + 1) % b.size())};
  };
  // Step 1: every edge corresponds to exactly two directed edges, lined up head to tail.
  for (std::size_t e = 0; e < ne; ++e)
    for (int s = 0; s < 2; ++s) {
      const DlflPointer p = D.edges[e][sz(s)];
      const auto dn = [&] {
        return num(static_cast<long long>(e)) + (s == 0 ? "+" : "-");
      };  // built only on failure
      if (!valid_item(p))
        return fail("edge_has_two_directed_edges",
                    "edge node " + num(static_cast<long long>(e)) + " points nowhere for " + dn());
      const DlflItem& d = item_at(p);
      if (d.edge != static_cast<int>(e) || d.plus != (s == 0))
        return fail("edge_has_two_directed_edges", "edge node " + num(static_cast<long long>(e)) +
                                                       " points for " + dn() + " at " + where(p) +
                                                       ", which holds " + name(d));
    }
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& b = D.faces[f].boundary;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const DlflPointer here{static_cast<int>(f), static_cast<int>(i)};
      const DlflItem& d = b[i];
      if (!in_range(d.edge, ne))
        return fail("edge_has_two_directed_edges", where(here) + " holds a directed edge of "
                                                                 "missing edge " + num(d.edge));
      if (!(D.edges[sz(d.edge)][d.plus ? 0 : 1] == here))
        return fail("edge_has_two_directed_edges",
                    "directed edge " + name(d) + " at " + where(here) +
                        " is not the one its edge node points to (it appears twice)");
      if (!in_range(d.origin, nv))
        return fail("references_exist", where(here) + " leaves missing vertex " + num(d.origin));
      const DlflItem& rev = item_at(D.edges[sz(d.edge)][d.plus ? 1 : 0]);
      const DlflItem& succ = b[(i + 1) % b.size()];
      if (succ.origin != rev.origin)
        return fail("head_to_tail", "in face " + num(static_cast<long long>(f)) + ", " + name(d) +
                                        " ends at v" + num(rev.origin) + " but " + name(succ) +
                                        " leaves v" + num(succ.origin));
    }
    if (b.empty() && !in_range(D.faces[f].point_sphere, nv))
      return fail("point_sphere", "face " + num(static_cast<long long>(f)) +
                                      " has no boundary and names no vertex");
  }
  // Step 2: trace one rotation per vertex from its vertex list.
  // one flat array of marks, face after face (one allocation, not one per face)
  std::vector<std::size_t> offset(nf + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) offset[f + 1] = offset[f] + D.faces[f].boundary.size();
  std::vector<char> marked(offset[nf], 0);
  const auto mark = [&](DlflPointer p) -> char& {
    return marked[offset[sz(p.face)] + sz(p.position)];
  };
  for (std::size_t v = 0; v < nv; ++v) {
    const auto& list = D.vertices[v];
    const auto vn = [&] { return "v" + num(static_cast<long long>(v)); };  // built only on failure
    if (list.empty()) return fail("vertex_list", vn() + " has an empty vertex list");
    if (list.front().position == -1) {  // an isolated vertex without edge
      const DlflPointer p = list.front();
      if (list.size() != 1 || !in_range(p.face, nf) || !D.faces[sz(p.face)].boundary.empty() ||
          D.faces[sz(p.face)].point_sphere != static_cast<int>(v))
        return fail("point_sphere",
                    vn() + " is isolated but does not own exactly one point-sphere");
      continue;
    }
    for (const DlflPointer& p : list)
      if (!valid_item(p) || item_at(p).origin != static_cast<int>(v))
        return fail("vertex_list", vn() + "'s vertex list points at " + where(p) +
                                       ", not at a directed edge leaving " + vn());
    const DlflPointer start = list.front();
    auto rotation_next = [&](DlflPointer p) {  // the directed edge following rev(p) in a face
      const DlflItem& d = item_at(p);
      return following(D.edges[sz(d.edge)][d.plus ? 1 : 0]);
    };
    DlflPointer x = rotation_next(start);
    while (!(x == start)) {
      if (mark(x))
        return fail("one_rotation_per_vertex", "directed edge " + name(item_at(x)) +
                                                   " follows two directed edges at " + vn() +
                                                   ": not manifold");
      mark(x) = 1;
      x = rotation_next(x);
    }
    mark(start) = 1;
  }
  // Step 3: every directed edge was reached from its vertex's list.
  for (std::size_t f = 0; f < nf; ++f) {
    for (std::size_t i = 0; i < D.faces[f].boundary.size(); ++i)
      if (!marked[offset[f] + i]) {
        const DlflItem& d = D.faces[f].boundary[i];
        return fail("one_rotation_per_vertex",
                    "directed edge " + name(d) + " leaving v" + num(d.origin) +
                        " is not in the rotation traced from v" + num(d.origin) +
                        "'s vertex list: the darts there form more than one cycle, not manifold");
      }
    const int ps = D.faces[f].point_sphere;
    if (D.faces[f].boundary.empty() &&
        (D.vertices[sz(ps)].size() != 1 || D.vertices[sz(ps)].front().face != static_cast<int>(f)))
      return fail("point_sphere", "point-sphere face " + num(static_cast<long long>(f)) +
                                      " names v" + num(ps) + ", which does not point back");
  }
  return std::nullopt;
}

// ---- half-edge ------------------------------------------------------------------------------

namespace {

constexpr unsigned bit(bool b) { return b ? 1u : 0u; }
std::size_t u(int i) { return static_cast<std::size_t>(static_cast<unsigned>(i)); }

/// Whether every rule holds, in as few passes as there can be: one over the half-edges (the
/// link rules at once, without branching: one unsigned comparison covers "negative or too
/// large"), one walk per face and one fan per vertex, and no per-face or
/// per-vertex counts. Those are not needed: faces' cycles are disjoint (a face is constant
/// along next) and so are vertices' fans (an origin is constant along next(twin(.))), so each
/// walk is at most its face's or vertex's share, and the walks add up to every half-edge on a
/// face (every half-edge) exactly when each face is one cycle (each vertex one fan, and no
/// isolated vertex has any). The walks need no step limit: with prev inverting next
/// everywhere, next is a permutation, and so is next(twin(.)) with twin an involution.
bool half_edge_rules_hold(const HalfEdgeStructure& H) {
  const std::size_t nh = H.next.size(), nv = H.vertex_halfedge.size(), nf = H.face_halfedge.size();
  const int *next = H.next.data(), *prev = H.prev.data(), *twin = H.twin.data();
  const int *origin = H.origin.data(), *face = H.face.data();
  constexpr int kBorder = HalfEdgeStructure::kBorder;
  std::size_t on_faces = 0;
  for (std::size_t h = 0; h < nh; ++h) {
    const std::size_t t = u(twin[h]), n = u(next[h]);
    const int f = face[h];
    // Only next and twin are followed as indices here, so only they are range-checked; the
    // other references are implied: prev[next[h]] == h everywhere makes next a bijection, so
    // every prev is some h; a half-edge leaving a vertex >= nv is on no fan, one naming a face
    // >= nf on no face walk, and either makes the walks fall short below.
    if (bit(n >= nh) | bit(t >= nh)) return false;
    const int self = static_cast<int>(h);
    if (bit(t == h) | bit(twin[t] != self) | bit(prev[n] != self) | bit(origin[n] != origin[t]) |
        bit(face[n] != f))
      return false;
    on_faces += bit(f != kBorder);
  }
  std::size_t walked = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    const int start = H.face_halfedge[f];
    if (u(start) >= nh || face[start] != static_cast<int>(f)) return false;
    int h = start;
    do {
      ++walked;
      h = next[h];
    } while (h != start);
  }
  if (walked != on_faces) return false;
  walked = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    const int start = H.vertex_halfedge[v];
    if (start == -1) continue;
    if (u(start) >= nh || origin[start] != static_cast<int>(v)) return false;
    int h = start;
    do {  // the next outgoing half-edge counter-clockwise: next(twin(h))
      ++walked;
      h = next[twin[h]];
    } while (h != start);
  }
  return walked == nh;
}

}  // namespace

Verdict validate_half_edge_by_rule(const HalfEdgeStructure& H) {
  auto fail = [](const char* rule, std::string msg) {
    return violated("half_edge", rule, std::move(msg));
  };
  const std::size_t nh = H.next.size(), nv = H.vertex_halfedge.size(), nf = H.face_halfedge.size();
  auto he = [](std::size_t h) { return "halfedge " + num(static_cast<long long>(h)); };
  if (H.prev.size() != nh || H.twin.size() != nh || H.origin.size() != nh || H.face.size() != nh)
    return fail("sizes", "the per-half-edge arrays have different lengths");
  std::vector<std::size_t> per_face(nf, 0), per_vertex(nv, 0);
  for (std::size_t h = 0; h < nh; ++h) {
    if (!in_range(H.next[h], nh) || !in_range(H.prev[h], nh) || !in_range(H.twin[h], nh))
      return fail("references_exist", he(h) + " links to a missing half-edge");
    if (!in_range(H.origin[h], nv))
      return fail("references_exist", he(h) + " leaves missing vertex " + num(H.origin[h]));
    if (H.face[h] != HalfEdgeStructure::kBorder && !in_range(H.face[h], nf))
      return fail("references_exist", he(h) + " names missing face " + num(H.face[h]));
    if (H.face[h] != HalfEdgeStructure::kBorder) ++per_face[sz(H.face[h])];
    ++per_vertex[sz(H.origin[h])];
  }
  for (std::size_t h = 0; h < nh; ++h) {
    const int t = H.twin[h];
    if (t == static_cast<int>(h)) return fail("twin_involution", he(h) + " is its own twin");
    if (H.twin[sz(t)] != static_cast<int>(h))
      return fail("twin_involution", "twin(twin(" + he(h) + ")) is " + num(H.twin[sz(t)]));
    if (H.prev[sz(H.next[h])] != static_cast<int>(h))
      return fail("prev_inverts_next",
                  "prev(next(" + he(h) + ")) is " + num(H.prev[sz(H.next[h])]));
    if (H.origin[sz(H.next[h])] != H.origin[sz(t)])
      return fail("head_to_tail", he(h) + " ends at vertex " + num(H.origin[sz(t)]) + " but next(" +
                                      num(static_cast<long long>(h)) + ") = " + num(H.next[h]) +
                                      " leaves vertex " + num(H.origin[sz(H.next[h])]));
    if (H.face[sz(H.next[h])] != H.face[h])
      return fail("face_is_one_cycle", he(h) + " is on face " + num(H.face[h]) + " but next(" +
                                           num(static_cast<long long>(h)) + ") is on face " +
                                           num(H.face[sz(H.next[h])]));
  }
  // Each face is exactly one next-cycle. The walks need no step limit: with prev inverting
  // next everywhere, next is a permutation, and so is next(twin(.)) with twin an involution.
  for (std::size_t f = 0; f < nf; ++f) {
    const int start = H.face_halfedge[f];
    const std::string fn = "face " + num(static_cast<long long>(f));
    if (!in_range(start, nh) || H.face[sz(start)] != static_cast<int>(f))
      return fail("face_halfedge", fn + " names half-edge " + num(start) + ", which is not on it");
    std::size_t len = 0;
    int h = start;
    do {
      ++len;
      h = H.next[sz(h)];
    } while (h != start);
    if (len != per_face[f])
      return fail("face_is_one_cycle", fn + " holds " + num(static_cast<long long>(per_face[f])) +
                                           " half-edges but its cycle from " + num(start) +
                                           " has " + num(static_cast<long long>(len)));
  }
  // Each vertex: one fan holding all of its outgoing half-edges (Validity Rule 2).
  for (std::size_t v = 0; v < nv; ++v) {
    const int start = H.vertex_halfedge[v];
    const std::string vn = "vertex " + num(static_cast<long long>(v));
    if (start == -1) {
      if (per_vertex[v] != 0)
        return fail("isolated_vertex", vn + " has no half-edge but " +
                                           num(static_cast<long long>(per_vertex[v])) +
                                           " leave it");
      continue;
    }
    if (!in_range(start, nh) || H.origin[sz(start)] != static_cast<int>(v))
      return fail("vertex_halfedge",
                  vn + " names half-edge " + num(start) + ", which does not leave it");
    std::size_t fan = 0;
    int h = start;
    do {  // the next outgoing half-edge counter-clockwise: next(twin(h))
      ++fan;
      h = H.next[sz(H.twin[sz(h)])];
    } while (h != start);
    if (fan != per_vertex[v])
      return fail("one_fan_per_vertex", vn + " has " + num(static_cast<long long>(per_vertex[v])) +
                                            " outgoing half-edges but its fan from " + num(start) +
                                            " reaches " + num(static_cast<long long>(fan)) +
                                            ": not manifold");
  }
  return std::nullopt;
}

Verdict validate_half_edge(const HalfEdgeStructure& H) {
  const std::size_t nh = H.next.size();
  if (H.prev.size() != nh || H.twin.size() != nh || H.origin.size() != nh || H.face.size() != nh)
    return violated("half_edge", "sizes", "the per-half-edge arrays have different lengths");
  if (half_edge_rules_hold(H)) return std::nullopt;
  if (Verdict v = validate_half_edge_by_rule(H)) return v;
  // the two paths test the same rules (see half_edge_rules_hold); this line is a guard
  return violated("half_edge", "consistency",
                  "the fast check rejected the structure but no rule names an element");
}

}  // namespace topofuzz
