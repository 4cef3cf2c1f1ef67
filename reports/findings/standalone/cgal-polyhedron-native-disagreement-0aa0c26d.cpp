// Polyhedron_3::split_loop(h, i, j) leaves a vertex of the cycle whose halfedge() no longer
// ends at it. HalfedgeDS_decorator::split_loop (CGAL/HalfedgeDS_decorator.h, 5.5.1) moves the
// halfedges on one side of the cycle to the three new vertices (set_vertex(g,
// get_vertex(hnew)) in its three loops) and at the end sets the halfedge of the new vertices
// only (set_vertex_halfedge(hnew), ...), never of the old ones: when an old vertex's halfedge
// was one of the moved ones it now ends at the copy, and Polyhedron_3::is_valid fails ("halfedge
// pointer in vertex corrupted"). The documented preconditions hold (CGAL/Polyhedron_3.h):
// "h,i,j are distinct, consecutive vertices of the polyhedron and form a cycle: i.e.
// h->vertex() == i->opposite()->vertex(), ..., j->vertex() == h->opposite()->vertex(). The six
// facets incident to h,i,j are all distinct." Expected: a valid polyhedron.
// CGAL::Euler::split_loop, written after it, has the same defect (cgal-native-disagreement-
// 3917ef70 on Surface_mesh); compiled with -DWITH_EULER this program calls that one on
// Polyhedron_3 instead (finding cgal-polyhedron-euler-native-disagreement-d382e7c1).
// Found by topofuzz native (reports/native/native.md, finding
// cgal-polyhedron-native-disagreement-0aa0c26d). Needs only CGAL: g++ -std=c++17 THIS.cpp && ./a.out
// Exit status 1 while the bug is present, 0 once split_loop resets the old vertices' halfedges.
//
// The mesh: a 3 x 3 triangulated torus (CGAL::Euler::add_face); the cycle: a column of three
// edges (i, j) -> (i+1, j), which bounds no face and has six distinct triangles beside it. Each
// column is cut both ways round (6 cuts, each on a fresh torus).
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>

#include <iostream>
#include <utility>
#include <vector>

using Poly = CGAL::Polyhedron_3<CGAL::Simple_cartesian<double>>;
using VH = Poly::Vertex_handle;
using HH = Poly::Halfedge_handle;

int main() {
  int broken = 0, cuts = 0;
  for (int column = 0; column < 3; ++column)
    for (int reversed = 0; reversed < 2; ++reversed) {
      Poly p;
      std::vector<VH> v;
      for (int i = 0; i < 9; ++i) v.push_back(add_vertex(p));
      const auto at = [&](int i, int j) { return v[(i % 3) * 3 + (j % 3)]; };
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          CGAL::Euler::add_face(std::vector<VH>{at(i, j), at(i + 1, j), at(i + 1, j + 1)}, p);
          CGAL::Euler::add_face(std::vector<VH>{at(i, j), at(i + 1, j + 1), at(i, j + 1)}, p);
        }
      HH h[3];
      for (int k = 0; k < 3; ++k)
        h[k] = reversed ? halfedge(at(k + 1, column), at(k, column), p).first
                        : halfedge(at(k, column), at(k + 1, column), p).first;
      if (reversed) std::swap(h[0], h[2]);  // still a cycle: h[0]->vertex() is h[1]'s source, ...
      const bool valid_before = p.is_valid(false, 0);
#ifdef WITH_EULER
      CGAL::Euler::split_loop(h[0], h[1], h[2], p);
#else
      p.split_loop(h[0], h[1], h[2]);
#endif
      ++cuts;
      int stale = 0;
      for (auto x = p.vertices_begin(); x != p.vertices_end(); ++x)
        if (x->halfedge()->vertex() != x) ++stale;
      const bool valid_after = p.is_valid(false, 0);
      std::cout << "column " << column << (reversed ? " reversed" : "") << ": is_valid before "
                << valid_before << ", after " << valid_after << "; " << stale
                << " vertices whose halfedge does not end at them\n";
      if (stale || !valid_after) ++broken;
    }
  std::cout << (broken ? "BUG: " : "ok: ") << broken << " of " << cuts
            << " split_loop calls left a vertex with a halfedge that does not end at it\n";
  return broken ? 1 : 0;
}
