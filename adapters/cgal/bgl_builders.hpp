// The documented preconditions of CGAL's BGL builders (CGAL::Euler::add_face and
// CGAL::IO::read_polygon_mesh), shared by the adapters whose mesh is a FaceGraph: Surface_mesh
// (cgal.cpp) and Polyhedron_3 with CGAL::Euler (adapters/cgal-polyhedron).
#pragma once

#include <string>

#include "topofuzz/diff/builders.hpp"

namespace topofuzz::cgal {

/// Both face builders take vertices of the mesh; Euler::add_face: "@pre vr contains at least 3
/// vertices" (Surface_mesh::add_face states none and is read the same way); a face of a polygon
/// mesh is a simple polygon (no vertex twice, as for the native operators). "" when they hold.
inline std::string bgl_face_precondition(const diff::PolygonSoup& soup) {
  if (const std::string p = diff::soup_polygon_problem(soup); !p.empty())
    return "a polygon mesh of simple faces of three vertices or more (Euler::add_face: \"@pre "
           "vr contains at least 3 vertices\"): " +
           p;
  return "";
}

/// CGAL::IO::read_polygon_mesh (BGL, without Polygon_mesh_processing's repair): "The data is
/// expected to represent a 2-manifold (possibly with borders)." "" when the strict reader reads
/// one (or `builder` is no reader).
inline std::string bgl_reader_precondition(const std::string& builder,
                                           const std::string& strict_problem) {
  if (builder.find("read_polygon_mesh") == std::string::npos || strict_problem.empty()) return "";
  return "read_polygon_mesh: \"The data is expected to represent a 2-manifold (possibly with "
         "borders).\" (" +
         strict_problem + ")";
}

}  // namespace topofuzz::cgal
