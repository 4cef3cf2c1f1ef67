#include "topofuzz/diff/compare.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>

#include "topofuzz/kernel/queries.hpp"

namespace topofuzz::diff {

namespace {

using Seq = std::vector<int>;

/// The lexicographically smallest rotation of a cyclic sequence.
Seq canonical(Seq s) {
  if (s.empty()) return s;
  Seq best = s;
  for (std::size_t i = 1; i < s.size(); ++i) {
    std::rotate(s.begin(), s.begin() + 1, s.end());
    if (s < best) best = s;
  }
  return best;
}

std::string show(const Seq& s) { return fmt::format("({})", fmt::join(s, " ")); }

std::string dart_name(int d) {
  return d < 0 ? std::string("none") : to_string(Dart{static_cast<Index>(d)});
}

struct Counts {
  long v = 0, e = 0, f = 0, c = 0, g = 0;
  [[nodiscard]] std::string str() const {
    return fmt::format("V={} E={} F={} C={} G={}", v, e, f, c, g);
  }
  bool operator==(const Counts&) const = default;
};

int find(std::vector<int>& p, int x) {
  while (p[x] != x) x = p[x] = p[p[x]];
  return x;
}

Counts counts_of(const HalfEdgeView& v) {
  Counts c;
  const int nv = static_cast<int>(v.vertex_out.size());
  c.v = nv;
  c.e = static_cast<long>(v.origin.size() / 2);
  // faces: every next-cycle (faces and border loops alike) plus every isolated vertex
  std::vector<char> seen(v.next.size(), 0);
  for (std::size_t h = 0; h < v.next.size(); ++h) {
    if (seen[h]) continue;
    ++c.f;
    for (int x = static_cast<int>(h); x >= 0 && !seen[x];) {
      seen[x] = 1;
      x = v.next[x];
    }
  }
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t h = 0; h < v.origin.size(); ++h) {
    const int t = v.twin[h];
    const int a = v.origin[h], b = t >= 0 ? v.origin[t] : -1;
    if (a >= 0 && b >= 0 && a < nv && b < nv) parent[find(parent, a)] = find(parent, b);
  }
  for (int i = 0; i < nv; ++i) {
    if (v.vertex_out[i] < 0) ++c.f;
    if (find(parent, i) == i) ++c.c;
  }
  const long chi = c.v - c.e + c.f;
  c.g = (2 * c.c - chi) / 2;
  return c;
}

Counts counts_of(const RotationSystem& rs) {
  return Counts{static_cast<long>(rs.vertex_count()), static_cast<long>(rs.edge_count()),
                static_cast<long>(count_faces(rs)), static_cast<long>(count_components(rs)),
                static_cast<long>(genus(rs))};
}

}  // namespace

HalfEdgeView reference_view(const RotationSystem& rs, const HoleFlags& holes) {
  HalfEdgeView v;
  v.dart_halfedge.assign(rs.dart_id_bound(), HalfEdgeView::kNone);
  v.vertex_index.assign(rs.vertex_id_bound(), HalfEdgeView::kNone);
  std::vector<Index> darts;
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d})) {
      v.dart_halfedge[d] = static_cast<int>(darts.size());
      darts.push_back(d);
    }
  for (Index i = 0; i < rs.vertex_id_bound(); ++i)
    if (rs.has_vertex(VertexId{i})) {
      v.vertex_index[i] = static_cast<int>(v.vertex_out.size());
      const Dart f = rs.first_dart(VertexId{i});
      v.vertex_out.push_back(f.valid() ? v.dart_halfedge[f.value] : HalfEdgeView::kNone);
    }
  const std::size_t n = darts.size();
  v.origin.resize(n);
  v.next.resize(n);
  v.twin.resize(n);
  v.face.assign(n, HalfEdgeView::kNone);
  for (std::size_t h = 0; h < n; ++h) {
    const Dart d{darts[h]};
    v.origin[h] = v.vertex_index[rs.origin(d).value];
    v.next[h] = v.dart_halfedge[rs.phi(d).value];
    v.twin[h] = v.dart_halfedge[d.rev().value];
  }
  std::vector<char> placed(n, 0);  // kBorder and kNone are both -1
  for (std::size_t h = 0; h < n; ++h) {
    if (placed[h] || !holes.is_hole(Dart{darts[h]})) continue;
    for (int x = static_cast<int>(h); !placed[x]; x = v.next[x]) {
      placed[x] = 1;
      v.face[x] = HalfEdgeView::kBorder;  // a hole: a border loop, no face
    }
  }
  for (std::size_t h = 0; h < n; ++h) {
    if (placed[h]) continue;
    const int f = static_cast<int>(v.face_halfedge.size());
    v.face_halfedge.push_back(static_cast<int>(h));
    for (int x = static_cast<int>(h); !placed[x]; x = v.next[x]) {
      placed[x] = 1;
      v.face[x] = f;
    }
  }
  v.reported_vertices = static_cast<long>(rs.vertex_count());
  v.reported_edges = static_cast<long>(rs.edge_count());
  v.reported_faces = static_cast<long>(v.face_halfedge.size());
  return v;
}

