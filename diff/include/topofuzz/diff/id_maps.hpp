// The map from topofuzz ids to a library's handles that every adapter keeps: per dart id a
// half-edge, per vertex id a vertex. H and V are the library's handle types; a default
// constructed handle must be the null one, and handles must have is_valid() and idx()
// (true of CGAL's Surface_mesh indices and OpenMesh's handles).
#pragma once

#include <cstddef>
#include <vector>

#include "topofuzz/diff/adapter.hpp"

namespace topofuzz::diff {

template <class H, class V>
struct IdMaps {
  std::vector<H> darts;  ///< per topofuzz dart id
  std::vector<V> verts;  ///< per topofuzz vertex id

  void clear() {
    darts.clear();
    verts.clear();
  }
  /// After a library was built from `ref` (reference_view of a rotation system) with
  /// half-edge i as hs[i] and vertex i as vs[i].
  void adopt(const HalfEdgeView& ref, const std::vector<H>& hs, const std::vector<V>& vs) {
    darts.assign(ref.dart_halfedge.size(), H());
    for (std::size_t d = 0; d < ref.dart_halfedge.size(); ++d)
      if (ref.dart_halfedge[d] >= 0) darts[d] = hs[ref.dart_halfedge[d]];
    verts.assign(ref.vertex_index.size(), V());
    for (std::size_t i = 0; i < ref.vertex_index.size(); ++i)
      if (ref.vertex_index[i] >= 0) verts[i] = vs[ref.vertex_index[i]];
  }
  void set_vertex(VertexId v, V x) {
    if (verts.size() <= v.value) verts.resize(v.value + 1, V());
    verts[v.value] = x;
  }
  void set_edge(EdgeId e, H plus, H minus) {
    if (darts.size() < 2 * std::size_t{e.value} + 2)
      darts.resize(2 * std::size_t{e.value} + 2, H());
    darts[2 * e.value] = plus;
    darts[2 * e.value + 1] = minus;
  }
  void drop_edge(EdgeId e) { darts.at(2 * e.value) = darts.at(2 * e.value + 1) = H(); }
  /// Fills the view's id maps; `hi` and `vi` number the library's live half-edges and
  /// vertices densely by idx() (-1 for dead ones), as the view does.
  void fill(HalfEdgeView& v, const std::vector<int>& hi, const std::vector<int>& vi) const {
    auto dense = [](const auto& h, const std::vector<int>& index) {
      return h.is_valid() && static_cast<std::size_t>(h.idx()) < index.size() ? index[h.idx()] : -1;
    };
    v.dart_halfedge.assign(darts.size(), -1);
    for (std::size_t d = 0; d < darts.size(); ++d) v.dart_halfedge[d] = dense(darts[d], hi);
    v.vertex_index.assign(verts.size(), -1);
    for (std::size_t i = 0; i < verts.size(); ++i) v.vertex_index[i] = dense(verts[i], vi);
  }
};

}  // namespace topofuzz::diff
