// The OpenMesh TriMesh adapter (TriMesh_ArrayKernelT, OpenMesh/Core/Mesh/TriConnectivity.hh):
// TriConnectivity's own operators on triangle meshes, driven by `topofuzz native`. The
// minimal operators, the view, the checkers and the raw loader are the PolyMesh adapter's
// (openmesh_mesh.hpp): a TriMesh is the same ArrayKernel.
#include <fmt/format.h>

#include "openmesh_adapter.hpp"
#include "openmesh_mesh.hpp"

namespace topofuzz::openmesh {

namespace {

using detail::H;
using detail::TriMesh;
using detail::V;

class TriMeshAdapter final : public detail::OpenMeshAdapterT<TriMesh> {
 public:
  using OpenMeshAdapterT::OpenMeshAdapterT;
  std::string name() const override { return "openmesh-tri"; }
  std::string version() const override { return openmesh::version() + " TriMesh_ArrayKernelT"; }
  diff::Capabilities capabilities() const override {
    diff::Capabilities c = OpenMeshAdapterT::capabilities();
    c.triangles_only = true;  // TriConnectivity::is_triangles() is true
    return c;
  }

  std::vector<diff::NativeOperator> native_operators() const override {
    std::vector<diff::NativeOperator> out = {
        {CompositeKind::flip_edge, "TriConnectivity::flip"},
        {CompositeKind::split_edge_and_faces, "TriConnectivity::split(EdgeHandle, VertexHandle)"},
        {CompositeKind::add_center_vertex, "TriConnectivity::split(FaceHandle, VertexHandle)"},
        {CompositeKind::contract_edge,
         "PolyConnectivity::collapse (TriConnectivity::is_collapse_ok)"},
        {CompositeKind::vertex_split, "TriConnectivity::vertex_split"}};
    // PolyConnectivity's deletions keep a triangle mesh one
    const std::vector<diff::NativeOperator> deletions = deletion_operators();
    out.insert(out.end(), deletions.begin(), deletions.end());
    return out;
  }

  /// TriConnectivity's flip (bench/bench_native.cpp); the PolyMesh rounds would leave
  /// faces that are no triangles.
  std::function<void()> native_round(const std::string& workload, Dart a, Dart) override {
    const auto eh = m_.edge_handle(ids_.darts.at(a.value));
    if (workload == "flip_flip")
      return [this, eh] {
        m_.flip(eh);
        m_.flip(eh);
      };
    return {};
  }

  std::string native_precondition(const diff::Surface& before, const CompositeOp& op,
                                  const diff::Surface& after) const override {
    if (std::string why = tri_precondition(before, op); !why.empty()) return why;
    if (std::string why = mesh_problem(after); !why.empty()) return why;
    // TriConnectivity.hh: "is_triangles() { return true; }"; add_face: "Faces that aren't
    // triangles will be triangulated"
    if (const std::string p = diff::triangle_mesh_problem(after.rs, after.holes); !p.empty())
      return "a triangle mesh (TriConnectivity::is_triangles()): the result would have " + p;
    return "";
  }

  // ---- builders and readers: the PolyMesh ones on a TriMesh ---------------------------
  std::vector<diff::SoupBuilder> soup_builders() const override {
    return {{"TriConnectivity::add_face", false}, {"OpenMesh::IO::read_mesh (OFF)", true}};
  }
  std::string soup_precondition(const std::string& builder, const diff::PolygonSoup& soup,
                                const std::string& strict_problem) const override {
    if (std::string why =
            detail::OpenMeshAdapterT<TriMesh>::soup_precondition(builder, soup, strict_problem);
        !why.empty())
      return why;
    // TriConnectivity::add_face: "Faces that aren't triangles will be triangulated and added.
    // In this case an invalid face handle will be returned."
    for (std::size_t f = 0; f < soup.faces.size(); ++f)
      if (soup.faces[f].size() != 3)
        return fmt::format(
            "TriConnectivity::add_face: \"Faces that aren't triangles will be "
            "triangulated\": face {} has {} vertices",
            f, soup.faces[f].size());
    return "";
  }

  diff::SoupBuild build_soup(const std::string& builder, const diff::PolygonSoup& soup) override {
    // A face that is no simple polygon reaches the same PolyConnectivity::add_face as on a
    // PolyMesh, whose adapter gives it such faces (and has their aborts and endless loops as
    // outside-domain findings); here they are not passed on, so as not to wait for the same
    // hang again: every face refused.
    if (builder == "TriConnectivity::add_face" && !diff::soup_polygon_problem(soup).empty()) {
      diff::SoupBuild b;
      b.added.assign(soup.faces.size(), false);
      b.mesh = detail::view_of(TriMesh());
      return b;
    }
    return detail::OpenMeshAdapterT<TriMesh>::build_soup(builder, soup);
  }

  std::string surface_problem(const RotationSystem& rs, const HoleFlags& holes) const override {
    if (std::string why = mesh_problem(diff::Surface{rs, holes}); !why.empty()) return why;
    if (const std::string p = diff::triangle_mesh_problem(rs, holes); !p.empty())
      return "a triangle mesh (TriConnectivity::is_triangles()): it has " + p;
    return "";
  }

