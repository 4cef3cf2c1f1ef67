// OpenMesh PolyMesh, behind a plain interface (no OpenMesh types here).
#pragma once

#include <cstddef>
#include <string>

namespace topofuzz::openmesh {

struct ImportCounts {
  bool ok = false;
  std::size_t vertices = 0, edges = 0, faces = 0;
};

/// OpenMesh::IO::read_mesh into a PolyMesh_ArrayKernelT<>.
ImportCounts read_poly_mesh(const std::string& path);

/// "OpenMesh 9.0" or the like.
std::string version();

}  // namespace topofuzz::openmesh
