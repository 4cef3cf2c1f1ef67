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

HalfEdgeView reference_view(const RotationSystem& rs) {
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
  for (std::size_t h = 0; h < n; ++h) {
    if (v.face[h] != HalfEdgeView::kNone) continue;
    const int f = static_cast<int>(v.face_halfedge.size());
    v.face_halfedge.push_back(static_cast<int>(h));
    for (int x = static_cast<int>(h); v.face[x] == HalfEdgeView::kNone; x = v.next[x])
      v.face[x] = f;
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
  for (int h = 0; h < n; ++h) {
    s.next[h] = in(v.next[h], n);
    s.twin[h] = in(v.twin[h], n);
    s.origin[h] = in(v.origin[h], v.vertex_out.size());
    s.face[h] = v.face[h] < 0 ? HalfEdgeStructure::kBorder : in(v.face[h], v.face_halfedge.size());
    if (s.next[h] >= 0) s.prev[s.next[h]] = h;
  }
  s.vertex_halfedge.resize(v.vertex_out.size());
  for (std::size_t i = 0; i < v.vertex_out.size(); ++i)
    s.vertex_halfedge[i] = in(v.vertex_out[i], n);
  s.face_halfedge.resize(v.face_halfedge.size());
  for (std::size_t i = 0; i < v.face_halfedge.size(); ++i)
    s.face_halfedge[i] = in(v.face_halfedge[i], n);
  return s;
}

std::optional<Mismatch> compare(const RotationSystem& rs, const HalfEdgeView& lib) {
  for (std::size_t h = 0; h < lib.face.size(); ++h)
    if (lib.face[h] < HalfEdgeView::kBorder ||
        lib.face[h] >= static_cast<int>(lib.face_halfedge.size()))
      return Mismatch{"structure", "every half-edge names a live face or the border",
                      fmt::format("half-edge {} names a deleted or unknown face", h)};
  if (auto bad = validate_half_edge(to_structure(lib)))
    return Mismatch{"structure", "a valid half-edge structure", bad->to_string()};
  for (std::size_t h = 0; h < lib.face.size(); ++h)
    if (lib.face[h] == HalfEdgeView::kBorder)
      return Mismatch{"structure", "a closed surface (no border half-edges)",
                      fmt::format("half-edge {} is a border half-edge", h)};
  const Counts want = counts_of(rs), got = counts_of(lib);
  if (want != got) return Mismatch{"counts", want.str(), got.str()};
  const long nv = static_cast<long>(lib.vertex_out.size()),
             ne = static_cast<long>(lib.origin.size() / 2),
             nf = static_cast<long>(lib.face_halfedge.size());
  if ((lib.reported_vertices >= 0 && lib.reported_vertices != nv) ||
      (lib.reported_edges >= 0 && lib.reported_edges != ne) ||
      (lib.reported_faces >= 0 && lib.reported_faces != nf))
    return Mismatch{"reported_counts",
                    fmt::format("V={} E={} F={} (elements the library holds)", nv, ne, nf),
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
      return Mismatch{"mapping", fmt::format("vertex v{} mapped to a vertex of its own", i),
                      fmt::format("library vertex {}", x)};
    vertex_id[x] = static_cast<int>(i);
  }
  for (Index d = 0; d < rs.dart_id_bound(); ++d) {
    if (!rs.has_dart(Dart{d})) continue;
    const int h = d < lib.dart_halfedge.size() ? lib.dart_halfedge[d] : -1;
    if (h < 0 || h >= n || dart_of[h] >= 0)
      return Mismatch{
          "mapping",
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
      return Mismatch{"mapping",
                      fmt::format("dart {} leaves v{}", dart_name(static_cast<int>(d)), want_v),
                      fmt::format("its half-edge {} leaves v{}", h, got_v)};
    if (dart_of[lib.twin[h]] != static_cast<int>(Dart{d}.rev().value))
      return Mismatch{"mapping",
                      fmt::format("the twin of dart {} is {}", dart_name(static_cast<int>(d)),
                                  dart_name(static_cast<int>(Dart{d}.rev().value))),
                      dart_name(dart_of[lib.twin[h]])};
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
          "faces",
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
    return Mismatch{"rotation", fmt::format("rotation at v{}: {}", i, names(want_rot)),
                    fmt::format("rotation at v{}: {}", i, names(got_rot))};
  }
  return std::nullopt;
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
