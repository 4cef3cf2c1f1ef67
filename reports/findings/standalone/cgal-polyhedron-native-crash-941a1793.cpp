// Polyhedron_3::join_loop(h, g) writes through a null facet when an edge of g's loop has a
// border on its other side. HalfedgeDS_decorator::join_loop (CGAL/HalfedgeDS_decorator.h,
// 5.5.1) does, for each halfedge hii of h's loop, set_face(hii, get_face(gii->opposite())) and
// then set_face_halfedge(hii), which sets hii->face()->halfedge() without checking that the
// face is not the null handle of a border: a null pointer dereference (the segmentation fault
// topofuzz saw). The documentation allows the input: "glues the boundary of the two facets
// denoted by h and g together and returns h. Both facets and the vertices along the facet
// denoted by g gets removed. Both facets may be holes." with "Precondition: ... The facets
// denoted by h and g are different and have equal degree" (HalfedgeDS_decorator.h; the
// Polyhedron_3 manual: "The facets denoted by h and g are different and have equal size").
// Expected: the glued edge of h becomes a border halfedge and the polyhedron is valid.
// CGAL::Euler::join_loop has the same defect (cgal-native-crash-26bfac80 on Surface_mesh);
// compiled with -DWITH_EULER this program calls that one on Polyhedron_3 instead (finding
// cgal-polyhedron-euler-native-crash-f12dc43b).
// Found by topofuzz native (reports/native/native.md, finding
// cgal-polyhedron-native-crash-941a1793). Needs only CGAL: g++ -std=c++17 THIS.cpp && ./a.out
// Exit status 1 while the bug is present, 0 once join_loop handles the border beside g.
//
// The mesh: two boxes (CGAL::make_hexahedron); the second has a hole (make_hole on one face).
// h on a face of the closed box, g on a side face of the open box whose opposite is a border
// halfedge. Two components, so the glue joins them: a valid open surface of genus 0.
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <exception>
#include <iostream>

using Kernel = CGAL::Simple_cartesian<double>;
using Poly = CGAL::Polyhedron_3<Kernel>;

int main() {
  Poly p;
  const Kernel::Point_3 o(0, 0, 0);
  const auto h = CGAL::make_hexahedron(o, o, o, o, o, o, o, o, p);  // the closed box
  const auto hb = CGAL::make_hexahedron(o, o, o, o, o, o, o, o, p);
  p.make_hole(hb);               // the facet of hb is a hole now
  const auto g = hb->opposite();  // on a side facet of the open box; its opposite is border
  std::cout << "before: is_valid = " << p.is_valid(false, 0)
            << ", g->opposite()->is_border() = " << g->opposite()->is_border() << "\n";
  std::cout.flush();
  const pid_t child = fork();
  if (child == 0) {
    try {
#ifdef WITH_EULER
      CGAL::Euler::join_loop(h, g, p);
#else
      p.join_loop(h, g);
#endif
    } catch (const std::exception& e) {
      std::cout << "join_loop threw: " << e.what() << "\n";
      std::cout.flush();
      _exit(3);
    }
    // expected: 12 vertices, 20 edges, 9 facets and one border loop of 4 halfedges
    const bool ok = p.is_valid(false, 0) && p.size_of_vertices() == 12 &&
                    p.size_of_halfedges() == 40 && p.size_of_facets() == 9;
    _exit(ok ? 0 : 2);
  }
  int status = 0;
  waitpid(child, &status, 0);
  if (WIFSIGNALED(status)) {
    std::cout << "BUG: join_loop with a border beside g's loop died with signal " << WTERMSIG(status) << "\n";
    return 1;
  }
  if (WEXITSTATUS(status) != 0) {
    std::cout << "BUG: join_loop with a border beside g's loop "
              << (WEXITSTATUS(status) == 3 ? "threw" : "left a wrong polyhedron") << "\n";
    return 1;
  }
  std::cout << "ok: join_loop handled the border beside g's loop\n";
  return 0;
}
