// OpenMesh PolyConnectivity::remove_edge on a boundary edge aborts (or, built without asserts,
// reads the face array at index -1), although the documentation allows it: "The handle of the
// remaining face is returned (InvalidFaceHandle is returned if _eh is a boundary edge)", and
// is_simple_link, its precondition, says "_eh is allowed to be boundary, in which case true is
// returned iff _eh is the only boundary edge of its ajdacent face" (PolyConnectivity.hh, 9.0).
// remove_edge swaps the faces so that the boundary one is rem_fh, then calls
// halfedge_handle(rem_fh) on that invalid face handle (PolyConnectivity.cc).
// Found by topofuzz native (reports/native/native.md, CGAL's and OpenMesh's own operators).
// Needs only OpenMesh: g++ -std=c++17 THIS.cpp -lOpenMeshCore && ./a.out
// Exit status 1 while the bug is present, 0 once remove_edge handles the boundary edge.
//
// The mesh: a fan of six triangles around v0 (a disk); each triangle has exactly one boundary
// edge, so is_simple_link holds for it. Expected: the triangle merges into the boundary.
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <sys/wait.h>
#include <unistd.h>

#include <iostream>
#include <vector>

using Mesh = OpenMesh::PolyMesh_ArrayKernelT<>;

int main() {
  Mesh m;
  m.request_vertex_status();
  m.request_edge_status();
  m.request_halfedge_status();
  m.request_face_status();
  std::vector<Mesh::VertexHandle> v;
  for (int i = 0; i < 7; ++i) v.push_back(m.add_vertex(Mesh::Point(0, 0, 0)));
  for (int i = 1; i <= 6; ++i) m.add_face(v[0], v[i], v[i % 6 + 1]);
  const Mesh::HalfedgeHandle rim = m.find_halfedge(v[1], v[2]);
  const Mesh::EdgeHandle e = m.edge_handle(rim);
  std::cout << "boundary edge v1-v2: is_boundary = " << m.is_boundary(e)
            << ", is_simple_link = " << m.is_simple_link(e) << "\n";
  std::cout.flush();
  const pid_t child = fork();
  if (child == 0) {
    const Mesh::FaceHandle left = m.remove_edge(e);
    m.garbage_collection();
    // expected: InvalidFaceHandle returned, 5 faces, 6 boundary edges... around the fan
    const bool ok = !left.is_valid() && m.n_faces() == 5 && m.n_edges() == 11;
    _exit(ok ? 0 : 2);
  }
  int status = 0;
  waitpid(child, &status, 0);
  if (WIFSIGNALED(status)) {
    std::cout << "BUG: remove_edge on a boundary edge died with signal " << WTERMSIG(status) << "\n";
    return 1;
  }
  if (WEXITSTATUS(status) != 0) {
    std::cout << "BUG: remove_edge on a boundary edge left a wrong mesh\n";
    return 1;
  }
  std::cout << "ok: remove_edge handled the boundary edge\n";
  return 0;
}
