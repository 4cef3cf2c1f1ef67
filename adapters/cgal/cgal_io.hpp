// CGAL Surface_mesh, behind a plain interface (no CGAL types here).
#pragma once

#include <cstddef>
#include <string>

namespace topofuzz::cgal {

struct ImportCounts {
  bool ok = false;
  std::size_t vertices = 0, edges = 0, faces = 0;
};

/// CGAL::IO::read_polygon_mesh into a Surface_mesh<Point_3<Simple_cartesian<double>>>.
ImportCounts read_surface_mesh(const std::string& path);

/// "CGAL 5.5.1" or the like.
std::string version();

}  // namespace topofuzz::cgal
