// Export to polygon formats: every face except the holes becomes a polygon (hole faces turn
// back into boundary), point-spheres stay as unreferenced vertices.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "topofuzz/formats/format_error.hpp"
#include "topofuzz/kernel/kernel.hpp"

namespace topofuzz {

/// A mesh with what the polygon formats need besides its rotations.
struct PolygonExport {
  /// One position per live vertex in id order; empty: all at the origin.
  std::vector<std::array<double, 3>> positions;
  /// Per dart id: true on hole faces (from a strict import); empty: no holes.
  std::vector<bool> hole_dart;
};

/// The polygons, as dense vertex indices (live vertices in id order). Throws
/// std::invalid_argument when a polygon file cannot say it: a 1-gon (self-loop) or two
/// edges between the same pair of vertices.
std::vector<std::vector<Index>> export_polygons(const RotationSystem& rs, const PolygonExport& extra);

/// What keeps `rs` from being a polygon mesh of simple polygons, as face-by-face builders and
/// most libraries want one: a self-loop, two edges between one pair of vertices, a face of
/// fewer than 3 sides or one that passes a vertex twice, an isolated vertex; "" when none.
/// O(V + E log E).
std::string polygon_mesh_problem(const RotationSystem& rs);

std::string write_off(const RotationSystem& rs, const PolygonExport& extra);
std::string write_obj(const RotationSystem& rs, const PolygonExport& extra);
std::string write_ply(const RotationSystem& rs, const PolygonExport& extra);

}  // namespace topofuzz
