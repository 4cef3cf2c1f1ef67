#include "openmesh_io.hpp"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

namespace topofuzz::openmesh {

ImportCounts read_poly_mesh(const std::string& path) {
  OpenMesh::PolyMesh_ArrayKernelT<> mesh;
  ImportCounts c;
  c.ok = OpenMesh::IO::read_mesh(mesh, path);
  c.vertices = mesh.n_vertices();
  c.edges = mesh.n_edges();
  c.faces = mesh.n_faces();
  return c;
}

std::string version() {
  return "OpenMesh " + std::to_string(OM_VERSION >> 16) + "." + std::to_string((OM_VERSION >> 8) & 0xff);
}

}  // namespace topofuzz::openmesh
