// Loading any supported file into a kernel mesh, for check, replay and convert.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "topofuzz/formats/export.hpp"
#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"

namespace topofuzz::cli {

/// What a file gave: a mesh when it could be read and was valid, or the problems.
struct Loaded {
  std::string file;
  bool input_error = false;  ///< unreadable or malformed: exit 2
  bool valid = false;        ///< a valid 2-manifold under the strict reading
  std::vector<SoupProblem> problems;
  std::optional<LinearMesh> mesh;
  PolygonExport extra;
  std::size_t holes = 0;
};

/// Reads FILE (.ops, .off, .obj, .ply, .stl). For .ops every statement runs with every
/// oracle; a `?` mismatch or an oracle failure is a problem (check failed, exit 1); a bad
/// statement is an input error. With `repair`, polygon files go through the chapter-9 reader.
Loaded load(const std::string& file, bool repair);

/// Counts as JSON-ready numbers.
struct MeshCounts {
  long long vertices, edges, faces, holes, point_spheres, components, chi, genus;
};
MeshCounts counts_of(const Loaded& l);

}  // namespace topofuzz::cli
