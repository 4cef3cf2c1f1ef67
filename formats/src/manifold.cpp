#include "topofuzz/formats/manifold.hpp"

#include <algorithm>

namespace topofuzz {

namespace {

constexpr Index kNone = kNoIndex;

std::string vname(Index v) { return "vertex " + std::to_string(v); }

}  // namespace

namespace {
SoupManifold analyse(const Soup& soup) {
  SoupManifold m;
  const auto n = static_cast<Index>(soup.positions.size());
  m.vertex_count = n;
  auto problem = [&](const char* kind, int line, std::string msg) {
    m.problems.push_back(SoupProblem{kind, line, std::move(msg)});
  };
  auto line_of = [&](std::size_t f) { return f < soup.face_lines.size() ? soup.face_lines[f] : 0; };

  // 1. faces on their own
  std::vector<bool> good(soup.faces.size(), true);
  std::size_t half_edges = 0;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& face = soup.faces[f];
    const std::string fn = "face " + std::to_string(f);
    if (face.empty()) {
      problem("empty_face", line_of(f), fn + " has no vertices");
      good[f] = false;
      continue;
    }
    for (long long i : face)
      if (i < 0 || i >= static_cast<long long>(n)) {
        problem("index_out_of_range", line_of(f),
                fn + " uses vertex index " + std::to_string(i) + " but there are " +
                    std::to_string(n) + " vertices");
        good[f] = false;
        break;
      }
    if (!good[f]) continue;
    for (std::size_t i = 0; i < face.size(); ++i)
      if (face[i] == face[(i + 1) % face.size()]) {
        problem("repeated_consecutive_vertex", line_of(f),
                fn + " repeats " + vname(static_cast<Index>(face[i])) +
                    (face.size() == 1 ? " (a one-vertex face)" : " at consecutive corners"));
        good[f] = false;
        break;
      }
    if (good[f]) half_edges += face.size();
  }

  // 2. half-edges grouped by origin, sorted by target (CSR)
  std::vector<Index> from(half_edges), to(half_edges), face_of(half_edges);
  std::vector<std::size_t> start_of_face(soup.faces.size(), 0);
  {
    std::size_t h = 0;
    for (std::size_t f = 0; f < soup.faces.size(); ++f) {
      start_of_face[f] = h;
      if (!good[f]) continue;
      const auto& face = soup.faces[f];
      for (std::size_t i = 0; i < face.size(); ++i, ++h) {
        from[h] = static_cast<Index>(face[i]);
        to[h] = static_cast<Index>(face[(i + 1) % face.size()]);
        face_of[h] = static_cast<Index>(f);
      }
    }
  }
  std::vector<std::size_t> offset(std::size_t{n} + 1, 0);
  for (std::size_t h = 0; h < half_edges; ++h) ++offset[from[h] + 1];
  for (Index v = 0; v < n; ++v) offset[v + 1] += offset[v];
  std::vector<Index> out(half_edges);
  {
    std::vector<std::size_t> fill(offset.begin(), offset.end() - 1);
    for (std::size_t h = 0; h < half_edges; ++h) out[fill[from[h]]++] = static_cast<Index>(h);
  }
  for (Index v = 0; v < n; ++v)
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(offset[v]),
              out.begin() + static_cast<std::ptrdiff_t>(offset[v + 1]),
              [&](Index a, Index b) { return to[a] != to[b] ? to[a] < to[b] : a < b; });
  // the half-edges a->b, as a range of `out`
  auto range = [&](Index a, Index b) {
    auto first = out.begin() + static_cast<std::ptrdiff_t>(offset[a]);
    auto last = out.begin() + static_cast<std::ptrdiff_t>(offset[a + 1]);
    auto lo = std::lower_bound(first, last, b, [&](Index h, Index x) { return to[h] < x; });
    auto hi = std::upper_bound(lo, last, b, [&](Index x, Index h) { return x < to[h]; });
    return std::pair{lo, hi};
  };

  // 3. edges: each undirected edge used at most twice, once in each direction
  std::vector<Index> twin(half_edges, kNone);
  bool edges_ok = true;
  for (Index a = 0; a < n; ++a) {
    for (std::size_t i = offset[a]; i < offset[a + 1];) {
      const Index b = to[out[i]];
      std::size_t j = i;
      while (j < offset[a + 1] && to[out[j]] == b) ++j;
      const std::size_t ab = j - i;
      auto [lo, hi] = range(b, a);
      const auto ba = static_cast<std::size_t>(hi - lo);
      const std::string en = "edge " + std::to_string(a) + "-" + std::to_string(b);
      if (ab + ba >= 3) {
        if (a < b || ba == 0) {
          // the third use, in face order
          std::vector<Index> uses(out.begin() + static_cast<std::ptrdiff_t>(i), out.begin() + static_cast<std::ptrdiff_t>(j));
          uses.insert(uses.end(), lo, hi);
          std::sort(uses.begin(), uses.end());
          problem("non_manifold_edge", line_of(face_of[uses[2]]),
                  en + " is used by " + std::to_string(ab + ba) + " faces (faces " +
                      std::to_string(face_of[uses[0]]) + ", " + std::to_string(face_of[uses[1]]) +
                      ", " + std::to_string(face_of[uses[2]]) + (ab + ba > 3 ? ", …)" : ")"));
        }
        edges_ok = false;
      } else if (ab == 2) {
        problem("inconsistent_orientation", line_of(face_of[out[i + 1]]),
                "directed edge " + std::to_string(a) + "->" + std::to_string(b) + " is used by faces " +
                    std::to_string(face_of[out[i]]) + " and " + std::to_string(face_of[out[i + 1]]) +
                    ": their orientations disagree");
        edges_ok = false;
      } else if (ba == 1) {
        twin[out[i]] = *lo;
      }
      i = j;
    }
  }
  if (!m.problems.empty() || !edges_ok) return m;

