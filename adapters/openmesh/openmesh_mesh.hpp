// The OpenMesh adapters' shared code (PolyMesh in openmesh.cpp, TriMesh in openmesh_tri.cpp),
// templated on the mesh type: the ArrayKernel's low-level calls, the neutral view, the raw
// loader for judge(), the id maps, and the PolyConnectivity operators. Included only by the
// adapter's own translation units (it includes OpenMesh).
#pragma once

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Utils/MeshCheckerT.hh>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "openmesh_io.hpp"
#include "topofuzz/diff/builders.hpp"
#include "topofuzz/diff/compare.hpp"
#include "topofuzz/diff/halfedge_ops.hpp"
#include "topofuzz/diff/id_maps.hpp"
#include "topofuzz/diff/native.hpp"

namespace topofuzz::openmesh::detail {

/// The subdividers of OpenMesh::Subdivider::Uniform this version has (subdivision.cpp), their
/// documented domains, and a run on a fresh mesh built from a soup.
std::vector<diff::SubdivisionMethod> om_subdivision_methods();
std::string om_subdivision_precondition(const std::string& method, const diff::PolygonSoup& soup);
diff::SoupBuild om_subdivide(const std::string& method, const diff::PolygonSoup& soup,
                             unsigned levels);

// Internal linkage, as when this was one translation unit: a crash's signature names the
// library's frames only (the crash namer sees no symbol of an adapter's own code).
namespace {

using H = OpenMesh::HalfedgeHandle;
using V = OpenMesh::VertexHandle;
using F = OpenMesh::FaceHandle;
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

template <class PM>
void request_status(PM& m) {
  m.request_vertex_status();
  m.request_edge_status();
  m.request_halfedge_status();
  m.request_face_status();
}

/// The ArrayKernel's low-level calls in the shape diff::LowLevelHalfEdges wants. A vertex's
/// halfedge in OpenMesh is an outgoing one.
template <class PM>
struct LowLevel {
  using H = detail::H;
  using V = detail::V;
  using F = detail::F;
  PM& m;
  H null_h() const { return H(); }
  F null_f() const { return F(); }
  H next(H h) const { return m.next_halfedge_handle(h); }
  H prev(H h) const { return m.prev_halfedge_handle(h); }
  H twin(H h) const { return m.opposite_halfedge_handle(h); }
  V target(H h) const { return m.to_vertex_handle(h); }
  F face(H h) const { return m.face_handle(h); }
  void set_next(H h, H n) { m.set_next_halfedge_handle(h, n); }
  void set_face(H h, F f) { m.set_face_handle(h, f); }
  void set_face_halfedge(F f, H h) { m.set_halfedge_handle(f, h); }
  F new_face() { return m.new_face(); }
  void remove_face(F f) { m.status(f).set_deleted(true); }
  H new_edge(V from, V to) { return m.new_edge(from, to); }
  void remove_edge(H h) {
    m.status(m.edge_handle(h)).set_deleted(true);
    m.status(h).set_deleted(true);
    m.status(m.opposite_halfedge_handle(h)).set_deleted(true);
  }
  void set_vertex_out(V v, H out) { m.set_halfedge_handle(v, out); }
  std::size_t halfedge_bound() const { return m.n_halfedges(); }
};
static_assert(diff::LowLevelHalfEdges<LowLevel<PolyMesh>>);

template <class PM>
std::vector<diff::LibraryVerdict> verdicts_of(const PM& m) {
  std::ostringstream out;
  const bool ok =
      OpenMesh::Utils::MeshCheckerT<PM>(m).check(OpenMesh::Utils::MeshCheckerT<PM>::CHECK_ALL, out);
  std::string msg = out.str();
  while (!msg.empty() && msg.back() == '\n') msg.pop_back();
  return {diff::LibraryVerdict{"OpenMesh::MeshCheckerT::check", ok, ok ? std::string() : msg}};
}

template <class PM>
diff::HalfEdgeView view_of(const PM& m, std::vector<int>* hi_out = nullptr,
                           std::vector<int>* vi_out = nullptr) {
  const bool has_status = m.has_vertex_status() && m.has_face_status() && m.has_edge_status();
  diff::HalfEdgeView v;
  std::vector<int> hi(m.n_halfedges(), -1), vi(m.n_vertices(), -1), fi(m.n_faces(), -1);
  int n = 0;
  for (std::size_t i = 0; i < m.n_halfedges(); ++i)
    if (!has_status || !m.status(m.edge_handle(H(static_cast<int>(i)))).deleted()) hi[i] = n++;
  for (std::size_t i = 0; i < m.n_vertices(); ++i)
    if (!has_status || !m.status(V(static_cast<int>(i))).deleted())
      vi[i] = static_cast<int>(v.vertex_out.size()), v.vertex_out.push_back(-1);
  for (std::size_t i = 0; i < m.n_faces(); ++i)
    if (!has_status || !m.status(F(static_cast<int>(i))).deleted())
      fi[i] = static_cast<int>(v.face_halfedge.size()), v.face_halfedge.push_back(-1);
  auto h_of = [&](H h) {
    return h.is_valid() && static_cast<std::size_t>(h.idx()) < hi.size() ? hi[h.idx()] : -1;
  };
  auto v_of = [&](V x) {
    return x.is_valid() && static_cast<std::size_t>(x.idx()) < vi.size() ? vi[x.idx()] : -1;
  };
  auto f_of = [&](F f) {
    return f.is_valid() && static_cast<std::size_t>(f.idx()) < fi.size() ? fi[f.idx()] : -1;
  };
  v.origin.resize(n);
  v.next.resize(n);
  v.twin.resize(n);
  v.face.resize(n);
  for (std::size_t i = 0; i < m.n_halfedges(); ++i) {
    if (hi[i] < 0) continue;
    const H h(static_cast<int>(i));
    v.origin[hi[i]] = v_of(m.from_vertex_handle(h));
    v.next[hi[i]] = h_of(m.next_halfedge_handle(h));
    v.twin[hi[i]] = h_of(m.opposite_halfedge_handle(h));
    const F f = m.face_handle(h);
    v.face[hi[i]] = f.is_valid() ? f_of(f) : diff::HalfEdgeView::kBorder;
    if (f.is_valid() && f_of(f) < 0)
      v.face[hi[i]] = -2;  // names a deleted face: the validator reports it
  }
  for (std::size_t i = 0; i < m.n_vertices(); ++i)
    if (vi[i] >= 0) v.vertex_out[vi[i]] = h_of(m.halfedge_handle(V(static_cast<int>(i))));
  for (std::size_t i = 0; i < m.n_faces(); ++i)
    if (fi[i] >= 0) v.face_halfedge[fi[i]] = h_of(m.halfedge_handle(F(static_cast<int>(i))));
  if (hi_out) *hi_out = std::move(hi);
  if (vi_out) *vi_out = std::move(vi);
  return v;
}

/// Makes `m` hold `raw` exactly (corrupt or not), or says why PolyMesh cannot: its
/// halfedges come in implicit pairs (opposite(h) = h ^ 1).
template <class PM>
bool build(PM& m, const diff::HalfEdgeView& raw, std::vector<H>& hs, std::vector<V>& vs,
           std::string& why) {
  m.clear();
  request_status(m);
  const int n = static_cast<int>(raw.next.size());
  const int nv = static_cast<int>(raw.vertex_out.size());
  for (int h = 0; h < n; ++h) {
    const int t = raw.twin[h];
    if (t < 0 || t >= n || t == h || raw.twin[t] != h) {
      why =
          "PolyMesh pairs half-edges implicitly (opposite(h) = h ^ 1): twin must be an involution";
      return false;
    }
    if (raw.origin[h] < 0 || raw.origin[h] >= nv) {
      why = "every half-edge needs a vertex in OpenMesh";
      return false;
    }
  }
  vs.clear();
  for (int i = 0; i < nv; ++i) vs.push_back(m.new_vertex());
  std::vector<F> fs;
  for (std::size_t i = 0; i < raw.face_halfedge.size(); ++i) fs.push_back(m.new_face());
  hs.assign(n, H());
  for (int h = 0; h < n; ++h) {
    if (hs[h].is_valid()) continue;
    const int t = raw.twin[h];
    hs[h] = m.new_edge(vs[raw.origin[h]],
                       vs[raw.origin[t]]);  // OpenMesh stores heads: head(h) = origin(twin h)
    hs[t] = m.opposite_halfedge_handle(hs[h]);
  }
  auto half = [&](int x) { return x >= 0 && x < n ? hs[x] : H(); };
  for (int h = 0; h < n; ++h) {
    if (half(raw.next[h]).is_valid())
      m.set_next_halfedge_handle(hs[h], half(raw.next[h]));  // asserts on invalid
    const int f = raw.face[h];
    m.set_face_handle(hs[h], f >= 0 && f < static_cast<int>(fs.size()) ? fs[f] : F());
  }
  for (int i = 0; i < nv; ++i) m.set_halfedge_handle(vs[i], half(raw.vertex_out[i]));
  for (std::size_t i = 0; i < fs.size(); ++i)
    m.set_halfedge_handle(fs[i], half(raw.face_halfedge[i]));
  return true;
}

/// What IdMaps::rebind asks of the library: the live half-edges and the links between them.
template <class PM>
struct Live {
  const PM& m;
  std::vector<H> halfedges() const {
    std::vector<H> out;
    for (std::size_t i = 0; i < m.n_halfedges(); ++i)
      if (live(H(static_cast<int>(i)))) out.push_back(H(static_cast<int>(i)));
    return out;
  }
  H next(H h) const { return m.next_halfedge_handle(h); }
  H twin(H h) const { return m.opposite_halfedge_handle(h); }
  V source(H h) const { return m.from_vertex_handle(h); }
  bool live(H h) const {
    return h.is_valid() && static_cast<std::size_t>(h.idx()) < m.n_halfedges() &&
           !m.status(m.edge_handle(h)).deleted();  // as view_of reads it
  }
  bool live(V v) const {
    return v.is_valid() && static_cast<std::size_t>(v.idx()) < m.n_vertices() &&
           !m.status(v).deleted();
  }
};

/// The soup's vertices in order, then its faces one by one with add_face: per face, whether
/// it was made.
template <class Mesh>
std::vector<bool> add_soup(Mesh& m, const diff::PolygonSoup& soup) {
  std::vector<V> vs;
  for (const auto& p : soup.positions) vs.push_back(m.add_vertex(typename Mesh::Point(p[0], p[1], p[2])));
  std::vector<bool> added;
  for (const auto& f : soup.faces) {
    std::vector<V> face;
    for (long long i : f) face.push_back(vs.at(static_cast<std::size_t>(i)));
    added.push_back(m.add_face(face).is_valid());
  }
  return added;
}

/// The adapter on a PolyMesh or a TriMesh. PolyConnectivity's insert_edge and split_edge are
/// called qualified: TriConnectivity hides the first and turns the second into its 2-to-4 split.
template <class PM>
class OpenMeshAdapterT : public diff::Adapter {
 public:
  explicit OpenMeshAdapterT(bool workarounds) : workarounds_(workarounds) { request_status(m_); }
  std::string name() const override { return "openmesh"; }
  std::string version() const override { return openmesh::version() + " PolyMesh_ArrayKernelT"; }
  diff::Capabilities capabilities() const override {
    diff::Capabilities c;  // everything, via low-level calls
    c.borders = true;      // boundary half-edges: load_with_holes()
    return c;
  }