HalfEdgeStructure to_structure(const HalfEdgeView& v) {
  HalfEdgeStructure s;
  const int n = static_cast<int>(v.next.size());
  auto in = [&](int x, std::size_t bound) {
    return x >= 0 && static_cast<std::size_t>(x) < bound ? x : -1;
  };
  s.next.resize(n);
  s.twin.resize(n);
  s.origin.resize(n);
  s.face.resize(n);
  s.prev.assign(n, -1);
  // faces without half-edges (point-sphere faces) are not faces of the half-edge structure
  std::vector<int> face_index(v.face_halfedge.size(), -1);
  int faces = 0;
  for (std::size_t f = 0; f < v.face_halfedge.size(); ++f)
    if (v.face_halfedge[f] != HalfEdgeView::kNone) face_index[f] = faces++;
  for (int h = 0; h < n; ++h) {
    s.next[h] = in(v.next[h], n);
    s.twin[h] = in(v.twin[h], n);
    s.origin[h] = in(v.origin[h], v.vertex_out.size());
    s.face[h] = v.face[h] < 0 ? HalfEdgeStructure::kBorder
                : static_cast<std::size_t>(v.face[h]) < face_index.size() ? face_index[v.face[h]]
                                                                          : -1;
    if (s.next[h] >= 0) s.prev[s.next[h]] = h;
  }
  s.vertex_halfedge.resize(v.vertex_out.size());
  for (std::size_t i = 0; i < v.vertex_out.size(); ++i)
    s.vertex_halfedge[i] = in(v.vertex_out[i], n);
  s.face_halfedge.assign(static_cast<std::size_t>(faces), -1);
  for (std::size_t i = 0; i < v.face_halfedge.size(); ++i)
    if (face_index[i] >= 0) s.face_halfedge[face_index[i]] = in(v.face_halfedge[i], n);
  return s;
}

