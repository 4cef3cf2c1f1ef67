// OpenMesh MeshCheckerT::check reports "halfedges ... do not form a cycle" for a face whose
// boundary holds every halfedge of the mesh: an off-by-one in its cycle walk
// (MeshCheckerT_impl.hh: the loop stops at count == n_halfedges, then reports count ==
// n_halfedges even when the cycle closed at that very step).
// Found by topofuzz (reports/findings/findings.md, finding openmesh-validator_rejects_valid-05ca8db0).
// Needs only OpenMesh: g++ -std=c++17 openmesh-validator_rejects_valid-05ca8db0.cpp -lOpenMeshCore -lOpenMeshTools && ./a.out
// Exit status 1 while the bug is present, 0 once the checker accepts the mesh.
//
// The mesh: two vertices, one edge, one face bounded by both halfedges (the "line" of
// Akleman & Chen, Fig. 2.3: a sphere, V - E + F = 2 - 1 + 1 = 2). The same face next to a
// separate triangle (so it no longer holds every halfedge) passes the checker.
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Utils/MeshCheckerT.hh>

#include <iostream>
#include <sstream>

using Mesh = OpenMesh::PolyMesh_ArrayKernelT<>;

static void add_line(Mesh& m) {
  const auto a = m.new_vertex(), b = m.new_vertex();
  const auto h = m.new_edge(a, b), t = m.opposite_halfedge_handle(h);
  m.set_next_halfedge_handle(h, t);
  m.set_next_halfedge_handle(t, h);
  const auto f = m.new_face();
  m.set_face_handle(h, f), m.set_face_handle(t, f), m.set_halfedge_handle(f, h);
  m.set_halfedge_handle(a, h), m.set_halfedge_handle(b, t);
}

static bool check(const Mesh& m, const char* what) {
  std::ostringstream out;
  const bool ok = OpenMesh::Utils::MeshCheckerT<Mesh>(m).check(OpenMesh::Utils::MeshCheckerT<Mesh>::CHECK_ALL, out);
  std::cout << what << ": " << (ok ? "valid" : "INVALID") << "\n" << out.str();
  return ok;
}

int main() {
  Mesh alone;
  add_line(alone);
  Mesh with_triangle;
  add_line(with_triangle);
  const auto p = with_triangle.add_vertex({0, 0, 0}), q = with_triangle.add_vertex({1, 0, 0}),
             r = with_triangle.add_vertex({0, 1, 0});
  with_triangle.add_face(p, q, r);
  const bool a = check(alone, "line alone (its face holds all 2 halfedges)");
  const bool b = check(with_triangle, "line beside a triangle (its face holds 2 of 8 halfedges)");
  const bool bug = !a && b;
  std::cout << (bug ? "BUG: the same face is rejected only when it holds every halfedge\n" : "ok\n");
  return bug ? 1 : 0;
}