  void clear() override {
    m_.clear();
    request_status(m_);
    ids_.clear();
    churn_.clear();
    churn_dead_ = 0;
  }
  void load(const RotationSystem& rs) override { load_with_holes(rs, HoleFlags{}); }

  diff::Applied create_vertex(VertexId v) override {
    ids_.set_vertex(v, m_.new_vertex());
    return diff::Applied::by("PolyMesh::new_vertex");
  }
  diff::Applied delete_vertex(VertexId v) override {
    m_.status(ids_.verts.at(v.value)).set_deleted(true);
    ids_.set_vertex(v, V());
    return diff::Applied::by("status(v).set_deleted");
  }
  diff::Applied insert_edge(EdgeId e, Corner c1, Corner c2) override {
    const auto [v1, in1] = corner(c1);
    const auto [v2, in2] = corner(c2);
    H kp;
    std::string route;
    const bool ok = in1.is_valid() && in2.is_valid() && in1 != in2 &&
                    m_.face_handle(in1).is_valid() && m_.face_handle(in1) == m_.face_handle(in2);
    if (ok) {
      // insert_edge(prev, next): an edge from to(prev) to from(next) with next(prev) = it.
      kp = m_.OpenMesh::PolyConnectivity::insert_edge(in1, m_.next_halfedge_handle(in2));
      route = "PolyConnectivity::insert_edge";
    } else {
      LowLevel<PM> ll{m_};
      kp = diff::insert_edge_low_level(ll, v1, in1, v2, in2);
      route = "low-level insert (new_edge, set_next_halfedge_handle, set_face_handle)";
    }
    ids_.set_edge(e, kp, m_.opposite_halfedge_handle(kp));
    return diff::Applied::by(route);
  }
  diff::Applied delete_edge(EdgeId e) override {
    const H kp = ids_.darts.at(2 * e.value);
    const auto eh = m_.edge_handle(kp);
    const F a = m_.face_handle(kp), b = m_.face_handle(m_.opposite_halfedge_handle(kp));
    std::string route;
    const bool known_bug =
        workarounds_ && m_.from_vertex_handle(kp) == m_.to_vertex_handle(kp);  // a loop
    if (a.is_valid() && b.is_valid() && a != b && m_.is_simple_link(eh) && !known_bug) {
      m_.remove_edge(eh);
      route = "PolyConnectivity::remove_edge";
    } else {
      LowLevel<PM> ll{m_};
      diff::delete_edge_low_level(ll, kp);
      route = "low-level delete (set_next_halfedge_handle, set_face_handle, status)";
    }
    ids_.drop_edge(e);
    return diff::Applied::by(route);
  }