std::optional<Mismatch> compare(const RotationSystem& rs, const HalfEdgeView& lib,
                                const HoleFlags& holes) {
  const std::size_t nh = lib.next.size();
  if (lib.origin.size() != nh || lib.twin.size() != nh || lib.face.size() != nh)
    return Mismatch{"structure", "sizes", "origin, next, twin and face of one length each",
                    fmt::format("origin {}, next {}, twin {}, face {}", lib.origin.size(), nh,
                                lib.twin.size(), lib.face.size())};
  for (std::size_t h = 0; h < nh; ++h) {
    const int f = lib.face[h];
    if (f < HalfEdgeView::kBorder || f >= static_cast<int>(lib.face_halfedge.size()))
      return Mismatch{"structure", "face_index", "every half-edge names a live face or the border",
                      fmt::format("half-edge {} names a deleted or unknown face", h)};
    if (f >= 0 && lib.face_halfedge[f] == HalfEdgeView::kNone)
      return Mismatch{"structure", "face_index", "only point-spheres have faces without half-edges",
                      fmt::format("half-edge {} names face {}, which lists no half-edge", h, f)};
  }
  // Faces without half-edges: only a point-sphere's, and only when point_sphere_face names
  // it (a face whose half-edge was lost is not a point-sphere face).
  {
    std::vector<char> named(lib.face_halfedge.size(), 0);
    for (std::size_t x = 0; x < lib.point_sphere_face.size(); ++x) {
      const int f = lib.point_sphere_face[x];
      if (f == HalfEdgeView::kNone) continue;
      const bool point_sphere =
          x < lib.vertex_out.size() && lib.vertex_out[x] == HalfEdgeView::kNone;
      if (!point_sphere || f < 0 || f >= static_cast<int>(named.size()) ||
          lib.face_halfedge[f] != HalfEdgeView::kNone || named[f])
        return Mismatch{"structure", "point_sphere_faces",
                        "a point-sphere names a face of its own without half-edges",
                        fmt::format("library vertex {} ({}) names face {}", x,
                                    point_sphere ? "a point-sphere" : "with half-edges", f)};
      named[f] = 1;
    }
    std::size_t isolated = 0, stored = 0;
    for (std::size_t x = 0; x < lib.vertex_out.size(); ++x)
      if (lib.vertex_out[x] == HalfEdgeView::kNone) {
        ++isolated;
        stored +=
            x < lib.point_sphere_face.size() && lib.point_sphere_face[x] != HalfEdgeView::kNone;
      }
    for (std::size_t f = 0; f < lib.face_halfedge.size(); ++f)
      if (lib.face_halfedge[f] == HalfEdgeView::kNone && !named[f])
        return Mismatch{
            "structure", "face_halfedge",
            "every face has a half-edge (or is a point-sphere's, named by point_sphere_face)",
            fmt::format("face {} lists no half-edge", f)};
    if (stored != 0 && stored != isolated)
      return Mismatch{
          "structure", "point_sphere_faces",
          fmt::format("no point-sphere faces, or one for each of the {} point-spheres", isolated),
          fmt::format("{} point-spheres name a face", stored)};
  }
  if (auto bad = validate_half_edge(to_structure(lib)))
    return Mismatch{"structure", bad->rule, "a valid half-edge structure", bad->to_string()};
  if (!holes.any())
    for (std::size_t h = 0; h < nh; ++h)
      if (lib.face[h] == HalfEdgeView::kBorder)
        return Mismatch{"structure", "closed", "a closed surface (no border half-edges)",
                        fmt::format("half-edge {} is a border half-edge", h)};
  const Counts want = counts_of(rs), got = counts_of(lib);
  if (want != got) {
    const char* which = want.v != got.v   ? "V"
                        : want.e != got.e ? "E"
                        : want.f != got.f ? "F"
                        : want.c != got.c ? "C"
                                          : "G";
    return Mismatch{"counts", which, want.str(), got.str()};
  }
  const long nv = static_cast<long>(lib.vertex_out.size()),
             ne = static_cast<long>(lib.origin.size() / 2),
             nf = static_cast<long>(lib.face_halfedge.size());
  if ((lib.reported_vertices >= 0 && lib.reported_vertices != nv) ||
      (lib.reported_edges >= 0 && lib.reported_edges != ne) ||
      (lib.reported_faces >= 0 && lib.reported_faces != nf))
    return Mismatch{"reported_counts",
                    lib.reported_vertices >= 0 && lib.reported_vertices != nv ? "V"
                    : lib.reported_edges >= 0 && lib.reported_edges != ne     ? "E"
                                                                              : "F",
                    fmt::format("V={} E={} F={} (elements the view lists)", nv, ne, nf),
                    fmt::format("V={} E={} F={} (what the library reports)", lib.reported_vertices,
                                lib.reported_edges, lib.reported_faces)};

  // ---- id maps -------------------------------------------------------------------------
  const int n = static_cast<int>(lib.next.size());
  std::vector<int> vertex_id(lib.vertex_out.size(), -1);  // library vertex -> topofuzz id
  std::vector<int> dart_of(n, -1);                        // library half-edge -> dart id
  for (Index i = 0; i < rs.vertex_id_bound(); ++i) {
    if (!rs.has_vertex(VertexId{i})) continue;
    const int x = i < lib.vertex_index.size() ? lib.vertex_index[i] : -1;
    if (x < 0 || x >= static_cast<int>(vertex_id.size()) || vertex_id[x] >= 0)
      return Mismatch{"mapping", "vertex_map",
                      fmt::format("vertex v{} mapped to a vertex of its own", i),
                      fmt::format("library vertex {}", x)};
    vertex_id[x] = static_cast<int>(i);
  }
  for (Index d = 0; d < rs.dart_id_bound(); ++d) {
    if (!rs.has_dart(Dart{d})) continue;
    const int h = d < lib.dart_halfedge.size() ? lib.dart_halfedge[d] : -1;
    if (h < 0 || h >= n || dart_of[h] >= 0)
      return Mismatch{
          "mapping", "dart_map",
          fmt::format("dart {} mapped to a half-edge of its own", dart_name(static_cast<int>(d))),
          fmt::format("half-edge {}", h)};
    dart_of[h] = static_cast<int>(d);
  }
  for (Index d = 0; d < rs.dart_id_bound(); ++d) {
    if (!rs.has_dart(Dart{d})) continue;
    const int h = lib.dart_halfedge[d];
    const Index want_v = rs.origin(Dart{d}).value;
    const int got_v = vertex_id[lib.origin[h]];
    if (got_v != static_cast<int>(want_v))
      return Mismatch{"mapping", "origin",
                      fmt::format("dart {} leaves v{}", dart_name(static_cast<int>(d)), want_v),
                      fmt::format("its half-edge {} leaves v{}", h, got_v)};
    if (dart_of[lib.twin[h]] != static_cast<int>(Dart{d}.rev().value))
      return Mismatch{"mapping", "twin",
                      fmt::format("the twin of dart {} is {}", dart_name(static_cast<int>(d)),
                                  dart_name(static_cast<int>(Dart{d}.rev().value))),
                      dart_name(dart_of[lib.twin[h]])};
    // a dart on a hole is a border half-edge, every other one lies on a face
    if (holes.is_hole(Dart{d}) != (lib.face[h] == HalfEdgeView::kBorder))
      return Mismatch{"mapping", "border",
                      fmt::format("dart {} lies on {}", dart_name(static_cast<int>(d)),
                                  holes.is_hole(Dart{d}) ? "a hole (a border half-edge)" : "a face"),
                      fmt::format("its half-edge {} is {}", h,
                                  lib.face[h] == HalfEdgeView::kBorder ? "a border half-edge"
                                                                       : "on a face")};
  }

  // ---- faces as cyclic vertex sequences ------------------------------------------------
  std::vector<Seq> want_faces, got_faces;
  {
    std::vector<char> seen(rs.dart_id_bound(), 0);
    for (Index d = 0; d < rs.dart_id_bound(); ++d) {
      if (!rs.has_dart(Dart{d}) || seen[d]) continue;
      Seq s;
      rs.for_each_dart_of_face(Dart{d}, [&](Dart x) {
        seen[x.value] = 1;
        s.push_back(static_cast<int>(rs.origin(x).value));
      });
      want_faces.push_back(canonical(std::move(s)));
    }
    std::vector<char> seen_h(n, 0);
    for (int h = 0; h < n; ++h) {
      if (seen_h[h]) continue;
      Seq s;
      for (int x = h; !seen_h[x]; x = lib.next[x]) {
        seen_h[x] = 1;
        s.push_back(vertex_id[lib.origin[x]]);
      }
      got_faces.push_back(canonical(std::move(s)));
    }
    std::sort(want_faces.begin(), want_faces.end());
    std::sort(got_faces.begin(), got_faces.end());
    if (want_faces != got_faces) {
      std::size_t i = 0;
      while (i < want_faces.size() && i < got_faces.size() && want_faces[i] == got_faces[i]) ++i;
      return Mismatch{
          "faces", "face_cycle",
          i < want_faces.size() ? "face " + show(want_faces[i]) : std::string("no further face"),
          i < got_faces.size() ? "face " + show(got_faces[i]) : std::string("no further face")};
    }
  }

  // ---- rotations -----------------------------------------------------------------------
  for (Index i = 0; i < rs.vertex_id_bound(); ++i) {
    const VertexId v{i};
    if (!rs.has_vertex(v) || rs.is_isolated(v)) continue;
    bool same = true;
    rs.for_each_dart_at(v, [&](Dart d) {
      const int h = lib.dart_halfedge[d.value];
      same = same && dart_of[lib.next[lib.twin[h]]] == static_cast<int>(rs.next(d).value);
    });
    if (same) continue;
    Seq want_rot, got_rot;
    rs.for_each_dart_at(v, [&](Dart d) { want_rot.push_back(static_cast<int>(d.value)); });
    int h = lib.dart_halfedge[rs.first_dart(v).value];
    for (std::size_t k = 0; k <= want_rot.size(); ++k) {
      got_rot.push_back(dart_of[h]);
      h = lib.next[lib.twin[h]];
      if (h == lib.dart_halfedge[rs.first_dart(v).value]) break;
    }
    auto names = [](const Seq& s) {
      std::vector<std::string> out;
      for (int d : s) out.push_back(dart_name(d));
      return fmt::format("({})", fmt::join(out, " "));
    };
    return Mismatch{"rotation", "rotation", fmt::format("rotation at v{}: {}", i, names(want_rot)),
                    fmt::format("rotation at v{}: {}", i, names(got_rot))};
  }
  return std::nullopt;
}

