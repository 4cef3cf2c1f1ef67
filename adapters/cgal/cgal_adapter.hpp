// The CGAL Surface_mesh adapter (CGAL 5.5, Debian bookworm), behind the plain adapter API:
// no CGAL type appears here, so only adapters/cgal/cgal.cpp compiles CGAL's headers.
//
// Operators: a same-face INSERTEDGE by CGAL::Euler::split_face and a DELETEEDGE between two
// faces by CGAL::Euler::join_face wherever their documented preconditions hold; every other
// case (1-gons, 2-gons, merges across faces or components, an edge with one face on both
// sides, point-spheres) by Surface_mesh's low-level calls (add_edge, set_next, set_face,
// set_halfedge, remove_edge; diff/halfedge_ops.hpp). Verdicts: Surface_mesh::is_valid,
// CGAL::is_valid_halfedge_graph, is_valid_face_graph and is_valid_polygon_mesh.
#pragma once

#include <memory>
#include <string>

#include "topofuzz/diff/adapter.hpp"

namespace topofuzz::cgal {

/// With `workarounds`, the adapter avoids the library calls of the bugs it is known to have
/// (reports/findings/findings.md): CGAL::Euler::join_face is not used on a self-loop. With
/// `collect_at_random` (the differential engine's default), about one operator in four that
/// leaves removed elements is followed by Surface_mesh::collect_garbage(), so that the
/// comparison checks the library's renumbering too; the benchmarks turn it off (a collection
/// is O(mesh), and Surface_mesh recycles removed elements by itself).
std::unique_ptr<diff::Adapter> make_adapter(bool workarounds = false,
                                            bool collect_at_random = true);

/// CGAL::IO::read_polygon_mesh into a Surface_mesh, as a neutral view (border half-edges have
/// face kBorder; no id maps). Throws std::runtime_error when CGAL cannot read the file.
diff::HalfEdgeView read_view(const std::string& path);

}  // namespace topofuzz::cgal