  // ---- OpenMesh's own operators (OpenMesh/Core/Mesh/PolyConnectivity.hh) -----------------
  std::vector<diff::NativeOperator> native_operators() const override {
    std::vector<diff::NativeOperator> out = {
        {CompositeKind::split_face, "PolyConnectivity::insert_edge"},
        {CompositeKind::join_face, "PolyConnectivity::remove_edge"},
        {CompositeKind::split_edge, "PolyConnectivity::split_edge"},
        {CompositeKind::collapse_edge, "PolyConnectivity::collapse"},
        {CompositeKind::contract_edge, "PolyConnectivity::collapse"},
        {CompositeKind::add_center_vertex, "PolyConnectivity::split(FaceHandle, VertexHandle)"},
        {CompositeKind::triangulate_face, "PolyConnectivity::triangulate(FaceHandle)"},
        {CompositeKind::fill_hole, "PolyConnectivity::add_face"},
        {CompositeKind::add_face_to_border, "PolyConnectivity::insert_edge (on a boundary)"},
        {CompositeKind::add_vertex_and_face_to_border, "add_vertex + PolyConnectivity::add_face"}};
    const std::vector<diff::NativeOperator> deletions = deletion_operators();
    out.insert(out.end(), deletions.begin(), deletions.end());
    return out;
  }
  /// delete_face, delete_edge and delete_vertex, each followed by garbage_collection: what
  /// the PolyMesh and the TriMesh adapters both drive.
  static std::vector<diff::NativeOperator> deletion_operators() {
    return {
        {CompositeKind::make_hole, "PolyConnectivity::delete_face(fh, false) + garbage_collection"},
        {CompositeKind::remove_face,
         "PolyConnectivity::delete_face(fh, true) + garbage_collection"},
        {CompositeKind::remove_edge_and_faces,
         "PolyConnectivity::delete_edge(eh, true) + garbage_collection"},
        {CompositeKind::remove_vertex_and_faces,
         "PolyConnectivity::delete_vertex(vh, true) + garbage_collection"}};
  }
  void load_with_holes(const RotationSystem& rs, const HoleFlags& holes) override {
    churn_.clear();
    churn_dead_ = 0;
    const diff::HalfEdgeView v = diff::reference_view(rs, holes);  // holes: boundary half-edges
    std::vector<H> hs;
    std::vector<V> vs;
    std::string why;
    if (!build(m_, v, hs, vs, why)) throw std::logic_error(why);
    // OpenMesh's invariant, which add_face relies on and MeshChecker checks ("outgoing
    // halfedge not on boundary"): a boundary vertex's outgoing half-edge is a boundary one
    for (V x : vs) m_.adjust_outgoing_halfedge(x);
    ids_.adopt(v, hs, vs);
  }
  std::string native_precondition(const diff::Surface& before, const CompositeOp& op,
                                  const diff::Surface& after) const override {
    // The function's documented preconditions first, then the kind of mesh the result is.
    if (std::string why = function_precondition(before, op); !why.empty()) return why;
    return mesh_problem(after);
  }
  std::string surface_problem(const RotationSystem& rs, const HoleFlags& holes) const override {
    return mesh_problem(diff::Surface{rs, holes});
  }
  /// "" when `after` is the kind of mesh OpenMesh holds: faces of three sides or more without
  /// parallel edges, what add_face builds and MeshChecker accepts (a self-loop is a "complex"
  /// edge to it); add_face refuses a "complex vertex" (one on two boundary loops) and
  /// delete_face removes an edge left with the boundary on both sides: a manifold with
  /// boundary.
  static std::string mesh_problem(const diff::Surface& after) {
    if (const std::string p = diff::polygon_mesh_problem(after.rs, after.holes); !p.empty())
      return "a polygon mesh (faces of three sides or more, no self-loops or parallel edges, a "
             "manifold with boundary): the result would have " +
             p;
    return "";
  }
  /// The function's own documented preconditions on `before` ("" when they hold).
  std::string function_precondition(const diff::Surface& before, const CompositeOp& op) const {
    const RotationSystem& rs = before.rs;
    const Dart d = op.args[0].as_dart();
    switch (op.kind) {
      case CompositeKind::join_face:
        // remove_edge: "\pre is_simple_link(_eh). This ensures that there are no hole faces or
        // isolated vertices appearing in result of the operation."
        if (!m_.is_simple_link(m_.edge_handle(ids_.darts.at(2 * op.args[0].as_edge().value))))
          return "remove_edge: \"\\pre is_simple_link(_eh)\"";
        // a boundary edge is documented ("InvalidFaceHandle is returned if _eh is a boundary
        // edge") but aborts: finding openmesh-native-crash-e8a38862, avoided with workarounds
        if (workarounds_ && (before.hole(Dart::plus(op.args[0].as_edge())) ||
                             before.hole(Dart::minus(op.args[0].as_edge()))))
          return "remove_edge on a boundary edge: a known OpenMesh bug, avoided (workarounds)";
        return "";
      case CompositeKind::collapse_edge:
      case CompositeKind::contract_edge: {
        // collapse: "A halfedge collapse may lead to topological inconsistencies. Therefore
        // you should check this using is_collapse_ok()." (which only sets tagged bits)
        const H h = ids_.darts.at(op.args[0].as_dart().rev().value);
        if (!const_cast<PM&>(m_).is_collapse_ok(h)) return "collapse: is_collapse_ok() is false";
        return "";
      }
      case CompositeKind::split_face:
        // insert_edge "assumes _prev_heh and _next_heh are either boundary or pointed to the
        // same face"; on a boundary it makes a new face, which is add_face_to_border
        if (before.hole(op.args[0].as_corner().dart().rev()))
          return "insert_edge: on a boundary \"A new face is created\" (add_face_to_border, not "
                 "split_face)";
        return "";
      case CompositeKind::add_center_vertex:
      case CompositeKind::triangulate_face:
        // split(fh, vh) and triangulate(fh) take a face: a boundary loop has no face handle
        if (before.hole(d))
          return "split(FaceHandle)/triangulate(FaceHandle): a boundary loop has no face";
        return "";
      case CompositeKind::make_hole: {
        // delete_face removes "resulting degenerated empty halfedges as well": with a boundary
        // edge on the face it removes edges, which is remove_face
        bool border = false;
        rs.for_each_dart_of_face(d, [&](Dart x) { border = border || before.hole(x.rev()); });
        if (border)
          return "delete_face(fh, false): with a boundary edge on the face it deletes edges "
                 "(remove_face)";
        return "";
      }
      case CompositeKind::split_edge:   // "inserts a vertex on the edge only"
      case CompositeKind::remove_face:  // delete_face: "Needs the Attributes::Status attribute"
      // delete_edge: "Mark edge (two opposite halfedges) and incident faces deleted. Resulting
      // isolated vertices are marked deleted if _delete_isolated_vertices is true"; delete_vertex:
      // "Mark vertex and all incident edges and faces deleted"; both need the status attributes
      case CompositeKind::remove_edge_and_faces:
      case CompositeKind::remove_vertex_and_faces:
      case CompositeKind::fill_hole:  // add_face: the boundary loop's vertices, in its order
      case CompositeKind::add_face_to_border:
      case CompositeKind::add_vertex_and_face_to_border: return "";
      default: return "not a native operator of this adapter";
    }
  }
  diff::Applied apply_native(const CompositeOp& op, const diff::Surface& before,
                             const diff::Surface& after) override {
    auto h = [&](Dart d) { return ids_.darts.at(d.value); };
    std::string route;
    bool collect = false;
    // the vertices from target(a) to target(b) along their boundary loop: origin(phi(a)) ..
    auto loop_vertices = [&](Dart a, Dart b) {
      std::vector<V> out;
      for (Dart y = before.rs.phi(a);; y = before.rs.phi(y)) {
        out.push_back(ids_.verts.at(before.rs.origin(y).value));
        if (y == b) break;
      }
      out.push_back(ids_.verts.at(before.rs.target(b).value));
      return out;
    };
    switch (op.kind) {
      case CompositeKind::split_face: {  // an edge from to(prev) to from(next)
        const H in1 = h(op.args[0].as_corner().dart().rev()),
                in2 = h(op.args[1].as_corner().dart().rev());
        m_.OpenMesh::PolyConnectivity::insert_edge(in1, m_.next_halfedge_handle(in2));
        route = "PolyConnectivity::insert_edge";
        break;
      }
      case CompositeKind::join_face:
        m_.remove_edge(m_.edge_handle(h(Dart::plus(op.args[0].as_edge()))));
        route = "PolyConnectivity::remove_edge";
        break;
      case CompositeKind::split_edge:
        m_.OpenMesh::PolyConnectivity::split_edge(
            m_.edge_handle(h(Dart::plus(op.args[0].as_edge()))),
            m_.add_vertex(typename PM::Point(0, 0, 0)));
        route = "PolyConnectivity::split_edge";
        break;
      case CompositeKind::collapse_edge:  // "The from vertex is marked as deleted"
      case CompositeKind::contract_edge:  // … and the 2-gons it makes are collapsed too
        m_.collapse(h(op.args[0].as_dart().rev()));
        route = "PolyConnectivity::collapse";
        break;
      case CompositeKind::add_center_vertex:
        m_.split(m_.face_handle(h(op.args[0].as_dart())),
                 m_.add_vertex(typename PM::Point(0, 0, 0)));
        route = "PolyConnectivity::split(FaceHandle, VertexHandle)";
        break;
      case CompositeKind::triangulate_face: {
        // The fan's apex is where the face's own half-edge starts: the catalog fans from
        // origin(d), so the face is first made to name d's half-edge (a representation
        // choice, not a change of topology).
        const H hd = h(op.args[0].as_dart());
        m_.set_halfedge_handle(m_.face_handle(hd), hd);
        m_.triangulate(m_.face_handle(hd));
        route = "PolyConnectivity::triangulate(FaceHandle)";
        break;
      }
      case CompositeKind::make_hole:
      case CompositeKind::remove_face: {
        const bool vertices = op.kind == CompositeKind::remove_face;
        m_.delete_face(m_.face_handle(h(op.args[0].as_dart())), vertices);
        route = vertices ? "PolyConnectivity::delete_face(fh, true)"
                         : "PolyConnectivity::delete_face(fh, false)";
        collect = true;
        break;
      }
      case CompositeKind::remove_edge_and_faces:
        m_.delete_edge(m_.edge_handle(h(Dart::plus(op.args[0].as_edge()))), true);
        route = "PolyConnectivity::delete_edge(eh, true)";
        collect = true;
        break;
      case CompositeKind::remove_vertex_and_faces:
        m_.delete_vertex(ids_.verts.at(op.args[0].as_vertex().value), true);
        route = "PolyConnectivity::delete_vertex(vh, true)";
        collect = true;
        break;
      case CompositeKind::fill_hole: {
        const Dart d = op.args[0].as_dart();
        std::vector<V> loop;
        before.rs.for_each_dart_of_face(
            d, [&](Dart y) { loop.push_back(ids_.verts.at(before.rs.origin(y).value)); });
        if (!m_.add_face(loop).is_valid())
          throw std::runtime_error("add_face returned an invalid face handle");
        route = "PolyConnectivity::add_face";
        break;
      }
      case CompositeKind::add_face_to_border:  // the new face's loop includes prev = d2 and next =
                                               // phi(d1)
        m_.OpenMesh::PolyConnectivity::insert_edge(h(op.args[1].as_dart()),
                                                   h(before.rs.phi(op.args[0].as_dart())));
        route = "PolyConnectivity::insert_edge (on a boundary)";
        break;
      case CompositeKind::add_vertex_and_face_to_border: {
        std::vector<V> face{m_.add_vertex(typename PM::Point(0, 0, 0))};
        const std::vector<V> rest = loop_vertices(op.args[0].as_dart(), op.args[1].as_dart());
        face.insert(face.end(), rest.begin(), rest.end());
        if (!m_.add_face(face).is_valid()) {
          // OpenMesh refused the face (it prints why); the vertex this adapter added for it
          // goes again, so that the refusal leaves the mesh as it was.
          m_.delete_vertex(face.front(), false);
          collect_garbage();
          throw std::runtime_error("add_face returned an invalid face handle");
        }
        route = "add_vertex + PolyConnectivity::add_face";
        break;
      }
      default: return diff::Applied::outside("not a native operator of this adapter");
    }
    ids_.rebind(before.rs, after.rs, Live<PM>{m_});
    if (collect) {
      collect_garbage();
      route += " + garbage_collection";
    }
    return diff::Applied::by(route);
  }