// ---- corner-based structures -------------------------------------------------------------

namespace {

int out_of(const CornerView& v, int c) {
  const int e = v.corner_edge[c], end = v.corner_end[c];
  return e >= 0 && e < v.edges && (end == 0 || end == 1) ? 2 * e + end : HalfEdgeView::kNone;
}

bool in_range(int x, std::size_t n) { return x >= 0 && static_cast<std::size_t>(x) < n; }

}  // namespace

HalfEdgeView half_edge_view(const CornerView& v) {
  HalfEdgeView h;
  const std::size_t nc = v.corner_vertex.size();
  const int nh = 2 * std::max(v.edges, 0);
  h.origin.assign(nh, HalfEdgeView::kNone);
  h.next.assign(nh, HalfEdgeView::kNone);
  h.twin.resize(nh);
  h.face.assign(nh, HalfEdgeView::kDeadFace);
  for (int x = 0; x < nh; ++x) h.twin[x] = x ^ 1;
  const bool sizes_ok =
      v.corner_face.size() == nc && v.corner_edge.size() == nc && v.corner_end.size() == nc;
  std::vector<int> rot_next(nh, HalfEdgeView::kNone);
  std::vector<int> before(nc, HalfEdgeView::kNone);  // per corner: the out half-edge before it
  for (std::size_t c = 0; sizes_ok && c < nc; ++c) {
    const int x = out_of(v, static_cast<int>(c));
    if (x < 0) continue;
    h.origin[x] = v.corner_vertex[c];
    const int f = v.corner_face[c];
    h.face[x] = in_range(f, v.face_corner.size()) ? f : HalfEdgeView::kDeadFace;
  }
  h.vertex_out.assign(v.vertex_corners.size(), HalfEdgeView::kNone);
  for (std::size_t u = 0; sizes_ok && u < v.vertex_corners.size(); ++u) {
    const auto& list = v.vertex_corners[u];
    const std::size_t m = list.size();
    for (std::size_t i = 0; i < m; ++i) {
      if (!in_range(list[i], nc) || !in_range(list[(i + 1) % m], nc)) continue;
      const int x = out_of(v, list[i]), y = out_of(v, list[(i + 1) % m]);
      if (x >= 0) rot_next[x] = y;
      before[list[(i + 1) % m]] = x;
    }
    if (m > 0 && in_range(list[0], nc)) h.vertex_out[u] = out_of(v, list[0]);
  }
  for (int x = 0; x < nh; ++x) h.next[x] = rot_next[x ^ 1];
  h.face_halfedge.assign(v.face_corner.size(), HalfEdgeView::kNone);
  for (std::size_t f = 0; f < v.face_corner.size(); ++f)
    if (sizes_ok && in_range(v.face_corner[f], nc))
      h.face_halfedge[f] = out_of(v, v.face_corner[f]);
  // point-sphere faces a corner library stores
  for (std::size_t u = 0; sizes_ok && u < v.vertex_corners.size(); ++u) {
    const auto& list = v.vertex_corners[u];
    if (list.size() != 1 || !in_range(list[0], nc) || out_of(v, list[0]) >= 0) continue;
    const int f = v.corner_face[list[0]];
    if (!in_range(f, v.face_corner.size())) continue;
    h.point_sphere_face.resize(v.vertex_corners.size(), HalfEdgeView::kNone);
    h.point_sphere_face[u] = f;
  }
  h.dart_halfedge.assign(v.dart_corner.size(), HalfEdgeView::kNone);
  for (std::size_t d = 0; d < v.dart_corner.size(); ++d)
    if (in_range(v.dart_corner[d], nc)) {
      // the corner after d lies between d and next(d): d leaves by the corner before it
      const int x = before[v.dart_corner[d]];
      h.dart_halfedge[d] = x;
    }
  h.vertex_index = v.vertex_index;
  h.reported_vertices = v.reported_vertices;
  h.reported_edges = v.reported_edges;
  h.reported_faces = v.reported_faces;
  return h;
}

