// INSERTEDGE and DELETEEDGE written once on any half-edge library's low-level calls, for the
// cases a library offers no operator for (1-gons, 2-gons, self-loops, merges across faces,
// point-spheres, an edge with one face on both sides). The CGAL and OpenMesh adapters
// instantiate it with their own primitive calls; a third-party adapter may too.
//
// Correspondence with the rotation system: dart d plays half-edge H(d) from origin(d) to
// target(d); the face successor of H(d) is H(phi(d)) = H(next(rev d)). So the rotation
// successor of an outgoing half-edge h is next(twin(h)), and the corner after dart d is the
// gap after the incoming half-edge H(rev d) on its face.
#pragma once

#include <concepts>
#include <cstddef>

namespace topofuzz::diff {

/// The primitive calls a library exposes (CGAL's Surface_mesh low-level API, OpenMesh's
/// ArrayKernel). set_next must also set the successor's prev.
template <class M>
concept LowLevelHalfEdges = requires(M m, typename M::H h, typename M::V v, typename M::F f) {
  { m.null_h() } -> std::same_as<typename M::H>;
  { m.null_f() } -> std::same_as<typename M::F>;
  { m.next(h) } -> std::same_as<typename M::H>;
  { m.prev(h) } -> std::same_as<typename M::H>;
  { m.twin(h) } -> std::same_as<typename M::H>;
  { m.target(h) } -> std::same_as<typename M::V>;
  { m.face(h) } -> std::same_as<typename M::F>;
  m.set_next(h, h);
  m.set_face(h, f);
  m.set_face_halfedge(f, h);
  { m.new_face() } -> std::same_as<typename M::F>;
  m.remove_face(f);
  { m.new_edge(v, v) } -> std::same_as<typename M::H>;  // the half-edge from the first vertex
  m.remove_edge(h);
  m.set_vertex_out(v, h);  // an outgoing half-edge, or null_h() for an isolated vertex
  { m.halfedge_bound() } -> std::convertible_to<std::size_t>;
};

namespace detail {
/// Sets face `f` on the next-cycle of `start`; the bound stops a corrupted cycle.
template <LowLevelHalfEdges M>
void paint_cycle(M& m, typename M::H start, typename M::F f) {
  std::size_t guard = m.halfedge_bound() + 1;
  auto h = start;
  do {
    m.set_face(h, f);
    h = m.next(h);
  } while (h != start && guard-- > 0);
  m.set_face_halfedge(f, start);
}
/// True when `x` lies on the next-cycle of `start`.
template <LowLevelHalfEdges M>
bool on_cycle(M& m, typename M::H start, typename M::H x) {
  std::size_t guard = m.halfedge_bound() + 1;
  auto h = start;
  do {
    if (h == x) return true;
    h = m.next(h);
  } while (h != start && guard-- > 0);
  return false;
}
}  // namespace detail

/// INSERTEDGE between the corner after incoming half-edge `in1` at `v1` (null_h(): `v1` is
/// isolated) and the corner after `in2` at `v2`. Returns the half-edge of k+ (from v1 to v2).
/// Contracts §2: k+ follows the dart of c1 in v1's rotation; on the same gap the rotation
/// reads d, k+, k-, the former successor.
template <LowLevelHalfEdges M>
typename M::H insert_edge_low_level(M& m, typename M::V v1, typename M::H in1, typename M::V v2,
                                    typename M::H in2) {
  using H = typename M::H;
  using F = typename M::F;
  const H none = m.null_h();
  const bool both_isolated_same = in1 == none && in2 == none && v1 == v2;
  const bool same_gap = in1 != none && in1 == in2;
  const F f1 = in1 != none ? m.face(in1) : m.null_f();
  const F f2 = in2 != none ? m.face(in2) : m.null_f();
  const H n1 = in1 != none ? m.next(in1) : none;  // read before anything changes
  const H n2 = in2 != none ? m.next(in2) : none;

  const H kp = m.new_edge(v1, v2);
  const H km = m.twin(kp);
  if (both_isolated_same) {  // a loop on a point-sphere: two 1-gons
    m.set_next(kp, kp);
    m.set_next(km, km);
  } else if (same_gap) {  // d, k+, k-: k- bounds a 1-gon
    m.set_next(in1, kp);
    m.set_next(kp, n1);
    m.set_next(km, km);
  } else {
    const H a1 = in1 != none ? in1 : km, b1 = in1 != none ? n1 : kp;
    const H a2 = in2 != none ? in2 : kp, b2 = in2 != none ? n2 : km;
    m.set_next(a1, kp);
    m.set_next(kp, b2);
    m.set_next(a2, km);
    m.set_next(km, b1);
  }

  if (both_isolated_same) {
    detail::paint_cycle(m, kp, m.new_face());
    detail::paint_cycle(m, km, m.new_face());
  } else if (same_gap || (in1 != none && in2 != none && f1 == f2)) {  // a split
    detail::paint_cycle(m, kp, f1);
    detail::paint_cycle(m, km, m.new_face());
  } else {  // a merge (a point-sphere counts as a face without half-edges)
    F keep = f1 != m.null_f() ? f1 : f2;
    if (keep == m.null_f()) keep = m.new_face();
    detail::paint_cycle(m, kp, keep);
    if (f1 != m.null_f() && f2 != m.null_f() && f1 != f2) m.remove_face(f2);
  }
  if (in1 == none) m.set_vertex_out(v1, kp);
  if (in2 == none && !(both_isolated_same)) m.set_vertex_out(v2, km);
  return kp;
}

/// DELETEEDGE of the edge of half-edge `kp`.
template <LowLevelHalfEdges M>
void delete_edge_low_level(M& m, typename M::H kp) {
  using H = typename M::H;
  using F = typename M::F;
  const H none = m.null_h();
  const H km = m.twin(kp);
  const auto v1 = m.target(km), v2 = m.target(kp);
  const F fp = m.face(kp), fm = m.face(km);

  // Take `out` out of its vertex's rotation; returns the rotation successor that remains, or
  // null_h() when the vertex loses its last half-edge.
  auto unlink = [&](H out) -> H {
    const H after = m.next(m.twin(out));  // rotation successor
    if (after == out) return none;
    m.set_next(m.prev(out), after);
    return after;
  };
  H rest1 = unlink(kp);
  const H rest2 = unlink(km);
  if (rest1 == kp || rest1 == km) rest1 = none;  // a loop whose darts sat side by side
  const bool loop = v1 == v2;

  if (fp != fm) {  // a merge
    const H seed = rest1 != none ? rest1 : rest2;
    if (seed == none) {  // a lone loop on its vertex: both 1-gons go
      m.remove_face(fp);
      m.remove_face(fm);
    } else {
      detail::paint_cycle(m, seed, fp);
      m.remove_face(fm);
    }
  } else {  // one face on both sides: up to two cycles remain
    if (rest1 == none && rest2 == none) {
      m.remove_face(fp);
    } else if (rest1 == none || rest2 == none) {
      detail::paint_cycle(m, rest1 != none ? rest1 : rest2, fp);
    } else {
      detail::paint_cycle(m, rest1, fp);
      if (!detail::on_cycle(m, rest1, rest2)) detail::paint_cycle(m, rest2, m.new_face());
    }
  }
  if (loop) {
    m.set_vertex_out(v1, rest2 != none ? rest2 : rest1);
  } else {
    m.set_vertex_out(v1, rest1);
    m.set_vertex_out(v2, rest2);
  }
  m.remove_edge(kp);
}

}  // namespace topofuzz::diff