  /// garbage_collection "invalidates all handles": the id maps' handles are passed to it to
  /// be remapped, and the comparison then reads the compacted arrays.
  void collect_garbage() override {
    std::vector<V*> vh;
    std::vector<H*> hh;
    std::vector<F*> fh;
    for (V& v : ids_.verts)
      if (v.is_valid()) vh.push_back(&v);
    for (H& x : ids_.darts)
      if (x.is_valid()) hh.push_back(&x);
    m_.garbage_collection(vh, hh, fh);
  }

  /// PolyConnectivity's split_edge and collapse (bench/bench_native.cpp). Deleted elements are
  /// not reused without garbage_collection(), so the arrays grow by a vertex and an edge a round.
  std::function<void()> native_round(const std::string& workload, Dart a, Dart b) override {
    (void)b;
    const auto eh = m_.edge_handle(ids_.darts.at(a.value));
    if (workload == "split_collapse")
      return [this, eh] {
        const V vh = m_.add_vertex(typename PM::Point(0, 0, 0));
        m_.OpenMesh::PolyConnectivity::split_edge(eh, vh);
        // collapse the new vertex along its other edge, so that eh stays for the next round
        for (const H out : m_.voh_range(vh))
          if (m_.edge_handle(out) != eh) {
            m_.collapse(out);
            break;
          }
      };
    if (workload == "split_join") {
      // churn (bench/bench_churn.cpp): a chord between the targets of a and b, on one face,
      // then remove_edge. Deleted elements are only marked: garbage_collection(), with the
      // half-edges of every such round updated, whenever as many edges died as the mesh had
      // when the first round was made.
      auto st = std::make_shared<ChurnRound>();
      st->h1 = ids_.darts.at(a.value);
      st->h2 = ids_.darts.at(b.value);
      if (churn_.empty()) churn_limit_ = m_.n_edges();
      churn_.push_back(st);
      return [this, st] {
        const H made =
            m_.OpenMesh::PolyConnectivity::insert_edge(st->h1, m_.next_halfedge_handle(st->h2));
        m_.OpenMesh::PolyConnectivity::remove_edge(m_.edge_handle(made));
        if (++churn_dead_ < churn_limit_) return;
        std::vector<V*> vh;
        std::vector<H*> hh;
        std::vector<F*> fh;
        for (const auto& r : churn_) {
          hh.push_back(&r->h1);
          hh.push_back(&r->h2);
        }
        m_.garbage_collection(vh, hh, fh);
        churn_dead_ = 0;
      };
    }
    return {};
  }

