// The CGAL Polyhedron_3 adapters (CGAL 5.5, Debian bookworm) behind the plain adapter API: no
// CGAL type appears here, so only adapters/cgal-polyhedron/polyhedron.cpp compiles
// Polyhedron_3. Both are adapters of `topofuzz native` only (docs/native-operators.md,
// "Polyhedron_3"): Polyhedron_3 holds no isolated vertex, so the minimal operators are declined.
#pragma once

#include <memory>

#include "topofuzz/diff/adapter.hpp"

namespace topofuzz::cgal_polyhedron {

/// "cgal-polyhedron": Polyhedron_3's own Euler operators (split_facet, join_facet, split_vertex,
/// join_vertex, split_edge, flip_edge, create_center_vertex, erase_center_vertex, split_loop,
/// join_loop, make_hole, fill_hole, erase_facet, add_facet_to_border,
/// add_vertex_and_facet_to_border); verdict Polyhedron_3::is_valid.
std::unique_ptr<diff::Adapter> make_adapter(bool workarounds = false);

/// "cgal-polyhedron-euler": the CGAL::Euler functions on Polyhedron_3 as a FaceGraph, as the
/// Surface_mesh adapter calls them; verdicts Polyhedron_3::is_valid and the BGL checkers. With
/// `workarounds`, the calls of known CGAL::Euler bugs are avoided as for Surface_mesh.
std::unique_ptr<diff::Adapter> make_euler_adapter(bool workarounds = false);

}  // namespace topofuzz::cgal_polyhedron
