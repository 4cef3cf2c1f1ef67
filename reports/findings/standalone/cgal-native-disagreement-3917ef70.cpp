// CGAL::Euler::split_loop(h1, h2, h3) leaves a vertex of the cycle whose halfedge(v) no longer
// ends at v. It re-targets the halfedges on one side of the cycle to the three new vertices
// (set_target(nh, target(hnew, g), g) in its three loops) and at the end sets the halfedge of
// the new vertices only (set_halfedge(target(hnew, g), hnew, g), ...), never of the old ones:
// when halfedge(v) was one of the moved halfedges it now points at a halfedge of the copy, and
// Surface_mesh::is_valid fails. The documented preconditions hold: "h1, h2, and h3 denote
// distinct, consecutive halfedges of the graph and form a cycle", "The six faces incident to
// h1, h2, and h3 are all distinct." (CGAL/boost/graph/Euler_operations.h, 5.5.1; the same code
// in a later upstream version). Expected: a valid mesh, halfedge(v) ending at v for every v.
// Found by topofuzz native (reports/native/native.md, finding cgal-native-disagreement-3917ef70).
// Needs only CGAL: g++ -std=c++17 THIS.cpp && ./a.out
// Exit status 1 while the bug is present, 0 once split_loop resets the old vertices' halfedges.
//
// The mesh: a 3 x 3 triangulated torus built with add_face; the cycle: a column of three edges
// (i, j) -> (i+1, j), a 3-cycle that bounds no face, with six distinct triangles beside it.
// Each column is cut both ways round (6 cuts, each on a fresh torus); with the halfedge(v)
// that add_face leaves, some of them hit the stale pointer.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <iostream>
#include <utility>
#include <vector>

using Point = CGAL::Simple_cartesian<double>::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

int main() {
  int broken = 0, cuts = 0;
  for (int column = 0; column < 3; ++column)
    for (int reversed = 0; reversed < 2; ++reversed) {
      Mesh m;
      std::vector<Mesh::Vertex_index> v;
      for (int i = 0; i < 9; ++i) v.push_back(m.add_vertex(Point(0, 0, 0)));
      const auto at = [&](int i, int j) { return v[(i % 3) * 3 + (j % 3)]; };
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
          m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
      Mesh::Halfedge_index h[3];
      for (int k = 0; k < 3; ++k)
        h[k] = reversed ? m.halfedge(at(k + 1, column), at(k, column))
                        : m.halfedge(at(k, column), at(k + 1, column));
      if (reversed) std::swap(h[0], h[2]);  // still a cycle: target(h1) == source(h2), ...
      const bool valid_before = m.is_valid(false);
      CGAL::Euler::split_loop(h[0], h[1], h[2], m);
      ++cuts;
      int stale = 0;
      for (auto x : m.vertices())
        if (m.target(m.halfedge(x)) != x) ++stale;
      const bool valid_after = m.is_valid(false);
      std::cout << "column " << column << (reversed ? " reversed" : "") << ": is_valid before "
                << valid_before << ", after " << valid_after << "; " << stale
                << " vertices whose halfedge does not end at them\n";
      if (stale || !valid_after) ++broken;
    }
  std::cout << (broken ? "BUG: " : "ok: ") << broken << " of " << cuts
            << " split_loop calls left a vertex with a halfedge that does not end at it\n";
  return broken ? 1 : 0;
}
