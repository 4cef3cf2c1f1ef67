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

/// The dense numbering the exports share: per vertex, edge and dart id its dense vertex,
/// edge and face number (-1 where dead).
struct ExportNumbering {
  std::vector<int> vertex, edge, face_of_dart;
  int vertices = 0, edges = 0, faces = 0;
};

/// All three exports of one state, as the three functions above build them, into storage
/// kept from call to call: one numbering instead of three, and no allocation once the
/// buffers have grown to the mesh (the whole-mesh oracles of a Lockstep run every K
/// operators on small meshes, where allocation was most of their cost).
struct ExportBuffers {
  ExportNumbering numbering;
  WingedEdgeTable winged_edge;
  DlflStructure dlfl;
  HalfEdgeStructure half_edge;
};
void export_all(const RotationSystem& rs, ExportBuffers& out);

}  // namespace topofuzz
