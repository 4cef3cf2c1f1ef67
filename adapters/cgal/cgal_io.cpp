// The one translation unit that includes CGAL.
#include "cgal_io.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/version.h>

namespace topofuzz::cgal {

ImportCounts read_surface_mesh(const std::string& path) {
  using Kernel = CGAL::Simple_cartesian<double>;
  CGAL::Surface_mesh<Kernel::Point_3> mesh;
  ImportCounts c;
  c.ok = CGAL::IO::read_polygon_mesh(path, mesh);
  c.vertices = mesh.number_of_vertices();
  c.edges = mesh.number_of_edges();
  c.faces = mesh.number_of_faces();
  return c;
}

std::string version() { return std::string("CGAL ") + CGAL_STR(CGAL_VERSION); }

}  // namespace topofuzz::cgal