std::optional<Mismatch> compare(const RotationSystem& rs, const CornerView& v,
                                const HoleFlags& holes) {
  auto bad = [](const char* rule, std::string expected, std::string actual) {
    return Mismatch{"corners", rule, std::move(expected), std::move(actual)};
  };
  const std::size_t nc = v.corner_vertex.size();
  if (v.corner_face.size() != nc || v.corner_edge.size() != nc || v.corner_end.size() != nc ||
      (!v.corner_next.empty() && v.corner_next.size() != nc) || v.edges < 0)
    return bad(
        "sizes",
        "corner_vertex, corner_face, corner_edge, corner_end (and corner_next) of one length",
        fmt::format("{}, {}, {}, {} ({})", nc, v.corner_face.size(), v.corner_edge.size(),
                    v.corner_end.size(), v.corner_next.size()));
  std::vector<int> listed_at(nc, -1);
  for (std::size_t u = 0; u < v.vertex_corners.size(); ++u) {
    const auto& list = v.vertex_corners[u];
    if (list.empty())
      return bad("vertex_list", "every vertex has a corner (a point-sphere has one)",
                 fmt::format("library vertex {} lists no corner", u));
    for (int c : list) {
      if (!in_range(c, nc))
        return bad("vertex_list", "every listed corner exists",
                   fmt::format("library vertex {} lists corner {} of {}", u, c, nc));
      if (listed_at[c] >= 0)
        return bad(
            "vertex_list", "every corner in one vertex's list, once",
            fmt::format("corner {} is listed at library vertices {} and {}", c, listed_at[c], u));
      listed_at[c] = static_cast<int>(u);
      if (v.corner_vertex[c] != static_cast<int>(u))
        return bad("vertex_list", "a corner is listed at its own vertex",
                   fmt::format("corner {} is listed at library vertex {} but names vertex {}", c, u,
                               v.corner_vertex[c]));
      const bool edgeless = v.corner_edge[c] == CornerView::kNone;
      if (edgeless && list.size() != 1)
        return bad("point_sphere_corner",
                   "a corner without an edge is a point-sphere's only corner",
                   fmt::format("library vertex {} lists {} corners, corner {} without an edge", u,
                               list.size(), c));
    }
  }
  std::vector<int> at_end(2 * static_cast<std::size_t>(v.edges), -1);
  for (std::size_t c = 0; c < nc; ++c) {
    if (listed_at[c] < 0)
      return bad("vertex_list", "every corner in one vertex's list",
                 fmt::format("corner {} (at library vertex {}) is in no vertex's list", c,
                             v.corner_vertex[c]));
    if (v.corner_edge[c] == CornerView::kNone) continue;
    const int x = out_of(v, static_cast<int>(c));
    if (x < 0)
      return bad(
          "edge_ends", "a corner names a live edge and an end 0 or 1",
          fmt::format("corner {} names edge {} end {}", c, v.corner_edge[c], v.corner_end[c]));
    if (at_end[x] >= 0)
      return bad("edge_ends", "each end of an edge at one corner",
                 fmt::format("edge {} end {} is at corners {} and {}", x / 2, x % 2, at_end[x], c));
    at_end[x] = static_cast<int>(c);
    if (!in_range(v.corner_face[c], v.face_corner.size()))
      return bad(
          "corner_face", "a corner on an edge names a live face",
          fmt::format("corner {} names face {} of {}", c, v.corner_face[c], v.face_corner.size()));
  }
  for (std::size_t x = 0; x < at_end.size(); ++x)
    if (at_end[x] < 0)
      return bad("edge_ends", "each end of an edge at one corner",
                 fmt::format("edge {} end {} is at no corner", x / 2, x % 2));
  for (std::size_t f = 0; f < v.face_corner.size(); ++f) {
    const int c = v.face_corner[f];
    if (!in_range(c, nc) || v.corner_face[c] != static_cast<int>(f))
      return bad(
          "face_corner", "a face names a corner on it",
          fmt::format("face {} names corner {}{}", f, c,
                      in_range(c, nc) ? fmt::format(", which is on face {}", v.corner_face[c])
                                      : std::string()));
  }
  HalfEdgeView h = half_edge_view(v);
  if (!v.corner_next.empty()) {
    // the corner after c along its face is the one its out half-edge's successor leaves
    for (std::size_t c = 0; c < nc; ++c) {
      const int x = out_of(v, static_cast<int>(c));
      const int want = x >= 0 && h.next[x] >= 0 ? at_end[h.next[x]] : static_cast<int>(c);
      if (v.corner_next[c] != want)
        return bad("corner_next",
                   fmt::format("the corner after corner {} on its face is {}", c, want),
                   fmt::format("corner {}", v.corner_next[c]));
    }
  }
  return compare(rs, h, holes);
}

