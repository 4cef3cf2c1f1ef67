// The OpenMesh PolyMesh adapter (OpenMesh 9.0, Debian bookworm), behind the plain adapter
// API: no OpenMesh type appears here.
//
// Operators: a same-face INSERTEDGE by PolyConnectivity::insert_edge and a DELETEEDGE by
// PolyConnectivity::remove_edge where their preconditions hold (insert_edge: both corners on
// one face and not the same gap; remove_edge: is_simple_link, two different faces); every
// other case by the ArrayKernel's low-level calls (new_edge, set_next_halfedge_handle,
// set_face_handle, status flags; diff/halfedge_ops.hpp). Debian builds OpenMesh with asserts
// on, so preconditions are checked here before a call, and the engine runs every sequence in
// a forked worker anyway. Verdict: OpenMesh::Utils::MeshCheckerT::check(CHECK_ALL).
//
// OpenMesh only marks deleted elements (no garbage collection here, it would renumber
// handles), and n_vertices()/n_edges()/n_faces() count them, so the view leaves deleted
// elements out and reports no counts of its own.
#pragma once

#include <memory>
#include <string>

#include "topofuzz/diff/adapter.hpp"

namespace topofuzz::openmesh {

/// With `workarounds`, the adapter avoids the library calls of the bugs it is known to have
/// (reports/findings/findings.md): remove_edge is not used on a self-loop.
std::unique_ptr<diff::Adapter> make_adapter(bool workarounds = false);

/// The TriMesh adapter ("openmesh-tri", openmesh_tri.cpp): TriConnectivity's flip, split
/// (edge 2-to-4 and face 1-to-3), collapse and vertex_split on triangle meshes, for `topofuzz
/// native` (Capabilities::triangles_only). Its minimal operators are the PolyMesh adapter's.
std::unique_ptr<diff::Adapter> make_tri_adapter(bool workarounds = false);

/// OpenMesh::IO::read_mesh into a PolyMesh, as a neutral view (border half-edges have face
/// kBorder; no id maps). Throws std::runtime_error when OpenMesh cannot read the file.
diff::HalfEdgeView read_view(const std::string& path);

}  // namespace topofuzz::openmesh
