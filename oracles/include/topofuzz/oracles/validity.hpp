// The Validity Rules (book §4.2, Theorem 19.3.1) on four structures:
//   - the kernel's own rotation arrays and the adjacency lists (vertex-based, §4.2.1),
//   - a winged-edge table (edge-based, algorithm E-Validity, Fig. 4.2),
//   - a DLFL (face-based, algorithm F-Validity, Fig. 4.4),
//   - a general half-edge structure (next, prev, twin, origin, face), which also accepts
//     border half-edges so it can judge CGAL's and OpenMesh's structures.
// Each check is O(m) and reports the first violated rule, naming the element.
//
// Multi-edges and self-loops are handled as the book's closing remarks suggest: every
// reference names a directed edge explicitly (edge id and which end), as in Weiler's
// modified winged-edge structure, never a vertex pair.
#pragma once

#include <array>
#include <vector>

#include "topofuzz/oracles/adjacency_model.hpp"
#include "topofuzz/oracles/violation.hpp"

namespace topofuzz {

class RotationSystem;

// ---- vertex-based -----------------------------------------------------------------------

/// The kernel's arrays: next/prev inverse, origins consistent, one cycle per vertex holding
/// all of its darts, valences and counts right.
Verdict check_rotation_system(const RotationSystem& rs);

/// §4.2.1 on adjacency lists: each edge induces exactly two directed edges (rule 1), each
/// vertex's list holds all and only the directed edges leaving it, once each (rule 2).
Verdict validate_adjacency(const model::AdjacencyLists& lists);

// ---- edge-based: winged-edge ------------------------------------------------------------

/// A directed edge of a winged-edge table: the one of `edge` leaving its vstart
/// (`at_start`) or its vend.
struct WingedRef {
  int edge = -1;
  bool at_start = true;
  bool operator==(const WingedRef&) const = default;
};

/// One edge node (Fig. 4.1) with Weiler's explicit directed references. In rotation terms:
/// nccw / pcw are the darts after / before <vstart, vend> at vstart, ncw / pccw the darts
/// after / before <vend, vstart> at vend; fccw is the face of <vstart, vend> and fcw the
/// face of <vend, vstart>.
struct WingedEdgeRecord {
  int vstart = -1, vend = -1;
  int fcw = -1, fccw = -1;
  WingedRef ncw, pcw, nccw, pccw;
  bool operator==(const WingedEdgeRecord&) const = default;
};

struct WingedEdgeTable {
  std::vector<WingedEdgeRecord> edges;
  /// Per vertex: a directed edge leaving it, or edge -1 for an isolated vertex.
  std::vector<WingedRef> vertices;
  /// Faces are numbered 0 … face_count-1 (point-spheres are implied by isolated vertices).
  int face_count = 0;
  bool operator==(const WingedEdgeTable&) const = default;
};

/// Algorithm E-Validity (Fig. 4.2), then the prev and face components.
Verdict e_validity(const WingedEdgeTable& table);

// ---- face-based: DLFL -------------------------------------------------------------------

/// A directed edge in a face node: which edge, which end, and the vertex it leaves.
struct DlflItem {
  int edge = -1;
  bool plus = true;
  int origin = -1;
  bool operator==(const DlflItem&) const = default;
};

struct DlflFace {
  /// The boundary walk, head to tail; empty for a point-sphere.
  std::vector<DlflItem> boundary;
  /// The vertex of a point-sphere face, -1 otherwise.
  int point_sphere = -1;
  bool operator==(const DlflFace&) const = default;
};

/// A pointer into the face list.
struct DlflPointer {
  int face = -1;
  int position = -1;  ///< -1 on a pointer to a point-sphere face
  bool operator==(const DlflPointer&) const = default;
};

struct DlflStructure {
  std::vector<DlflFace> faces;
  /// Per edge: pointers to its directed edges {k+, k-}.
  std::vector<std::array<DlflPointer, 2>> edges;
  /// Per vertex: pointers to the directed edges leaving it in the face list, or a single
  /// pointer to its point-sphere face when it is isolated.
  std::vector<std::vector<DlflPointer>> vertices;
  bool operator==(const DlflStructure&) const = default;
};

/// Algorithm F-Validity (Fig. 4.4).
Verdict f_validity(const DlflStructure& dlfl);

// ---- half-edge --------------------------------------------------------------------------

struct HalfEdgeStructure {
  static constexpr int kBorder = -1;
  /// Per half-edge. face == kBorder marks a border half-edge (a hole of an open mesh).
  std::vector<int> next, prev, twin, origin, face;
  /// Per vertex: an outgoing half-edge, -1 for an isolated vertex.
  std::vector<int> vertex_halfedge;
  /// Per face: a half-edge on it.
  std::vector<int> face_halfedge;
  bool operator==(const HalfEdgeStructure&) const = default;
};

/// Every invariant of a half-edge structure that represents an oriented 2-manifold (with
/// border cycles allowed): twin is a fixed-point-free involution, prev inverts next,
/// next(h) leaves the head of h, each face and each border loop is one next-cycle, each
/// vertex's outgoing half-edges form exactly one fan, isolated vertices have none.
/// Correct on self-loops, multi-edges, 1-gons, 2-gons, point-spheres and faces on both
/// sides of an edge.
/// O(m) in three passes without allocating; a structure it rejects is checked again by
/// validate_half_edge_by_rule, which names the element.
Verdict validate_half_edge(const HalfEdgeStructure& mesh);

/// The same rules checked one by one in their order (references, twin, prev, head to tail,
/// faces, vertices), with per-face and per-vertex counts: validate_half_edge's message on a
/// structure it rejects. Tests compare the two on corruptions.
Verdict validate_half_edge_by_rule(const HalfEdgeStructure& mesh);

}  // namespace topofuzz
