// The differential test of tinymesh against topofuzz's reference kernel: an adapter (the
// whole integration a library needs) built as a topofuzz adapter plugin,
// libtinymesh_adapter.so, against the installed topofuzz package (find_package(topofuzz)).
// topofuzz itself runs the campaign and writes the findings report:
//
//   topofuzz diff --adapter build/libtinymesh_adapter.so[:plant-bug] --seconds S --out DIR
// Exit status: 0 no finding, 1 findings (written to DIR), 2 usage error or a plugin that does
// not load. The option "plant-bug" selects tinymesh's planted bug (tinymesh.hpp).
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "tinymesh.hpp"
#include "topofuzz/diff/plugin.hpp"

namespace {

using namespace topofuzz;

class TinyMeshAdapter final : public diff::Adapter {
 public:
  explicit TinyMeshAdapter(bool bug) : bug_(bug), m_(bug) {}
  std::string name() const override { return "tinymesh"; }
  std::string version() const override {
    return bug_ ? "tinymesh 1.0 (planted bug)" : "tinymesh 1.0";
  }
  diff::Capabilities capabilities() const override { return {}; }  // tinymesh handles every case
  void clear() override {
    m_ = tinymesh::Mesh(bug_);
    darts_.clear();
    verts_.clear();
  }
  void load(const RotationSystem&) override {
    throw std::logic_error("tinymesh has no bulk loader");
  }

  diff::Applied create_vertex(VertexId v) override {
    if (verts_.size() <= v.value) verts_.resize(v.value + 1, -1);
    verts_[v.value] = m_.add_vertex();
    return diff::Applied::by("add_vertex");
  }
  diff::Applied delete_vertex(VertexId v) override {
    m_.remove_vertex(verts_[v.value]);
    return diff::Applied::by("remove_vertex");
  }
  diff::Applied insert_edge(EdgeId e, Corner c1, Corner c2) override {
    // The corner after dart d lies after the incoming half-edge of rev(d) on its face.
    auto vertex_of = [&](Corner c) {
      return c.is_vertex() ? verts_[c.vertex().value] : m_.hs[in_of(c)].to;
    };
    const int h = m_.connect(vertex_of(c1), in_of(c1), vertex_of(c2), in_of(c2));
    if (darts_.size() < 2 * std::size_t{e.value} + 2)
      darts_.resize(2 * std::size_t{e.value} + 2, -1);
    darts_[2 * e.value] = h;
    darts_[2 * e.value + 1] = tinymesh::Mesh::twin(h);
    return diff::Applied::by("connect");
  }
  diff::Applied delete_edge(EdgeId e) override {
    m_.disconnect(darts_[2 * e.value]);
    return diff::Applied::by("disconnect");
  }

  diff::HalfEdgeView view() const override {
    diff::HalfEdgeView v;
    std::vector<int> hi(m_.hs.size(), -1), vi(m_.vs.size(), -1), fi(m_.fs.size(), -1);
    int n = 0;
    for (std::size_t h = 0; h < m_.hs.size(); ++h)
      if (m_.hs[h].alive) hi[h] = n++;
    for (std::size_t x = 0; x < m_.vs.size(); ++x)
      if (m_.vs[x].alive) vi[x] = static_cast<int>(v.vertex_out.size()), v.vertex_out.push_back(-1);
    for (std::size_t f = 0; f < m_.fs.size(); ++f)
      if (m_.fs[f].alive)
        fi[f] = static_cast<int>(v.face_halfedge.size()), v.face_halfedge.push_back(-1);
    auto at = [](const std::vector<int>& map, int i) {
      return i >= 0 && i < static_cast<int>(map.size()) ? map[i] : -1;
    };
    for (std::size_t h = 0; h < m_.hs.size(); ++h) {
      if (!m_.hs[h].alive) continue;
      v.origin.push_back(at(vi, m_.from(static_cast<int>(h))));
      v.next.push_back(at(hi, m_.hs[h].next));
      v.twin.push_back(at(hi, tinymesh::Mesh::twin(static_cast<int>(h))));
      v.face.push_back(m_.hs[h].face >= 0 && at(fi, m_.hs[h].face) < 0 ? -2
                                                                       : at(fi, m_.hs[h].face));
    }
    for (std::size_t x = 0; x < m_.vs.size(); ++x)
      if (vi[x] >= 0) v.vertex_out[vi[x]] = at(hi, m_.vs[x].out);
    for (std::size_t f = 0; f < m_.fs.size(); ++f)
      if (fi[f] >= 0) v.face_halfedge[fi[f]] = at(hi, m_.fs[f].half);
    for (int d : darts_) v.dart_halfedge.push_back(at(hi, d));
    for (int x : verts_) v.vertex_index.push_back(at(vi, x));
    return v;
  }

 private:
  int in_of(Corner c) const { return c.is_vertex() ? -1 : darts_[c.dart().rev().value]; }
  bool bug_;
  tinymesh::Mesh m_;
  std::vector<int> darts_;  // per topofuzz dart id: a tinymesh half-edge
  std::vector<int> verts_;  // per topofuzz vertex id: a tinymesh vertex
};

std::unique_ptr<diff::Adapter> make_tinymesh(const std::string& options) {
  if (!options.empty() && options != "plant-bug")
    throw std::invalid_argument("unknown option '" + options +
                                "' of the tinymesh adapter (it knows: plant-bug)");
  return std::make_unique<TinyMeshAdapter>(options == "plant-bug");
}

}  // namespace

TOPOFUZZ_ADAPTER_PLUGIN("tinymesh", "tinymesh 1.0, a small half-edge mesh (topofuzz example)",
                        make_tinymesh(options));
