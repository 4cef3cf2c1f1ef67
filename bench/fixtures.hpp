// Meshes and operator scripts the benchmarks share: the two-sided s-gon (two faces of s
// darts), closed quad and triangle tori, and their corners. A documented fixture: to
// benchmark another library, implement topofuzz::diff::Adapter and add it to kPeers in
// bench_faces.cpp.
#pragma once

#include <random>
#include <vector>

#include "topofuzz/kernel/kernel.hpp"

namespace topofuzz::bench {

/// The darts and tree nodes a face policy stepped over since its counters were reset (0 for a
/// policy without counters): the benchmarks' deterministic `visits`.
template <class P>
double visits_of(const Mesh<P>& m) {
  if constexpr (requires { m.faces().counters(); }) {
    const CostCounters& c = m.faces().counters();
    return static_cast<double>(c.darts_visited + c.tree_nodes_visited);
  } else {
    return 0;
  }
}

/// A rotation system from per-vertex dart lists.
inline RotationSystem from_target(const RotationTarget& t) {
  std::vector<Index> origin(2 * std::size_t{t.edge_count}), next(2 * std::size_t{t.edge_count});
  for (Index v = 0; v < t.rotation.size(); ++v) {
    const auto& r = t.rotation[v];
    for (std::size_t i = 0; i < r.size(); ++i) {
      origin[r[i].value] = v;
      next[r[i].value] = r[(i + 1) % r.size()].value;
    }
  }
  return RotationSystem::from_arrays(static_cast<Index>(t.rotation.size()), std::move(origin),
                                     std::move(next));
}

/// The two-sided s-gon: vertices 0…s-1 on a cycle, edge i from i to i+1; two faces of s darts.
inline RotationSystem two_sided_polygon(Index s) {
  RotationTarget t;
  t.edge_count = s;
  t.rotation.resize(s);
  for (Index i = 0; i < s; ++i) {
    t.rotation[i].push_back(Dart::plus(EdgeId{i}));
    t.rotation[i].push_back(Dart::minus(EdgeId{(i + s - 1) % s}));
  }
  return from_target(t);
}

/// The corner before dart x on its face: inserting there puts the new dart right before x.
inline Corner corner_before(const RotationSystem& rs, Dart x) { return Corner::after(rs.prev(x)); }

/// Two corners of one face of the two-sided s-gon, s/2 darts apart: a chord splits the face
/// into two of s/2 + 1 darts.
inline std::pair<Corner, Corner> chord_corners(const RotationSystem& rs) {
  const Dart x = Dart::plus(EdgeId{0});
  Dart y = x;
  for (Index k = 0; k < rs.edge_count() / 2; ++k) y = rs.phi(y);
  return {corner_before(rs, x), corner_before(rs, y)};
}

/// A corner on each face of the two-sided s-gon, half the polygon apart: an edge between
/// them adds a handle (the two faces become one of 2s + 2 darts).
inline std::pair<Corner, Corner> handle_corners(const RotationSystem& rs) {
  const Dart x = Dart::plus(EdgeId{0});
  const Dart y = Dart::minus(EdgeId{static_cast<Index>(rs.edge_count() / 2)});
  return {corner_before(rs, x), corner_before(rs, y)};
}

/// A closed n x n torus of quads, or of triangles (each quad cut by a diagonal).
inline RotationSystem torus(Index n, bool triangles) {
  std::vector<std::vector<Index>> faces;
  auto at = [n](Index x, Index y) { return (y % n) * n + (x % n); };
  for (Index y = 0; y < n; ++y)
    for (Index x = 0; x < n; ++x) {
      const Index a = at(x, y), b = at(x + 1, y), c = at(x + 1, y + 1), d = at(x, y + 1);
      if (triangles) {
        faces.push_back({a, b, c});
        faces.push_back({a, c, d});
      } else {
        faces.push_back({a, b, c, d});
      }
    }
  return from_target(rotations_from_polygons(n * n, faces));
}

/// The same tori built directly from arrays in O(n^2) (torus() goes through the polygon
/// reader's maps: seconds at 10^6 faces): vertex (x, y) = y n + x; per vertex the edges east
/// (k = c v), north (c v + 1) and, for triangles, north-east (c v + 2), c = 2 or 3; the
/// rotation at each vertex counter-clockwise: east, north-east, north, west, south-west, south.
inline RotationSystem torus_direct(Index n, bool triangles) {
  const Index c = triangles ? 3 : 2, V = n * n;
  std::vector<Index> origin(2 * std::size_t{c} * V), next(origin.size());
  auto at = [n](Index x, Index y) { return (y % n) * n + (x % n); };
  auto plus = [c](Index v, Index k) { return 2 * (c * v + k); };
  for (Index y = 0; y < n; ++y)
    for (Index x = 0; x < n; ++x) {
      const Index v = at(x, y);
      for (Index k = 0; k < c; ++k) {
        origin[plus(v, k)] = v;
        const Index to = k == 0 ? at(x + 1, y) : k == 1 ? at(x, y + 1) : at(x + 1, y + 1);
        origin[plus(v, k) + 1] = to;
      }
      std::vector<Index> ring{plus(v, 0)};
      if (triangles) ring.push_back(plus(v, 2));
      ring.push_back(plus(v, 1));
      ring.push_back(plus(at(x + n - 1, y), 0) + 1);
      if (triangles) ring.push_back(plus(at(x + n - 1, y + n - 1), 2) + 1);
      ring.push_back(plus(at(x, y + n - 1), 1) + 1);
      for (std::size_t i = 0; i < ring.size(); ++i) next[ring[i]] = ring[(i + 1) % ring.size()];
    }
  return RotationSystem::from_arrays(V, std::move(origin), std::move(next));
}

/// `pairs` random DELETEEDGE + re-INSERTEDGE pairs on `rs` (the edge goes back where it was,
/// under a new id), computed once on the implicit kernel so every structure replays the
/// same operators.
inline Script delete_reinsert_script(const RotationSystem& rs, std::size_t pairs,
                                     std::uint64_t seed) {
  ImplicitMesh m{RotationSystem(rs)};
  std::mt19937_64 rng(seed);
  std::vector<EdgeId> live;
  for (Index e = 0; e < rs.edge_id_bound(); ++e)
    if (rs.has_edge(EdgeId{e})) live.push_back(EdgeId{e});
  Script s;
  for (std::size_t i = 0; i < pairs; ++i) {
    const std::size_t k = rng() % live.size();
    const DeleteResult r = m.delete_edge(live[k]);
    s.push_back(Op::delete_edge(live[k]));
    const InsertResult ins = m.insert_edge(r.left_plus, r.left_minus);
    s.push_back(Op::insert_edge(r.left_plus, r.left_minus));
    live[k] = ins.edge;
  }
  return s;
}

}  // namespace topofuzz::bench
