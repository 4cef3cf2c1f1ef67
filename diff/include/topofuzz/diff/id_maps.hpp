// The map from topofuzz ids to a library's handles that every adapter keeps: per dart id a
// half-edge, per vertex id a vertex. H and V are the library's handle types; a default
// constructed handle must be the null one. Index handles have is_valid() and idx() (CGAL's
// Surface_mesh indices, OpenMesh's handles); pointer handles (H = Half*, a node-based
// library) are null when nullptr and are numbered for the view by a DenseIndex.
#pragma once

#include <cstddef>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "topofuzz/diff/adapter.hpp"
#include "topofuzz/kernel/holes.hpp"
#include "topofuzz/kernel/rotation_system.hpp"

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
  /// After a library's own composite operator took the reference from `before` to `after`:
  /// maps every live dart of `after` to the library half-edge that plays it, so that the
  /// library's result is compared with the reference up to a renaming of what the operator
  /// touched (a library chooses which of two merged edges survives, which half of a split
  /// edge keeps its handle). Per component of `after`:
  /// - its untouched darts (live before and after with the same origin and the same face
  ///   neighbours, and so their twins) keep their half-edges; the first one is the anchor, and
  ///   a walk over the library's next and twin from it maps the whole component; every other
  ///   untouched dart must be mapped where it was;
  /// - a component without an untouched dart (the operator touched all of it) is matched by
  ///   trying each library half-edge for its first dart.
  /// A component that finds no consistent match keeps its old maps (dead darts dropped), so
  /// that compare() reports the difference. A vertex keeps its handle while the library holds
  /// it; a new one takes the origin of its first dart. `lib` gives the library's live
  /// half-edges (`halfedges()`), `next(h)`, `twin(h)`, `source(h)`, `live(h)` and `live(v)`.
  /// With `holes` (the holes of `after`), a walk also asks a dart on a hole to be played by a
  /// border half-edge and every other dart by a face's (`lib.border(h)`): a library that keeps
  /// holes as missing darts (a combinatorial map) has components whose faces and holes look
  /// alike, e.g. three 2-gons on two vertices, one of them the hole.
  /// Returns false when some component found no match.
  template <class Lib>
  bool rebind(const RotationSystem& before, const RotationSystem& after, const Lib& lib,
              const HoleFlags* holes = nullptr) {
    const Index bound = after.dart_id_bound();
    if (darts.size() < bound) darts.resize(bound, H());
    for (Index d = 0; d < darts.size(); ++d)
      if (!after.has_dart(Dart{d}) || (!is_null(darts[d]) && !lib.live(darts[d]))) darts[d] = H();
    // A vertex the reference keeps and the library still holds pins the walks: its darts
    // must leave that library vertex.
    if (verts.size() < after.vertex_id_bound()) verts.resize(after.vertex_id_bound(), V());
    for (Index x = 0; x < verts.size(); ++x)
      if (!after.has_vertex(VertexId{x}) || (!is_null(verts[x]) && !lib.live(verts[x])))
        verts[x] = V();
    auto untouched = [&](Dart d) {
      for (Dart x : {d, d.rev()})
        if (!before.has_dart(x) || before.origin(x) != after.origin(x) ||
            before.phi(x) != after.phi(x) || before.phi_inverse(x) != after.phi_inverse(x))
          return false;
      return !is_null(darts[d.value]);
    };
    std::vector<char> seen(bound, 0);
    std::unordered_set<H, HandleHash> used;
    bool all = true;
    for (Index start = 0; start < bound; ++start) {
      if (seen[start] || !after.has_dart(Dart{start})) continue;
      std::vector<Dart> component{Dart{start}};
      seen[start] = 1;
      for (std::size_t i = 0; i < component.size(); ++i)
        for (Dart y : {after.phi(component[i]), component[i].rev()})
          if (!seen[y.value]) seen[y.value] = 1, component.push_back(y);
      std::vector<Dart> anchors;
      for (Dart d : component)
        if (untouched(d)) anchors.push_back(d);
      std::unordered_map<Index, H> match;
      bool found = false;
      if (!anchors.empty()) {
        found = walk(after, holes, lib, anchors.front(), darts[anchors.front().value], used, verts,
                     match);
        for (Dart a : anchors)
          found = found && match.count(a.value) && match.at(a.value) == darts[a.value];
      } else {
        for (const H& h : lib.halfedges())
          if (!used.count(h) &&
              (found = walk(after, holes, lib, component.front(), h, used, verts, match)))
            break;
      }
      if (!found) {
        all = false;
        continue;
      }
      for (auto& [d, h] : match) darts[d] = h, used.insert(h);
    }
    for (Index x = 0; x < verts.size(); ++x) {
      const VertexId v{x};
      if (!after.has_vertex(v) || !is_null(verts[x])) continue;
      const Dart d = after.first_dart(v);
      if (d.valid() && !is_null(darts[d.value])) verts[x] = lib.source(darts[d.value]);
    }
    return all;
  }

  template <class X>
  static bool is_null(const X& x) {
    if constexpr (std::is_pointer_v<X>)
      return x == nullptr;
    else
      return !x.is_valid();
  }

 private:
  struct HandleHash {
    std::size_t operator()(const H& h) const {
      if constexpr (std::is_pointer_v<H>)
        return std::hash<H>()(h);
      else
        return std::hash<int>()(h.idx());
    }
  };
  /// Maps the component of `d0` by walking from d0 ↔ h0: phi(d) ↔ next(h), rev(d) ↔ twin(h).
  /// False at the first contradiction (a dead or reused half-edge, two half-edges for a dart,
  /// a dart of a pinned vertex on a half-edge that leaves another library vertex).
  template <class Lib>
  static bool walk(const RotationSystem& after, const HoleFlags* holes, const Lib& lib, Dart d0,
                   H h0, const std::unordered_set<H, HandleHash>& used,
                   const std::vector<V>& pinned, std::unordered_map<Index, H>& match) {
    match.clear();
    std::unordered_set<H, HandleHash> mine;
    std::vector<std::pair<Dart, H>> queue;
    auto take = [&](Dart d, H h) {
      if (is_null(h) || !lib.live(h)) return false;
      if (const auto it = match.find(d.value); it != match.end()) return it->second == h;
      if (used.count(h) || !mine.insert(h).second) return false;
      if constexpr (requires { lib.border(h); })
        if (holes && holes->is_hole(d) != lib.border(h)) return false;
      if (const Index o = after.origin(d).value;
          o < pinned.size() && !is_null(pinned[o]) && lib.source(h) != pinned[o])
        return false;
      match.emplace(d.value, h);
      queue.emplace_back(d, h);
      return true;
    };
    if (!take(d0, h0)) return false;
    for (std::size_t i = 0; i < queue.size(); ++i) {
      const auto [d, h] = queue[i];
      if (!take(after.phi(d), lib.next(h)) || !take(d.rev(), lib.twin(h))) return false;
    }
    return true;
  }
};

}  // namespace topofuzz::diff
