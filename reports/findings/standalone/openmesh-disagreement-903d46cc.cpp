// OpenMesh PolyConnectivity::remove_edge on a self-loop leaves references to deleted
// halfedges although is_simple_link() holds.
// Found by topofuzz (reports/findings/findings.md, finding openmesh-disagreement-903d46cc).
// Needs only OpenMesh: g++ -std=c++17 openmesh-disagreement-903d46cc.cpp -lOpenMeshCore && ./a.out
// Exit status 1 while the bug is present, 0 once remove_edge handles the loop.
//
// The mesh: one vertex v with two self-loops, a sphere (V - E + F = 1 - 2 + 3 = 2).
//   loop a = (h0, h1), loop b = (h2, h3); faces {h0} (a 1-gon), {h1, h2} (a 2-gon), {h3}.
// remove_edge(edge of h0): the faces of h0 and h1 differ and is_simple_link holds.
// Expected result: loop b alone, faces {h2} and {h3}, nothing live naming a deleted item.
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <iostream>

using Mesh = OpenMesh::PolyMesh_ArrayKernelT<>;

int main() {
  Mesh m;
  m.request_vertex_status();
  m.request_edge_status();
  m.request_halfedge_status();
  m.request_face_status();
  const auto v = m.new_vertex();
  const auto h0 = m.new_edge(v, v), h1 = m.opposite_halfedge_handle(h0);
  const auto h2 = m.new_edge(v, v), h3 = m.opposite_halfedge_handle(h2);
  m.set_next_halfedge_handle(h0, h0);
  m.set_next_halfedge_handle(h1, h2);
  m.set_next_halfedge_handle(h2, h1);
  m.set_next_halfedge_handle(h3, h3);
  const auto f0 = m.new_face(), f1 = m.new_face(), f2 = m.new_face();
  m.set_face_handle(h0, f0), m.set_halfedge_handle(f0, h0);
  m.set_face_handle(h1, f1), m.set_face_handle(h2, f1), m.set_halfedge_handle(f1, h1);
  m.set_face_handle(h3, f2), m.set_halfedge_handle(f2, h3);
  m.set_halfedge_handle(v, h0);
  const auto e = m.edge_handle(h0);
  std::cout << "is_simple_link(e0) = " << m.is_simple_link(e) << "\n";

  m.remove_edge(e);

  auto dead = [&](OpenMesh::HalfedgeHandle h) { return !h.is_valid() || m.status(m.edge_handle(h)).deleted(); };
  int broken = 0;
  for (auto f : {f0, f1, f2})
    if (!m.status(f).deleted() && dead(m.halfedge_handle(f)))
      std::cout << "live face " << f.idx() << " names deleted halfedge " << m.halfedge_handle(f).idx() << "\n", ++broken;
  for (auto h : {h2, h3})
    if (dead(m.next_halfedge_handle(h)))
      std::cout << "live halfedge " << h.idx() << " has deleted next " << m.next_halfedge_handle(h).idx() << "\n", ++broken;
  if (m.halfedge_handle(v).is_valid() && dead(m.halfedge_handle(v)))
    std::cout << "vertex 0 keeps deleted outgoing halfedge " << m.halfedge_handle(v).idx() << "\n", ++broken;
  std::cout << (broken ? "BUG: remove_edge left references to deleted items\n" : "ok: remove_edge handled the self-loop\n");
  return broken ? 1 : 0;
}