CornerView reference_corner_view(const RotationSystem& rs) {
  CornerView v;
  const HalfEdgeView h = reference_view(rs);
  // library edge i: half-edges 2i, 2i+1 are the reference's (k+, k-), as reference_view
  // numbers them
  v.edges = static_cast<int>(h.next.size() / 2);
  v.vertex_corners.resize(h.vertex_out.size());
  v.dart_corner.assign(rs.dart_id_bound(), CornerView::kNone);
  v.vertex_index = h.vertex_index;
  std::vector<int> corner_leaving(h.next.size(), -1);  // per half-edge: the corner it leaves
  for (Index i = 0; i < rs.vertex_id_bound(); ++i) {
    const VertexId x{i};
    if (!rs.has_vertex(x)) continue;
    const int u = h.vertex_index[i];
    if (rs.is_isolated(x)) {
      const int c = static_cast<int>(v.corner_vertex.size());
      v.corner_vertex.push_back(u);
      v.corner_edge.push_back(CornerView::kNone);
      v.corner_end.push_back(0);
      v.corner_face.push_back(static_cast<int>(v.face_corner.size()));  // its point-sphere face
      v.face_corner.push_back(c);
      v.vertex_corners[u].push_back(c);
      continue;
    }
    rs.for_each_dart_at(x, [&](Dart d) {
      const int c = static_cast<int>(v.corner_vertex.size());
      const int out = h.dart_halfedge[rs.next(d).value];  // the corner after d is left by next(d)
      v.corner_vertex.push_back(u);
      v.corner_edge.push_back(out / 2);
      v.corner_end.push_back(out % 2);
      v.corner_face.push_back(-1);
      v.vertex_corners[u].push_back(c);
      v.dart_corner[d.value] = c;
      corner_leaving[out] = c;
    });
  }
  std::vector<int> face_index(h.face_halfedge.size(), -1);
  for (std::size_t f = 0; f < h.face_halfedge.size(); ++f) {
    face_index[f] = static_cast<int>(v.face_corner.size());
    v.face_corner.push_back(corner_leaving[h.face_halfedge[f]]);
  }
  for (std::size_t x = 0; x < h.next.size(); ++x)
    v.corner_face[corner_leaving[x]] = face_index[h.face[x]];
  v.corner_next.resize(v.corner_vertex.size());
  for (std::size_t c = 0; c < v.corner_vertex.size(); ++c) {
    const int x = out_of(v, static_cast<int>(c));
    v.corner_next[c] = x >= 0 ? corner_leaving[h.next[x]] : static_cast<int>(c);
  }
  v.reported_vertices = h.reported_vertices;
  v.reported_edges = h.reported_edges;
  v.reported_faces = static_cast<long>(v.face_corner.size());
  return v;
}

