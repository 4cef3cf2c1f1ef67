// CGAL::Euler::join_face on a self-loop leaves an invalid Surface_mesh.
// Found by topofuzz (reports/findings/findings.md, finding cgal-disagreement-997f3b7d).
// Needs only CGAL: g++ -std=c++17 cgal-disagreement-997f3b7d.cpp && ./a.out
// Exit status 1 while the bug is present, 0 once join_face handles the loop.
//
// The mesh: one vertex v with two self-loops, a sphere (V - E + F = 1 - 2 + 3 = 2).
//   loop a = (h0, h1), loop b = (h2, h3); faces {h0} (a 1-gon), {h1, h2} (a 2-gon), {h3}.
// join_face(h0): faces of h0 and opposite(h0) differ and out_degree(v) = 4 >= 3, so the
// documented preconditions hold. Expected result: loop b alone, faces {h2} and {h3}.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <iostream>

using Mesh = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;
using H = Mesh::Halfedge_index;

int main() {
  Mesh m;
  const auto v = m.add_vertex();
  const H h0 = m.add_edge(), h1 = m.opposite(h0), h2 = m.add_edge(), h3 = m.opposite(h2);
  for (H h : {h0, h1, h2, h3}) m.set_target(h, v);
  m.set_next(h0, h0);  // 1-gon
  m.set_next(h1, h2);  // 2-gon h1 -> h2 -> h1
  m.set_next(h2, h1);
  m.set_next(h3, h3);  // 1-gon
  const auto f0 = m.add_face(), f1 = m.add_face(), f2 = m.add_face();
  m.set_face(h0, f0), m.set_halfedge(f0, h0);
  m.set_face(h1, f1), m.set_face(h2, f1), m.set_halfedge(f1, h1);
  m.set_face(h3, f2), m.set_halfedge(f2, h3);
  m.set_halfedge(v, h1);
  std::cout << "before: is_valid = " << m.is_valid(false) << ", out_degree(v) = " << m.degree(v) << "\n";

  CGAL::Euler::join_face(h0, m);

  int broken = 0;
  for (auto f : m.faces())
    if (m.is_removed(m.halfedge(f))) {
      std::cout << "face " << f << " keeps removed halfedge " << m.halfedge(f) << "\n";
      ++broken;
    }
  for (H h : m.halfedges())
    if (m.is_removed(m.next(h))) {
      std::cout << "halfedge " << h << " has removed next " << m.next(h) << "\n";
      ++broken;
    }
  if (!m.is_removed(h2) && m.next(h2) != h2) std::cout << "expected next(h2) == h2 (a 1-gon), got " << m.next(h2) << "\n", ++broken;
  std::cout << "after: " << m.number_of_edges() << " edge(s), " << m.number_of_faces()
            << " face(s); Surface_mesh::is_valid = " << m.is_valid(false) << "\n";
  std::cout << (broken ? "BUG: join_face left an invalid structure\n" : "ok: join_face handled the self-loop\n");
  return broken ? 1 : 0;
}
