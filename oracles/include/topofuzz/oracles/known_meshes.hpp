// Known answers from the book: operator scripts with the counts they must give.
#pragma once

#include <string>
#include <vector>

#include "topofuzz/kernel/script.hpp"
#include "topofuzz/oracles/euler.hpp"

namespace topofuzz {

struct KnownMesh {
  std::string name;    ///< e.g. "tetrahedron"
  std::string source;  ///< where the book states it, e.g. "Fig. 5.4"
  Script script;       ///< from the empty mesh, CREATEVERTEX and INSERTEDGE only
  Counts expected;     ///< V E F C G after the script
};

/// Every known-answer mesh: Fig. 2.3's unusual manifolds, two-sided n-gons, the tetrahedron
/// of Fig. 5.4, the five platonic meshes, a cube with one and two handle edges, and the
/// regular meshes of chapter 2 ((4,4), (6,3), (3,6) of genus 1, (4g,4g) for g = 1…10, the
/// genus-2 (4,6) mesh).
std::vector<KnownMesh> known_meshes();

/// Polygon lists of the platonic solids, outward oriented (counter-clockwise from outside).
std::vector<std::vector<Index>> platonic_faces(const std::string& name);

}  // namespace topofuzz
