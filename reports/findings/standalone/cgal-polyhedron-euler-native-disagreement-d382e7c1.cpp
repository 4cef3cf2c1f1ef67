// CGAL::Euler::split_loop on Polyhedron_3 as a FaceGraph: the stale halfedge(v) of the old
// vertices of the cycle, as on Surface_mesh (cgal-native-disagreement-3917ef70) and in
// Polyhedron_3's own split_loop. The program is cgal-polyhedron-native-disagreement-0aa0c26d.cpp
// with the Euler call. Found by topofuzz native (reports/native/native.md, finding
// cgal-polyhedron-euler-native-disagreement-d382e7c1). Needs only CGAL and the file beside it:
// g++ -std=c++17 THIS.cpp && ./a.out. Exit status 1 while the bug is present.
#define WITH_EULER 1
#include "cgal-polyhedron-native-disagreement-0aa0c26d.cpp"