  // 4. edge and dart numbering in order of first appearance
  std::vector<Index> dart(half_edges, kNone);
  Index edges = 0;
  for (std::size_t h = 0; h < half_edges; ++h) {
    if (dart[h] != kNone) continue;
    dart[h] = 2 * edges;
    if (twin[h] != kNone) dart[twin[h]] = 2 * edges + 1;
    ++edges;
  }
  const std::size_t darts = 2 * std::size_t{edges};
  m.origin.assign(darts, kNone);
  m.next.assign(darts, kNone);
  m.hole_dart.assign(darts, false);
  std::vector<Index> hole_out(n, kNone), gaps(n, 0);
  std::vector<int> vertex_line(n, 0);
  for (std::size_t h = 0; h < half_edges; ++h) {
    m.origin[dart[h]] = from[h];
    if (vertex_line[from[h]] == 0) vertex_line[from[h]] = line_of(face_of[h]);
    if (twin[h] == kNone) {  // a boundary half-edge: its reverse is a hole dart leaving `to`
      const Index hole = dart[h] ^ 1u;
      m.origin[hole] = to[h];
      m.hole_dart[hole] = true;
      hole_out[to[h]] = hole;
      ++gaps[to[h]];
    }
  }
  for (Index v = 0; v < n; ++v)
    if (gaps[v] > 1)
      problem("non_manifold_vertex", vertex_line[v],
              vname(v) + " has " + std::to_string(gaps[v]) + " boundary gaps (at most one)");
  if (!m.problems.empty()) return m;
  // 5. rotations: at b, for every face corner u->b->c, next(b->u) = b->c; the hole faces
  //    continue from a boundary half-edge a->b to the hole dart leaving a.
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    if (!good[f]) continue;
    const std::size_t k = soup.faces[f].size(), s = start_of_face[f];
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t h_in = s + i, h_out = s + (i + 1) % k;
      m.next[dart[h_in] ^ 1u] = dart[h_out];
    }
  }
  for (std::size_t h = 0; h < half_edges; ++h)
    if (twin[h] == kNone) m.next[dart[h]] = hole_out[from[h]];
  // one cycle per vertex
  std::vector<Index> valence(n, 0);
  for (std::size_t d = 0; d < darts; ++d) ++valence[m.origin[d]];
  std::vector<bool> seen(darts, false);
  std::vector<bool> vertex_done(n, false);
  for (std::size_t d0 = 0; d0 < darts; ++d0) {
    const Index v = m.origin[d0];
    if (vertex_done[v]) {
      if (!seen[d0]) {
        problem("non_manifold_vertex", vertex_line[v], vname(v) + " has more than one fan of faces");
        seen[d0] = true;
        // mark this fan too so the vertex is reported once
        for (Index d = m.next[d0]; d != d0; d = m.next[d]) seen[d] = true;
      }
      continue;
    }
    vertex_done[v] = true;
    Index d = static_cast<Index>(d0);
    do {
      seen[d] = true;
      d = m.next[d];
    } while (d != d0);
  }
  if (!m.problems.empty()) return m;
  // 6. holes and point-spheres
  std::vector<bool> traced(darts, false);
  for (std::size_t d0 = 0; d0 < darts; ++d0) {
    if (!m.hole_dart[d0] || traced[d0]) continue;
    ++m.holes;
    Index d = static_cast<Index>(d0);
    do {
      traced[d] = true;
      d = m.next[d ^ 1u];
    } while (d != d0);
  }
  m.point_spheres = static_cast<std::size_t>(std::count(valence.begin(), valence.end(), 0u));
  m.valid = true;
  return m;
}

}  // namespace

SoupManifold analyse_soup(const Soup& soup) {
  SoupManifold m = analyse(soup);
  std::stable_sort(m.problems.begin(), m.problems.end(),
                   [](const SoupProblem& a, const SoupProblem& b) { return a.line < b.line; });
  return m;
}

RotationSystem bulk_build(const SoupManifold& m) {
  return RotationSystem::from_arrays(m.vertex_count, m.origin, m.next);
}

RotationTarget rotation_target(const SoupManifold& m) {
  RotationTarget t;
  t.edge_count = static_cast<Index>(m.next.size() / 2);
  t.rotation.assign(m.vertex_count, {});
  std::vector<bool> placed(m.next.size(), false);
  for (std::size_t d0 = 0; d0 < m.next.size(); ++d0) {
    if (placed[d0]) continue;
    auto& rot = t.rotation[m.origin[d0]];
    Index d = static_cast<Index>(d0);
    do {
      placed[d] = true;
      rot.push_back(Dart{d});
      d = m.next[d];
    } while (d != d0);
  }
  return t;
}

RotationTarget rotation_target(const RotationSystem& rs) {
  std::vector<Index> vmap(rs.vertex_id_bound(), kNone), emap(rs.edge_id_bound(), kNone);
  Index nv = 0, ne = 0;
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.has_vertex(VertexId{v})) vmap[v] = nv++;
  for (Index e = 0; e < rs.edge_id_bound(); ++e)
    if (rs.has_edge(EdgeId{e})) emap[e] = ne++;
  RotationTarget t;
  t.edge_count = ne;
  t.rotation.assign(nv, {});
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    rs.for_each_dart_at(VertexId{v}, [&](Dart d) {
      const EdgeId e{emap[d.edge().value]};
      t.rotation[vmap[v]].push_back(d.is_plus() ? Dart::plus(e) : Dart::minus(e));
    });
  return t;
}

Script operator_build_script(const SoupManifold& m) {
  return script_from_rotations(rotation_target(m));
}

}  // namespace topofuzz