  diff::HalfEdgeView view() const override {
    std::vector<int> hi, vi;
    diff::HalfEdgeView v = view_of(m_, &hi, &vi);
    ids_.fill(v, hi, vi);
    return v;
  }
  std::vector<diff::LibraryVerdict> verdicts() const override { return verdicts_of(m_); }
  // ---- builders and readers ----------------------------------------------------------
  std::vector<diff::SoupBuilder> soup_builders() const override {
    return {{"PolyConnectivity::add_face", false}, {"OpenMesh::IO::read_mesh (OFF)", true}};
  }
  std::string soup_precondition(const std::string& builder, const diff::PolygonSoup& soup,
                                const std::string& strict_problem) const override {
    (void)strict_problem;  // neither add_face nor read_mesh asks for a manifold soup
    // add_face: "The vertices have to be already added to the mesh by add_vertex"; a PolyMesh
    // face is a simple polygon of three vertices or more. The reader (ImporterT::add_face)
    // skips such faces itself: it reads only `_indices.size() > 2`, and prints "ImporterT: Face
    // contains invalid vertex index" or "ImporterT: Face has equal vertices".
    if (const std::string p = diff::soup_polygon_problem(soup); !p.empty())
      return builder == "OpenMesh::IO::read_mesh (OFF)"
                 ? "ImporterT::add_face skips faces that are no simple polygon of three vertices "
                   "or more: " +
                       p
                 : "add_face: a simple polygon of three vertices or more, of vertices \"already "
                   "added to the mesh by add_vertex\": " +
                       p;
    return "";
  }
  diff::SoupBuild build_soup(const std::string& builder, const diff::PolygonSoup& soup) override {
    diff::SoupBuild b;
    PM m;
    if (builder == "OpenMesh::IO::read_mesh (OFF)") {
      b.read = OpenMesh::IO::read_mesh(m, soup.off_path);
    } else {
      b.added = add_soup(m, soup);
    }
    b.mesh = view_of(m);
    b.verdicts = verdicts_of(m);
    return b;
  }

