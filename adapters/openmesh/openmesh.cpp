// The OpenMesh PolyMesh adapter (the shared code is openmesh_mesh.hpp), the readers and the
// version.
#include "openmesh_adapter.hpp"
#include "openmesh_mesh.hpp"

namespace topofuzz::openmesh {

using detail::PolyMesh;

ImportCounts read_poly_mesh(const std::string& path) {
  PolyMesh mesh;
  ImportCounts c;
  c.ok = OpenMesh::IO::read_mesh(mesh, path);
  c.vertices = mesh.n_vertices();
  c.edges = mesh.n_edges();
  c.faces = mesh.n_faces();
  return c;
}

std::string version() {
  return "OpenMesh " + std::to_string(OM_VERSION >> 16) + "." +
         std::to_string((OM_VERSION >> 8) & 0xff);
}

std::unique_ptr<diff::Adapter> make_adapter(bool workarounds) {
  return std::make_unique<detail::OpenMeshAdapterT<PolyMesh>>(workarounds);
}

diff::HalfEdgeView read_view(const std::string& path) {
  PolyMesh mesh;
  if (!OpenMesh::IO::read_mesh(mesh, path))
    throw std::runtime_error(path + ": OpenMesh::IO::read_mesh failed");
  return detail::view_of(mesh);
}

}  // namespace topofuzz::openmesh
