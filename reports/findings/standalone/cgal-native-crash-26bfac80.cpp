// CGAL::Euler::join_loop(h1, h2) writes through the null face when an edge of h2's loop is a
// border edge (the face beyond it is a hole): for each halfedge hii of h1's loop it does
// set_face(hii, face(opposite(gii))) and then set_halfedge(face(hii), hii) without checking
// that the face is not null_face(). In Surface_mesh that indexes the face connectivity array
// at the null index: CGAL's own assertion "_idx < data_.size()" (Surface_mesh/Properties.h)
// fires when assertions are on; built without them it is an out-of-bounds write (the
// segmentation fault topofuzz saw). The documentation allows the input: "glues the cycle of
// halfedges of h1 and h2 together. The vertices in the cycle of h2 get removed. If h1 or h2
// are not border halfedges their faces get removed." with "\pre The faces incident to h and g
// are different and have equal number of edges." (CGAL/boost/graph/Euler_operations.h, 5.5.1;
// the same code in a later upstream version). Expected: the glued edge of h1 becomes a border
// halfedge, the mesh valid.
// Found by topofuzz native (reports/native/native.md, finding cgal-native-crash-26bfac80).
// Needs only CGAL: g++ -std=c++17 THIS.cpp && ./a.out
// Exit status 1 while the bug is present, 0 once join_loop handles the border beside h2.
//
// The mesh: two boxes (make_hexahedron); the second has a hole (make_hole on one face). h1 on
// a face of the closed box, h2 on a side face of the open box whose opposite is a border
// halfedge. Two components, so the glue joins them: a valid open surface of genus 0.
#undef NDEBUG  // CGAL's assertions on, so that the bad index is reported, not written through
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/helpers.h>
#include <sys/wait.h>
#include <unistd.h>

#include <exception>
#include <iostream>

using Point = CGAL::Simple_cartesian<double>::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

int main() {
  Mesh m;
  const Point p(0, 0, 0);
  const auto h1 = CGAL::make_hexahedron(p, p, p, p, p, p, p, p, m);  // the closed box
  const auto hb = CGAL::make_hexahedron(p, p, p, p, p, p, p, p, m);
  CGAL::Euler::make_hole(hb, m);  // the face of hb is a hole now
  const auto h2 = m.opposite(hb);  // on a side face of the open box; its opposite is border
  std::cout << "before: is_valid = " << m.is_valid(false) << ", is_border(opposite(h2)) = "
            << m.is_border(m.opposite(h2)) << ", degrees " << CGAL::halfedges_around_face(h1, m).size()
            << " and " << CGAL::halfedges_around_face(h2, m).size() << "\n";
  std::cout.flush();
  const pid_t child = fork();
  if (child == 0) {
    try {
      CGAL::Euler::join_loop(h1, h2, m);
    } catch (const std::exception& e) {
      std::cout << "join_loop threw: " << e.what() << "\n";
      std::cout.flush();
      _exit(3);
    }
    m.collect_garbage();
    // expected: 12 vertices, 20 edges, 9 faces and one border loop of 4 halfedges
    const bool ok = m.is_valid(false) && m.number_of_vertices() == 12 &&
                    m.number_of_edges() == 20 && m.number_of_faces() == 9;
    _exit(ok ? 0 : 2);
  }
  int status = 0;
  waitpid(child, &status, 0);
  if (WIFSIGNALED(status)) {
    std::cout << "BUG: join_loop with a border beside h2's loop died with signal " << WTERMSIG(status) << "\n";
    return 1;
  }
  if (WEXITSTATUS(status) == 3) {
    std::cout << "BUG: join_loop with a border beside h2's loop indexed the null face\n";
    return 1;
  }
  if (WEXITSTATUS(status) != 0) {
    std::cout << "BUG: join_loop with a border beside h2's loop left a wrong mesh\n";
    return 1;
  }
  std::cout << "ok: join_loop handled the border beside h2's loop\n";
  return 0;
}