RotationSystem rotation_from_view(const HalfEdgeView& v) {
  if (auto bad = validate_half_edge(to_structure(v)))
    throw std::invalid_argument("not a valid half-edge structure: " + bad->to_string());
  const std::size_t n = v.next.size();
  std::vector<Index> dart(n, kNoIndex);
  Index next_dart = 0;
  for (std::size_t h = 0; h < n; ++h) {
    if (dart[h] != kNoIndex) continue;
    dart[h] = next_dart++;
    dart[v.twin[h]] = next_dart++;
  }
  std::vector<Index> origin(n), rot(n);
  for (std::size_t h = 0; h < n; ++h) {
    origin[dart[h]] = static_cast<Index>(v.origin[h]);
    rot[dart[h]] = dart[v.next[v.twin[h]]];
  }
  return RotationSystem::from_arrays(static_cast<Index>(v.vertex_out.size()), std::move(origin),
                                     std::move(rot));
}

std::string_view to_string(Corruption c) {
  switch (c) {
    case Corruption::stale_face: return "stale_face";
    case Corruption::broken_next: return "broken_next";
    case Corruption::two_fans: return "two_fans";
    case Corruption::twin_not_involution: return "twin_not_involution";
    case Corruption::wrong_origin: return "wrong_origin";
    case Corruption::stale_vertex_halfedge: return "stale_vertex_halfedge";
  }
  return "?";
}

