// Exports of a kernel mesh to the three classic structures the validators read. Live
// vertices and edges are renumbered densely in id order (identity when nothing was
// deleted); faces are numbered in the order algorithm Facing finds them.
#pragma once

#include "topofuzz/oracles/validity.hpp"

namespace topofuzz {

class RotationSystem;

WingedEdgeTable to_winged_edge(const RotationSystem& rs);
DlflStructure to_dlfl(const RotationSystem& rs);
/// Point-spheres become vertices without a half-edge (no face record), as in CGAL/OpenMesh.
HalfEdgeStructure to_half_edge(const RotationSystem& rs);

}  // namespace topofuzz
