// Operator-only construction (chapter 5): any rotation system is reached from point-spheres
// by CREATEVERTEX and INSERTEDGE alone (Theorem 5.1.1).
#pragma once

#include <stdexcept>
#include <vector>

#include "topofuzz/kernel/handles.hpp"
#include "topofuzz/kernel/script.hpp"

namespace topofuzz {

/// A target rotation system on vertices 0…n-1 and edges 0…m-1: per vertex, its darts in
/// counter-clockwise order.
struct RotationTarget {
  std::vector<std::vector<Dart>> rotation;
  Index edge_count = 0;
};

class BuildError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Rotations of an oriented closed polygon mesh: at vertex b, for every face walk a→b→c, the
/// dart b→c follows the dart b→a. Edges are numbered in order of first appearance, their +
/// dart in the direction first seen. Throws BuildError unless every directed edge is used
/// once and its reverse once, with indices in range (the strict reader of the formats
/// issue reports such problems in detail).
RotationTarget rotations_from_polygons(Index vertex_count,
                                       const std::vector<std::vector<Index>>& faces);

/// A script that creates the vertices and inserts edges 0…m-1 in order, each dart right
/// after its nearest already-inserted predecessor in the target rotation, so the result is
/// exactly `target`. One shape cannot be made by INSERTEDGE in id order: a self-loop whose
/// darts are to sit side by side as k-, k+ among darts already inserted. Without `reversed`
/// that throws BuildError; with it, such a loop is inserted reversed (its k+ takes the place
/// of the target's k-), its id is appended to `*reversed`, and later corners are named
/// accordingly, so the result is `target` with those edges' darts swapped.
Script script_from_rotations(const RotationTarget& target, std::vector<Index>* reversed = nullptr);

}  // namespace topofuzz