  std::vector<diff::SubdivisionMethod> subdivision_methods() const override {
    return om_subdivision_methods();
  }
  std::string subdivision_precondition(const std::string& method,
                                       const diff::PolygonSoup& soup) const override {
    return om_subdivision_precondition(method, soup);
  }
  diff::SoupBuild subdivide(const std::string& method, const diff::PolygonSoup& soup,
                            unsigned levels) override {
    return om_subdivide(method, soup, levels);
  }

  diff::RawJudgement judge(const diff::HalfEdgeView& raw) const override {
    PM m;
    std::vector<H> hs;
    std::vector<V> vs;
    std::string why;
    if (!build(m, raw, hs, vs, why)) return diff::RawJudgement{false, why, {}};
    return diff::RawJudgement{true, {}, verdicts_of(m)};
  }

 protected:
  std::pair<V, H> corner(Corner c) const {
    if (c.is_vertex()) return {ids_.verts.at(c.vertex().value), H()};
    const H in = ids_.darts.at(c.dart().rev().value);
    return {m_.to_vertex_handle(in), in};
  }

  bool workarounds_;
  struct ChurnRound {  // a split_join round's half-edges (native_round)
    H h1, h2;
  };
  std::vector<std::shared_ptr<ChurnRound>> churn_;
  std::size_t churn_dead_ = 0, churn_limit_ = 0;
  PM m_;
  diff::IdMaps<H, V> ids_;
};

}  // namespace

}  // namespace topofuzz::openmesh::detail
