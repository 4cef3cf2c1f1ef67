// The adapter of ptrmesh (ptrmesh.hpp) as a third-party author would write it: pointer
// handles (IdMaps<Half*, Vert*> with DenseIndex), both views (the corner lists ptrmesh keeps,
// and a half-edge view built from its half-edge records alone), and options that plant a
// bug or make the adapter decline instances:
//   stale-corner, handle-face, join-face, leak, use-after-free   (ptrmesh::Bugs)
//   decline-same-corner   declines INSERTEDGE with both ends in one corner
//   decline-inserts       declines every INSERTEDGE
//   half-edge-view        gives view() only, no corner_view()
// Options are comma-separated, e.g. "stale-corner,half-edge-view".
#pragma once

#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "ptrmesh.hpp"
#include "topofuzz/diff/id_maps.hpp"

namespace ptrmesh {

struct AdapterOptions {
  Bugs bugs;
  bool decline_same_corner = false, decline_inserts = false, half_edge_view = false;

  static AdapterOptions parse(const std::string& text) {
    AdapterOptions o;
    std::stringstream in(text);
    for (std::string word; std::getline(in, word, ',');) {
      if (word.empty()) continue;
      if (word == "stale-corner")
        o.bugs.stale_corner = true;
      else if (word == "handle-face")
        o.bugs.handle_face = true;
      else if (word == "join-face")
        o.bugs.join_face = true;
      else if (word == "leak")
        o.bugs.leak = true;
      else if (word == "use-after-free")
        o.bugs.use_after_free = true;
      else if (word == "decline-same-corner")
        o.decline_same_corner = true;
      else if (word == "decline-inserts")
        o.decline_inserts = true;
      else if (word == "half-edge-view")
        o.half_edge_view = true;
      else
        throw std::invalid_argument("ptrmesh adapter: unknown option '" + word +
                                    "' (stale-corner, handle-face, join-face, leak, "
                                    "use-after-free, decline-same-corner, decline-inserts, "
                                    "half-edge-view)");
    }
    return o;
  }
};

class Adapter final : public topofuzz::diff::Adapter {
 public:
  explicit Adapter(AdapterOptions o) : o_(o), m_(std::make_unique<Mesh>(o.bugs)) {}
  std::string name() const override { return "ptrmesh"; }
  std::string version() const override { return "ptrmesh 1.0 (topofuzz's planted-bug library)"; }
  topofuzz::diff::Capabilities capabilities() const override { return {}; }
  void clear() override {
    m_ = std::make_unique<Mesh>(o_.bugs);
    ids_.clear();
  }
  void load(const topofuzz::RotationSystem&) override {
    throw std::logic_error("ptrmesh has no bulk loader");
  }

  topofuzz::diff::Applied create_vertex(topofuzz::VertexId v) override {
    ids_.set_vertex(v, m_->add_vertex());
    return topofuzz::diff::Applied::by("add_vertex");
  }
  topofuzz::diff::Applied delete_vertex(topofuzz::VertexId v) override {
    m_->remove_vertex(ids_.verts.at(v.value));
    ids_.verts[v.value] = nullptr;
    return topofuzz::diff::Applied::by("remove_vertex");
  }
  topofuzz::diff::Applied insert_edge(topofuzz::EdgeId e, topofuzz::Corner c1,
                                      topofuzz::Corner c2) override {
    if (o_.decline_inserts) return topofuzz::diff::Applied::outside("ptrmesh inserts no edges");
    if (o_.decline_same_corner && c1 == c2)
      return topofuzz::diff::Applied::outside("both ends in one corner");
    // The corner after dart d is the gap after d's own half-edge in its origin's rotation.
    auto after = [&](topofuzz::Corner c) -> Half* {
      return c.is_vertex() ? nullptr : ids_.darts.at(c.dart().value);
    };
    auto vertex = [&](topofuzz::Corner c) -> Vert* {
      return c.is_vertex() ? ids_.verts.at(c.vertex().value) : after(c)->from;
    };
    Half* h = m_->connect(vertex(c1), after(c1), vertex(c2), after(c2));
    ids_.set_edge(e, h, h->twin);
    return topofuzz::diff::Applied::by("connect");
  }
  topofuzz::diff::Applied delete_edge(topofuzz::EdgeId e) override {
    m_->disconnect(ids_.darts.at(2 * e.value));
    ids_.drop_edge(e);
    return topofuzz::diff::Applied::by("disconnect");
  }