std::optional<HalfEdgeView> corrupt(const HalfEdgeView& valid, Corruption c, std::uint64_t seed) {
  HalfEdgeView v = valid;
  const int n = static_cast<int>(v.next.size());
  if (n == 0) return std::nullopt;
  const int h = static_cast<int>(seed % static_cast<std::uint64_t>(n));
  switch (c) {
    case Corruption::stale_face: {
      if (v.face_halfedge.size() < 2) return std::nullopt;
      v.face[h] = (v.face[h] + 1) % static_cast<int>(v.face_halfedge.size());
      return v;
    }
    case Corruption::broken_next: {
      // next(h) := next(next(h)) skips one half-edge: that one loses its predecessor.
      const int skip = v.next[h];
      if (v.next[skip] == h || skip == h) return std::nullopt;
      v.next[h] = v.next[skip];
      return v;
    }
    case Corruption::two_fans: {
      // Relabel every half-edge leaving vertex b as leaving vertex a; b becomes isolated.
      std::vector<int> with;
      for (std::size_t i = 0; i < v.vertex_out.size(); ++i)
        if (v.vertex_out[i] >= 0) with.push_back(static_cast<int>(i));
      if (with.size() < 2) return std::nullopt;
      const int a = with[seed % with.size()],
                b = with[(seed / 7 + 1 + seed % with.size()) % with.size()];
      if (a == b) return std::nullopt;
      for (int x = 0; x < n; ++x)
        if (v.origin[x] == b) v.origin[x] = a;
      v.vertex_out[b] = HalfEdgeView::kNone;
      return v;
    }
    case Corruption::twin_not_involution: {
      if (n < 4) return std::nullopt;
      const int other = (h + 2) % n;  // a half-edge of another edge (pairs are 2k, 2k+1 or by twin)
      if (other == v.twin[h] || other == h) return std::nullopt;
      v.twin[h] = other;
      return v;
    }
    case Corruption::wrong_origin: {
      const int from = v.origin[h];
      const int to = (from + 1) % static_cast<int>(v.vertex_out.size());
      if (to == from) return std::nullopt;
      v.origin[h] = to;
      return v;
    }
    case Corruption::stale_vertex_halfedge: {
      const int vx = v.origin[h];
      int other = -1;
      for (int x = 0; x < n && other < 0; ++x)
        if (v.origin[x] != vx) other = x;
      if (other < 0) return std::nullopt;
      v.vertex_out[vx] = other;
      return v;
    }
  }
  return std::nullopt;
}

}  // namespace topofuzz::diff
