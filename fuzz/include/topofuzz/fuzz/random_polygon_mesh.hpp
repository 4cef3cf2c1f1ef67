// Random closed polygon meshes of simple polygons (no self-loop, no multi-edge, no face that
// passes a vertex twice, every vertex of valence 3 or more): what the libraries' builders and
// subdivision methods document as their domain. A platonic solid or a regular torus changed by
// random composite operators (flip_edge, split_edge_and_faces, add_center_vertex, and for
// general polygons split_face and join_face), each kept only when the mesh stays in that domain.
#pragma once

#include <cstdint>

#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz::gen {

/// `moves` random moves from a base chosen by `seed`; with `triangles`, every face a triangle.
/// Deterministic in its arguments; ids dense.
RotationSystem random_polygon_mesh(std::uint64_t seed, unsigned moves, bool triangles);

}  // namespace topofuzz::gen