  /// The half-edge records alone (no corner lists): a vertex's half-edge is any that leaves it.
  topofuzz::diff::HalfEdgeView view() const override {
    using topofuzz::diff::HalfEdgeView;
    HalfEdgeView v;
    topofuzz::diff::DenseIndex<Half*> hi;
    topofuzz::diff::DenseIndex<Vert*> vi;
    topofuzz::diff::DenseIndex<Face*> fi;
    for (Half* h : m_->halves) hi.add(h);
    for (Vert* x : m_->verts) vi.add(x);
    for (Face* f : m_->faces) fi.add(f);
    v.vertex_out.assign(vi.size(), HalfEdgeView::kNone);
    for (Half* h : m_->halves) {
      v.origin.push_back(vi(h->from));
      v.next.push_back(hi(h->next));
      v.twin.push_back(hi(h->twin));
      const int f = fi(h->face);
      v.face.push_back(f >= 0 ? f : HalfEdgeView::kDeadFace);
      if (v.origin.back() >= 0 && v.vertex_out[v.origin.back()] == HalfEdgeView::kNone)
        v.vertex_out[v.origin.back()] = hi(h);
    }
    for (Face* f : m_->faces) v.face_halfedge.push_back(hi(f->half));
    v.point_sphere_face.assign(vi.size(), HalfEdgeView::kNone);
    for (Vert* x : m_->verts) v.point_sphere_face[vi(x)] = fi(x->point_face);
    ids_.fill_with(v.dart_halfedge, v.vertex_index, hi, vi);
    v.reported_vertices = static_cast<long>(m_->verts.size());
    v.reported_edges = static_cast<long>(m_->halves.size() / 2);
    v.reported_faces = static_cast<long>(m_->faces.size());
    return v;
  }

  /// What ptrmesh stores: each vertex's corner list (the gaps between its half-edges).
  std::optional<topofuzz::diff::CornerView> corner_view() const override {
    if (o_.half_edge_view) return std::nullopt;
    using topofuzz::diff::CornerView;
    CornerView v;
    topofuzz::diff::DenseIndex<Vert*> vi;
    topofuzz::diff::DenseIndex<Face*> fi;
    for (Vert* x : m_->verts) vi.add(x);
    for (Face* f : m_->faces) fi.add(f);
    std::unordered_map<Half*, int> end;  // edge-end of each live half-edge: 2 * edge + end
    for (Half* h : m_->halves)
      if (!end.count(h)) {
        end[h] = 2 * v.edges;
        end[h->twin] = 2 * v.edges + 1;
        ++v.edges;
      }
    std::unordered_map<Half*, int> corner_after, corner_leaving;
    v.vertex_corners.resize(vi.size());
    for (Vert* x : m_->verts) {
      const int u = vi(x);
      const std::size_t n = x->out.size();
      for (std::size_t i = 0; i < std::max<std::size_t>(n, 1); ++i) {
        const int c = static_cast<int>(v.corner_vertex.size());
        Half* leaving = n ? x->out[(i + 1) % n] : nullptr;
        const auto e = leaving ? end.find(leaving) : end.end();
        v.corner_vertex.push_back(u);
        v.corner_edge.push_back(e != end.end() ? e->second / 2 : CornerView::kNone);
        v.corner_end.push_back(e != end.end() ? e->second % 2 : 0);
        v.corner_face.push_back(leaving ? (e != end.end() ? fi(leaving->face) : CornerView::kNone)
                                        : fi(x->point_face));
        v.vertex_corners[u].push_back(c);
        if (n) corner_after[x->out[i]] = c;
        if (leaving) corner_leaving[leaving] = c;
      }
    }
    for (Face* f : m_->faces) {
      if (f->half) {
        const auto it = corner_leaving.find(f->half);
        v.face_corner.push_back(it != corner_leaving.end() ? it->second : CornerView::kNone);
      } else {  // a point-sphere's face: its vertex's one corner
        int c = CornerView::kNone;
        for (Vert* x : m_->verts)
          if (x->point_face == f) c = v.vertex_corners[vi(x)].front();
        v.face_corner.push_back(c);
      }
    }
    ids_.fill_with(
        v.dart_corner, v.vertex_index,
        [&](Half* h) {
          const auto it = corner_after.find(h);
          return it != corner_after.end() ? it->second : CornerView::kNone;
        },
        vi);
    v.reported_vertices = static_cast<long>(m_->verts.size());
    v.reported_edges = static_cast<long>(m_->halves.size() / 2);
    v.reported_faces = static_cast<long>(m_->faces.size());
    return v;
  }

 private:
  AdapterOptions o_;
  std::unique_ptr<Mesh> m_;
  topofuzz::diff::IdMaps<Half*, Vert*> ids_;
};

}  // namespace ptrmesh
