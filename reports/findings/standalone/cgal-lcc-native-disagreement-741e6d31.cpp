// Combinatorial_map::remove_cell<0> on a vertex of degree 1 (the free end of a dangling edge)
// leaves the other dart of that edge as its own beta2 instead of removing the edge. The
// documented precondition holds: is_removable<0> is true ("An i-cell can be removed if
// i==CMap::dimension or i==CMap::dimension-1, or if there are at most two (i+1)-cell incident
// to it", CGAL/Combinatorial_map.h and the manual's CGAL::is_removable, CGAL 5.5.1: one edge is
// incident). Remove_cell_functor<CMap,0> "merges eventually both incident edges", and with one
// edge it links the edge's remaining dart to itself by beta2. Linear_cell_complex::is_valid()
// accepts the result (it checks beta2(beta2(d)) == d, which a fixed point satisfies), and then
// CGAL's own orbit walks on it never end: count_all_cells() (or CGAL's debug-mode orbit
// assertions) loop forever. Expected: the dangling edge and its free end gone (what contracting
// the edge, contract_cell<1>, gives), or is_removable<0> false.
// Found by topofuzz native (reports/native/native.md, finding
// cgal-lcc-native-disagreement-741e6d31). Needs only CGAL: g++ -std=c++17 THIS.cpp && ./a.out
// Exit status 1 while the bug is present, 0 once the result has no dart that is its own beta2.
//
// The map: one triangle (three darts, 2-free: an open disk), with a dangling edge inserted into
// it at one corner (insert_dangling_cell_1_in_cell_2); then its free end is removed.
#include <CGAL/Linear_cell_complex_for_combinatorial_map.h>
#include <CGAL/Simple_cartesian.h>

#include <iostream>

using Traits = CGAL::Linear_cell_complex_traits<2, CGAL::Simple_cartesian<double>>;
using LCC = CGAL::Linear_cell_complex_for_combinatorial_map<2, 2, Traits>;
using Point = LCC::Point;

int main() {
  LCC lcc;
  const LCC::Dart_handle d = lcc.make_triangle(Point(0, 0), Point(1, 0), Point(0, 1));
  // returns "a dart of the new edge, incident to the new vertex" (Linear_cell_complex_base.h)
  const LCC::Dart_handle leaf = lcc.insert_dangling_cell_1_in_cell_2(d, Point(0.2, 0.2));
  if (!lcc.is_valid() || !lcc.is_removable<0>(leaf)) {
    std::cerr << "setup: the map is not valid, or the free end is not removable\n";
    return 2;
  }
  lcc.remove_cell<0>(leaf);
  int own_twin = 0;
  for (auto it = lcc.darts().begin(); it != lcc.darts().end(); ++it)
    if (!lcc.is_free<2>(it) && lcc.beta<2>(it) == it) ++own_twin;
  const bool valid = lcc.is_valid();
  std::cout << "after remove_cell<0> of the free end: " << lcc.number_of_darts() << " darts, "
            << own_twin << " of them their own beta2; is_valid() = " << valid << "\n";
  if (own_twin > 0) {
    std::cout << "BUG: remove_cell<0> on a vertex of degree 1 made a dart its own beta2"
              << (valid ? " (and is_valid accepts it)" : "") << "\n";
    return 1;
  }
  return 0;
}