  diff::Applied apply_native(const CompositeOp& op, const diff::Surface& before,
                             const diff::Surface& after) override {
    auto h = [&](Dart d) { return ids_.darts.at(d.value); };
    const TriMesh::Point at_zero(0, 0, 0);
    std::string route;
    switch (op.kind) {
      case CompositeKind::flip_edge:
        m_.flip(m_.edge_handle(h(Dart::plus(op.args[0].as_edge()))));
        route = "TriConnectivity::flip";
        break;
      case CompositeKind::split_edge_and_faces:
        m_.split(m_.edge_handle(h(Dart::plus(op.args[0].as_edge()))), m_.add_vertex(at_zero));
        route = "TriConnectivity::split(EdgeHandle, VertexHandle)";
        break;
      case CompositeKind::add_center_vertex:
        m_.split(m_.face_handle(h(op.args[0].as_dart())), m_.add_vertex(at_zero));
        route = "TriConnectivity::split(FaceHandle, VertexHandle)";
        break;
      case CompositeKind::contract_edge:  // "The from vertex is marked as deleted"
        m_.collapse(h(op.args[0].as_dart().rev()));
        route = "PolyConnectivity::collapse";
        break;
      case CompositeKind::vertex_split: {
        // vertex_split(v0, v1, vl, vr) leaves the face of v0 -> v1 the triangle (v0, v1, vl)
        // and that of v1 -> v0 (v1, v0, vr). The catalog's new vertex w (v0 here) and v = v1
        // have (vl', v, w) and (vr', w, v) with vl' = origin(d1), vr' = origin(d2): so
        // OpenMesh's vl is origin(d2) and its vr origin(d1).
        const Dart d1 = op.args[0].as_dart(), d2 = op.args[1].as_dart();
        const V v0 = m_.add_vertex(at_zero);
        m_.vertex_split(v0, ids_.verts.at(before.rs.target(d1).value),
                        ids_.verts.at(before.rs.origin(d2).value),
                        ids_.verts.at(before.rs.origin(d1).value));
        route = "TriConnectivity::vertex_split";
        break;
      }
      case CompositeKind::make_hole:
      case CompositeKind::remove_face:
      case CompositeKind::remove_edge_and_faces:
      case CompositeKind::remove_vertex_and_faces:
        return OpenMeshAdapterT::apply_native(op, before, after);
      default: return diff::Applied::outside("not a native operator of this adapter");
    }
    ids_.rebind(before.rs, after.rs, detail::Live<TriMesh>{m_});
    return diff::Applied::by(route);
  }

 private:
  /// TriConnectivity's documented preconditions on `before` ("" when they hold).
  std::string tri_precondition(const diff::Surface& before, const CompositeOp& op) const {
    const Dart d = op.args[0].as_dart();
    switch (op.kind) {
      case CompositeKind::flip_edge: {
        // flip: "Check for topological correctness first using is_flip_ok()"; is_flip_ok:
        // "boundary edges cannot be flipped", nor an edge whose flip is already present
        const auto eh = m_.edge_handle(ids_.darts.at(Dart::plus(op.args[0].as_edge()).value));
        if (!m_.is_flip_ok(eh)) return "flip: is_flip_ok() is false";
        return "";
      }
      case CompositeKind::contract_edge: {
        // collapse: "you should check this using is_collapse_ok()"
        const H hd = ids_.darts.at(d.rev().value);
        if (!const_cast<TriMesh&>(m_).is_collapse_ok(hd))
          return "collapse: is_collapse_ok() is false";
        return "";
      }
      case CompositeKind::add_center_vertex:
        // split(FaceHandle, VertexHandle), "Face split (= 1-to-3)": a boundary loop has no face
        if (before.hole(d)) return "split(FaceHandle): a boundary loop has no face";
        return "";
      case CompositeKind::split_edge_and_faces:  // "Edge split (= 2-to-4 split)": none stated
        return "";
      case CompositeKind::vertex_split: {
        // "Vertex Split: inverse operation to collapse()", no precondition of its own: it asks
        // what the collapse it undoes has, vl and vr distinct and valid (is_collapse_ok: "if vl
        // and vr are equal or both invalid -> fail"); the catalog keeps both faces off holes
        const Dart d2 = op.args[1].as_dart();
        if (before.rs.origin(d) == before.rs.origin(d2))
          return "vertex_split: vl and vr are one vertex (is_collapse_ok: \"if vl and vr are equal "
                 "... fail\")";
        return "";
      }
      case CompositeKind::make_hole:
      case CompositeKind::remove_face:
      case CompositeKind::remove_edge_and_faces:
      case CompositeKind::remove_vertex_and_faces:
        return function_precondition(before, op);  // the PolyMesh adapter's reading
      default: return "not a native operator of this adapter";
    }
  }
};

}  // namespace

std::unique_ptr<diff::Adapter> make_tri_adapter(bool workarounds) {
  return std::make_unique<TriMeshAdapter>(workarounds);
}

}  // namespace topofuzz::openmesh
