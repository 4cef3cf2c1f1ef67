// CGAL::Euler::join_loop on Polyhedron_3 as a FaceGraph: the write through the null face when
// an edge of h2's loop has a border on its other side, as on Surface_mesh
// (cgal-native-crash-26bfac80) and in Polyhedron_3's own join_loop. The program is
// cgal-polyhedron-native-crash-941a1793.cpp with the Euler call. Found by topofuzz native
// (reports/native/native.md, finding cgal-polyhedron-euler-native-crash-f12dc43b). Needs only
// CGAL and the file beside it: g++ -std=c++17 THIS.cpp && ./a.out. Exit status 1 while the bug
// is present.
#define WITH_EULER 1
#include "cgal-polyhedron-native-crash-941a1793.cpp"
