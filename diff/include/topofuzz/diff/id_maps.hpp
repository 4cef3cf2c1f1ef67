// The map from topofuzz ids to a library's handles that every adapter keeps: per dart id a
// half-edge, per vertex id a vertex. H and V are the library's handle types; a default
// constructed handle must be the null one. Index handles have is_valid() and idx() (CGAL's
// Surface_mesh indices, OpenMesh's handles); pointer handles (H = Half*, a node-based
// library) are null when nullptr and are numbered for the view by a DenseIndex.
#pragma once

#include <cstddef>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "topofuzz/diff/adapter.hpp"

namespace topofuzz::diff {

/// Numbers a pointer-based library's live elements densely, in the order they are added,
/// for a view: index(p) is kNone for nullptr and for anything not added (a dangling
/// pointer to a deleted element shows up that way).
template <class P>
class DenseIndex {
 public:
  /// Adds `p` (once) and returns its index.
  int add(P p) {
    auto [it, fresh] = index_.try_emplace(p, static_cast<int>(order_.size()));
    if (fresh) order_.push_back(p);
    return it->second;
  }
  [[nodiscard]] int operator()(P p) const {
    const auto it = index_.find(p);
    return p == nullptr || it == index_.end() ? HalfEdgeView::kNone : it->second;
  }
  [[nodiscard]] std::size_t size() const { return order_.size(); }
  [[nodiscard]] const std::vector<P>& elements() const { return order_; }

 private:
  std::unordered_map<P, int> index_;
  std::vector<P> order_;
};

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
  /// vertices densely by idx() (-1 for dead ones), as the view does. Index handles only.
  void fill(HalfEdgeView& v, const std::vector<int>& hi, const std::vector<int>& vi) const {
    auto dense = [](const std::vector<int>& index) {
      return [&index](const auto& h) {
        return h.is_valid() && static_cast<std::size_t>(h.idx()) < index.size() ? index[h.idx()]
                                                                                : -1;
      };
    };
    fill_with(v.dart_halfedge, v.vertex_index, dense(hi), dense(vi));
  }
  /// The same with any numbering: `half_index(h)` and `vertex_index(x)` give the view's index
  /// of a handle (kNone for a dead or null one), e.g. DenseIndex for pointer handles. The
  /// outputs are a view's dart and vertex maps (HalfEdgeView or CornerView: for a corner
  /// view, `half_index` gives the corner after the dart).
  template <class HalfIndex, class VertexIndex>
  void fill_with(std::vector<int>& dart_out, std::vector<int>& vertex_out, HalfIndex&& half_index,
                 VertexIndex&& vertex_index) const {
    dart_out.assign(darts.size(), HalfEdgeView::kNone);
    for (std::size_t d = 0; d < darts.size(); ++d)
      if (!is_null(darts[d])) dart_out[d] = half_index(darts[d]);
    vertex_out.assign(verts.size(), HalfEdgeView::kNone);
    for (std::size_t i = 0; i < verts.size(); ++i)
      if (!is_null(verts[i])) vertex_out[i] = vertex_index(verts[i]);
  }
  template <class X>
  static bool is_null(const X& x) {
    if constexpr (std::is_pointer_v<X>)
      return x == nullptr;
    else
      return !x.is_valid();
  }
};

}  // namespace topofuzz::diff
