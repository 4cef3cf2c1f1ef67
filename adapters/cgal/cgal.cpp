// The one translation unit that includes CGAL.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/version.h>

#include <iostream>
#include <sstream>
#include <stdexcept>

#include "cgal_adapter.hpp"
#include "cgal_io.hpp"
#include "topofuzz/diff/builders.hpp"
#include "topofuzz/diff/compare.hpp"
#include "topofuzz/diff/halfedge_ops.hpp"
#include "topofuzz/diff/id_maps.hpp"
#include "topofuzz/diff/native.hpp"

namespace topofuzz::cgal {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using SM = CGAL::Surface_mesh<Kernel::Point_3>;
using H = SM::Halfedge_index;
using V = SM::Vertex_index;
using F = SM::Face_index;

/// Surface_mesh's low-level calls in the shape diff::LowLevelHalfEdges wants. A vertex's
/// halfedge in CGAL is an incoming one.
struct LowLevel {
  using H = cgal::H;
  using V = cgal::V;
  using F = cgal::F;
  SM& m;
  H null_h() const { return SM::null_halfedge(); }
  F null_f() const { return SM::null_face(); }
  H next(H h) const { return m.next(h); }
  H prev(H h) const { return m.prev(h); }
  H twin(H h) const { return m.opposite(h); }
  V target(H h) const { return m.target(h); }
  F face(H h) const { return m.face(h); }
  void set_next(H h, H n) { m.set_next(h, n); }
  void set_face(H h, F f) { m.set_face(h, f); }
  void set_face_halfedge(F f, H h) { m.set_halfedge(f, h); }
  F new_face() { return m.add_face(); }
  void remove_face(F f) { m.remove_face(f); }
  H new_edge(V from, V to) {
    const H h = m.add_edge();
    m.set_target(h, to);
    m.set_target(m.opposite(h), from);
    return h;
  }
  void remove_edge(H h) { m.remove_edge(m.edge(h)); }
  void set_vertex_out(V v, H out) { m.set_halfedge(v, out == null_h() ? out : m.opposite(out)); }
  std::size_t halfedge_bound() const { return m.num_halfedges(); }
};
static_assert(diff::LowLevelHalfEdges<LowLevel>);

/// Runs `f` with std::cout and std::cerr captured; returns what they got.
template <class Fn>
std::string captured(Fn&& f) {
  std::ostringstream sink;
  auto* out = std::cout.rdbuf(sink.rdbuf());
  auto* err = std::cerr.rdbuf(sink.rdbuf());
  try {
    f();
  } catch (...) {
    std::cout.rdbuf(out);
    std::cerr.rdbuf(err);
    throw;
  }
  std::cout.rdbuf(out);
  std::cerr.rdbuf(err);
  // Keep what went wrong: drop the checkers' "… is valid." progress lines and "NOT VALID"
  // summaries.
  std::istringstream lines(sink.str());
  std::string s, line;
  while (std::getline(lines, line)) {
    if (line.empty() || line.find("is valid.") != std::string::npos ||
        line.find("NOT VALID") != std::string::npos)
      continue;
    s += (s.empty() ? "" : "\n") + line;
  }
  return s;
}

std::vector<diff::LibraryVerdict> verdicts_of(const SM& m) {
  std::vector<diff::LibraryVerdict> out;
  auto run = [&](const char* name, auto&& check) {
    bool ok = true;
    std::string msg = captured([&] { ok = check(); });
    out.push_back(diff::LibraryVerdict{name, ok, ok ? std::string() : msg});
  };
  run("Surface_mesh::is_valid", [&] { return m.is_valid(true); });
  run("CGAL::is_valid_halfedge_graph", [&] { return CGAL::is_valid_halfedge_graph(m, true); });
  run("CGAL::is_valid_face_graph", [&] { return CGAL::is_valid_face_graph(m, true); });
  run("CGAL::is_valid_polygon_mesh", [&] { return CGAL::is_valid_polygon_mesh(m, true); });
  return out;
}

/// Surface_mesh → neutral view (dense indices over the elements not removed).
/// `hi_out` and `vi_out`, when given, receive the dense index of each half-edge and vertex.
diff::HalfEdgeView view_of(const SM& m, std::vector<int>* hi_out = nullptr,
                           std::vector<int>* vi_out = nullptr) {
  diff::HalfEdgeView v;
  std::vector<int> hi(m.num_halfedges(), -1), vi(m.num_vertices(), -1), fi(m.num_faces(), -1);
  int n = 0;
  for (H h : m.halfedges()) hi[h.idx()] = n++;
  for (V x : m.vertices())
    vi[x.idx()] = static_cast<int>(v.vertex_out.size()), v.vertex_out.push_back(-1);
  for (F f : m.faces())
    fi[f.idx()] = static_cast<int>(v.face_halfedge.size()), v.face_halfedge.push_back(-1);
  auto h_of = [&](H h) { return h.is_valid() && h.idx() < hi.size() ? hi[h.idx()] : -1; };
  auto v_of = [&](V x) { return x.is_valid() && x.idx() < vi.size() ? vi[x.idx()] : -1; };
  auto f_of = [&](F f) { return f.is_valid() && f.idx() < fi.size() ? fi[f.idx()] : -1; };
  v.origin.resize(n);
  v.next.resize(n);
  v.twin.resize(n);
  v.face.resize(n);
  for (H h : m.halfedges()) {
    const int i = hi[h.idx()];
    v.origin[i] = v_of(m.source(h));
    v.next[i] = h_of(m.next(h));
    v.twin[i] = h_of(m.opposite(h));
    v.face[i] = m.is_border(h) ? diff::HalfEdgeView::kBorder : f_of(m.face(h));
  }
  for (V x : m.vertices()) {
    const H in = m.halfedge(x);
    v.vertex_out[vi[x.idx()]] = in.is_valid() ? h_of(m.opposite(in)) : -1;
  }
  for (F f : m.faces()) v.face_halfedge[fi[f.idx()]] = h_of(m.halfedge(f));
  v.reported_vertices = static_cast<long>(m.number_of_vertices());
  v.reported_edges = static_cast<long>(m.number_of_edges());
  v.reported_faces = static_cast<long>(m.number_of_faces());
  if (hi_out) *hi_out = std::move(hi);
  if (vi_out) *vi_out = std::move(vi);
  return v;
}

/// Makes `m` hold `raw` exactly (corrupt or not). Returns false with `why` when Surface_mesh
/// cannot represent it: its opposite is implicit (h ^ 1), so twin must pair half-edges.
bool build(SM& m, const diff::HalfEdgeView& raw, std::vector<H>& hs, std::vector<V>& vs,
           std::string& why) {
  m.clear();
  const int n = static_cast<int>(raw.next.size());
  for (int h = 0; h < n; ++h) {
    const int t = raw.twin[h];
    if (t < 0 || t >= n || t == h || raw.twin[t] != h) {
      why =
          "Surface_mesh pairs half-edges implicitly (opposite(h) = h ^ 1): twin must be an "
          "involution";
      return false;
    }
  }
  vs.clear();
  for (std::size_t i = 0; i < raw.vertex_out.size(); ++i) vs.push_back(m.add_vertex());
  std::vector<F> fs;
  for (std::size_t i = 0; i < raw.face_halfedge.size(); ++i) fs.push_back(m.add_face());
  hs.assign(n, SM::null_halfedge());
  for (int h = 0; h < n; ++h) {
    if (hs[h] != SM::null_halfedge()) continue;
    const H a = m.add_edge();
    hs[h] = a;
    hs[raw.twin[h]] = m.opposite(a);
  }
  auto vert = [&](int x) {
    return x >= 0 && x < static_cast<int>(vs.size()) ? vs[x] : SM::null_vertex();
  };
  auto half = [&](int x) { return x >= 0 && x < n ? hs[x] : SM::null_halfedge(); };
  for (int h = 0; h < n; ++h) {
    m.set_target(hs[h],
                 vert(raw.origin[raw.twin[h]]));  // CGAL stores heads; origin(h) = head(twin h)
    m.set_next(hs[h], half(raw.next[h]));
    const int f = raw.face[h];
    m.set_face(hs[h], f >= 0 && f < static_cast<int>(fs.size()) ? fs[f] : SM::null_face());
  }
  for (std::size_t i = 0; i < raw.vertex_out.size(); ++i) {
    const H out = half(raw.vertex_out[i]);
    m.set_halfedge(vs[i], out == SM::null_halfedge() ? out : m.opposite(out));
  }
  for (std::size_t i = 0; i < fs.size(); ++i) m.set_halfedge(fs[i], half(raw.face_halfedge[i]));
  return true;
}

/// What IdMaps::rebind asks of the library: the live half-edges and the links between them.
struct Live {
  const SM& m;
  std::vector<H> halfedges() const { return {m.halfedges().begin(), m.halfedges().end()}; }
  H next(H h) const { return m.next(h); }
  H twin(H h) const { return m.opposite(h); }
  V source(H h) const { return m.source(h); }
  bool live(H h) const { return h.is_valid() && h.idx() < m.num_halfedges() && !m.is_removed(h); }
  bool live(V v) const { return v.is_valid() && v.idx() < m.num_vertices() && !m.is_removed(v); }
};

class CgalAdapter final : public diff::Adapter {
 public:
  explicit CgalAdapter(bool workarounds) : workarounds_(workarounds) {}
  std::string name() const override { return "cgal"; }
  std::string version() const override { return cgal::version() + " Surface_mesh"; }
  diff::Capabilities capabilities() const override {
    diff::Capabilities c;  // everything, via low-level calls
    c.borders = true;      // null faces: load_with_holes()
    return c;
  }

  void clear() override {
    m_.clear();
    ids_.clear();
    garbage_draws_ = 0x9E3779B97F4A7C15ull;  // the same collection points for the same calls
  }
  void load(const RotationSystem& rs) override { load_with_holes(rs, HoleFlags{}); }

  diff::Applied create_vertex(VertexId v) override {
    const V x = m_.add_vertex();
    m_.set_halfedge(x, SM::null_halfedge());
    ids_.set_vertex(v, x);
    return diff::Applied::by("Surface_mesh::add_vertex");
  }
  diff::Applied delete_vertex(VertexId v) override {
    m_.remove_vertex(ids_.verts.at(v.value));
    ids_.set_vertex(v, SM::null_vertex());
    return collected(diff::Applied::by("Surface_mesh::remove_vertex"));
  }
  diff::Applied insert_edge(EdgeId e, Corner c1, Corner c2) override {
    const auto [v1, in1] = corner(c1);
    const auto [v2, in2] = corner(c2);
    H kp;
    std::string route;
    const bool split_ok = in1 != SM::null_halfedge() && in2 != SM::null_halfedge() && in1 != in2 &&
                          !m_.is_border(in1) && m_.face(in1) == m_.face(in2) &&
                          m_.next(in1) != in2 && m_.next(in2) != in1;
    if (split_ok) {
      kp = CGAL::Euler::split_face(in1, in2, m_);  // next(in1) is the new half-edge, from v1
      route = "CGAL::Euler::split_face";
    } else {
      LowLevel ll{m_};
      kp = diff::insert_edge_low_level(ll, v1, in1, v2, in2);
      route = "low-level insert (add_edge, set_next, set_face)";
    }
    ids_.set_edge(e, kp, m_.opposite(kp));
    return diff::Applied::by(route);
  }
  diff::Applied delete_edge(EdgeId e) override {
    const H kp = ids_.darts.at(2 * e.value);
    std::string route;
    const bool known_bug = workarounds_ && m_.source(kp) == m_.target(kp);  // join_face on a loop
    if (m_.face(kp) != m_.face(m_.opposite(kp)) && m_.degree(m_.source(kp)) >= 3 &&
        m_.degree(m_.target(kp)) >= 3 && !known_bug) {
      CGAL::Euler::join_face(kp, m_);  // removes face(opposite(kp))
      route = "CGAL::Euler::join_face";
    } else {
      LowLevel ll{m_};
      diff::delete_edge_low_level(ll, kp);
      route = "low-level delete (set_next, set_face, remove_edge)";
    }
    ids_.drop_edge(e);
    return collected(diff::Applied::by(route));
  }

  // ---- CGAL's own operators (CGAL/boost/graph/Euler_operations.h of the installed CGAL) ---
  std::vector<diff::NativeOperator> native_operators() const override {
    return {{CompositeKind::split_face, "CGAL::Euler::split_face"},
            {CompositeKind::join_face, "CGAL::Euler::join_face"},
            {CompositeKind::split_edge, "CGAL::Euler::split_edge"},
            {CompositeKind::collapse_edge, "CGAL::Euler::join_vertex"},
            {CompositeKind::contract_edge, "CGAL::Euler::collapse_edge"},
            {CompositeKind::split_vertex, "CGAL::Euler::split_vertex"},
            {CompositeKind::join_loop, "CGAL::Euler::join_loop"},
            {CompositeKind::split_loop, "CGAL::Euler::split_loop"},
            {CompositeKind::flip_edge, "CGAL::Euler::flip_edge"},
            {CompositeKind::add_center_vertex, "CGAL::Euler::add_center_vertex"},
            {CompositeKind::remove_center_vertex, "CGAL::Euler::remove_center_vertex"},
            {CompositeKind::make_hole, "CGAL::Euler::make_hole"},
            {CompositeKind::fill_hole, "CGAL::Euler::fill_hole"},
            {CompositeKind::remove_face, "CGAL::Euler::remove_face"},
            {CompositeKind::add_face_to_border, "CGAL::Euler::add_face_to_border"},
            {CompositeKind::add_vertex_and_face_to_border,
             "CGAL::Euler::add_vertex_and_face_to_border"}};
  }
  void load_with_holes(const RotationSystem& rs, const HoleFlags& holes) override {
    const diff::HalfEdgeView v = diff::reference_view(rs, holes);  // holes: null faces
    std::vector<H> hs;
    std::vector<V> vs;
    std::string why;
    if (!build(m_, v, hs, vs, why)) throw std::logic_error(why);
    // Surface_mesh::halfedge(v): "If v is a border vertex this will be a border halfedge."
    m_.set_vertex_halfedge_to_border_halfedge();
    ids_.adopt(v, hs, vs);
  }
  std::string native_precondition(const diff::Surface& before, const CompositeOp& op,
                                  const diff::Surface& after) const override {
    // The function's documented preconditions first, then the kind of mesh the result is.
    if (std::string why = function_precondition(before, op); !why.empty()) return why;
    // The HalfedgeGraph concept: "A HalfedgeGraph is undirected and does not allow parallel
    // edges"; is_valid_polygon_mesh asks every face to have at least three sides. The Euler
    // operations are written for "an oriented 2-manifold with or without boundaries" (flip_edge,
    // collapse_edge): no dangling edge, no vertex on two border loops.
    if (const std::string p = diff::polygon_mesh_problem(after.rs, after.holes); !p.empty())
      return "HalfedgeGraph \"does not allow parallel edges\", polygon faces have three sides or "
             "more, an oriented manifold with or without boundary: the result would have " + p;
    return "";
  }
  /// The function's own documented preconditions on `before` ("" when they hold).
  std::string function_precondition(const diff::Surface& before, const CompositeOp& op) const {
    const RotationSystem& rs = before.rs;
    const Dart d = op.args[0].as_dart();
    // the functions that speak of "the faces incident to h": a border half-edge has none
    auto on_border = [&](std::initializer_list<Dart> ds) {
      for (Dart x : ds)
        if (before.hole(x)) return true;
      return false;
    };
    switch (op.kind) {
      case CompositeKind::split_face: {
        // "\pre h1 and h2 are incident to the same face", "\pre next(h1,g) != h2 and
        // next(h2,g) != h1 (no loop)", h1, h2 the half-edges entering the two corners.
        const Dart in1 = op.args[0].as_corner().dart().rev(), in2 = op.args[1].as_corner().dart().rev();
        if (on_border({in1}))
          return "split_face: \"\\pre h1 and h2 are incident to the same face\" (a border loop is no face)";
        if (in1 == in2 || rs.phi(in1) == in2 || rs.phi(in2) == in1)
          return "split_face: \"\\pre h1 != h2\" and \"next(h1,g) != h2 and next(h2,g) != h1 (no loop)\"";
        return "";
      }
      case CompositeKind::join_face: {
        const EdgeId e = op.args[0].as_edge();
        if (on_border({Dart::plus(e), Dart::minus(e)}))
          return "join_face: \"joins the two faces incident to h and opposite(h,g)\" (a border half-edge has none)";
        if (rs.valence(rs.origin(Dart::plus(e))) < 3 || rs.valence(rs.origin(Dart::minus(e))) < 3)
          return "join_face: \"\\pre out_degree(source(h,g)), g)) >= 3\" and \"out_degree(target(h,g)) >= 3\"";
        return "";
      }
      case CompositeKind::collapse_edge:
        if (on_border({d, d.rev()}) || diff::face_degree(rs, d) < 4 || diff::face_degree(rs, d.rev()) < 4)
          return "join_vertex: \"\\pre The size of the faces incident to h and opposite(h,g) is at least 4.\" (a border half-edge has none)";
        return "";
      case CompositeKind::contract_edge: {
        // "\pre g must be a triangulated graph", "\pre does_satisfy_link_condition(e,g) == true";
        // border half-edges are handled ("If h is not a border halfedge, ...").
        for (Index x = 0; x < rs.dart_id_bound(); ++x)
          if (rs.has_dart(Dart{x}) && !before.hole(Dart{x}) && diff::face_degree(rs, Dart{x}) != 3)
            return "collapse_edge: \"\\pre g must be a triangulated graph\"";
        if (!CGAL::Euler::does_satisfy_link_condition(m_.edge(ids_.darts.at(d.value)), m_))
          return "collapse_edge: \"\\pre does_satisfy_link_condition(e,g) == true\"";
        return "";
      }
      case CompositeKind::flip_edge: {
        const EdgeId e = op.args[0].as_edge();
        if (on_border({Dart::plus(e), Dart::minus(e)}) || diff::face_degree(rs, Dart::plus(e)) != 3 ||
            diff::face_degree(rs, Dart::minus(e)) != 3)
          return "flip_edge: \"\\pre Both faces incident to h are triangles.\"";
        return "";
      }
      case CompositeKind::remove_center_vertex: {
        // "\pre None of the incident faces of target(h,g) is a hole. There are at least two
        // distinct faces incident to the faces that are incident to target(h,g)."
        bool hole = false;
        rs.for_each_dart_at(op.args[0].as_vertex(), [&](Dart x) { hole = hole || before.hole(x); });
        if (hole) return "remove_center_vertex: \"\\pre None of the incident faces of target(h,g) is a hole.\"";
        if (diff::faces_beyond_star(rs, op.args[0].as_vertex()) < 2)
          return "remove_center_vertex: \"\\pre ... There are at least two distinct faces incident to "
                 "the faces that are incident to target(h,g).\"";
        return "";
      }
      case CompositeKind::add_center_vertex:
        if (on_border({d})) return "add_center_vertex: \"\\pre h is not a border halfedge.\"";
        return "";
      case CompositeKind::split_edge:  // no precondition documented; border edges are fine
        return "";
      case CompositeKind::split_vertex:
        // "\pre target(h1, g) == target(h2, g)", "\pre h1 != h2, that is no antennas": the
        // reference's own; border halfedges are not excluded.
        return "";
      case CompositeKind::join_loop:
        // "\pre The faces incident to h and g are different and have equal number of edges."
        // (and CGAL_precondition(is_border(h1,g) || face(h1, g) != face(h2, g))): the
        // reference's own, which also asks the two loops to share no vertex. A border beside
        // h2's loop is allowed by the documentation but crashes: finding
        // cgal-native-crash-26bfac80, avoided with workarounds
        if (workarounds_) {
          bool border = false;
          rs.for_each_dart_of_face(op.args[1].as_dart(), [&](Dart x) { border = border || before.hole(x.rev()); });
          if (border) return "join_loop with a border beside h2's loop: a known CGAL bug, avoided (workarounds)";
        }
        return "";
      case CompositeKind::split_loop:
        // "\pre h1, h2, and h3 denote distinct, consecutive halfedges of the graph and form a
        // cycle", "\pre The six faces incident to h1, h2, and h3 are all distinct.": the
        // reference's own, but a border half-edge has no face (null faces are not distinct)
        for (const Operand& x : op.args)
          if (on_border({x.as_dart(), x.as_dart().rev()}))
            return "split_loop: \"\\pre The six faces incident to h1, h2, and h3 are all distinct.\" (a border half-edge has none)";
        return "";
      case CompositeKind::make_hole: {
        bool border = false;
        rs.for_each_dart_of_face(d, [&](Dart x) { border = border || before.hole(x.rev()); });
        if (border) return "make_hole: \"\\pre None of the incident edges of the face is a border edge.\"";
        return "";
      }
      case CompositeKind::fill_hole:    // "\pre h must be a border halfedge": the reference's own
      case CompositeKind::remove_face:  // "\pre h is not a border halfedge": the reference's own
        return "";
      case CompositeKind::add_face_to_border:
        // "\pre h1 and h2 are border halfedges, h1 != h2, next(h1,g) != h2, h1 and h2 are on the
        // same border": all but next(h1) != h2 are the reference's own
        if (rs.phi(d) == op.args[1].as_dart())
          return "add_face_to_border: \"\\pre next(h1,g) != h2\"";
        return "";
      case CompositeKind::add_vertex_and_face_to_border:
        // "\pre h1 and h2 are border halfedges, h1 != h2, h1 and h2 are on the same border"
        return "";
      default: return "not a native operator of this adapter";
    }
  }
  diff::Applied apply_native(const CompositeOp& op, const diff::Surface& before,
                             const diff::Surface& after) override {
    auto h = [&](Dart d) { return ids_.darts.at(d.value); };
    std::string route;
    switch (op.kind) {
      case CompositeKind::split_face:  // the new edge runs from target(h1) to target(h2)
        CGAL::Euler::split_face(h(op.args[0].as_corner().dart().rev()),
                                h(op.args[1].as_corner().dart().rev()), m_);
        route = "CGAL::Euler::split_face";
        break;
      case CompositeKind::join_face:
        CGAL::Euler::join_face(h(Dart::plus(op.args[0].as_edge())), m_);
        route = "CGAL::Euler::join_face";
        break;
      case CompositeKind::split_edge:
        CGAL::Euler::split_edge(h(Dart::plus(op.args[0].as_edge())), m_);
        route = "CGAL::Euler::split_edge";
        break;
      case CompositeKind::collapse_edge:  // "removes source(h,g)": h enters origin(d)
        CGAL::Euler::join_vertex(h(op.args[0].as_dart().rev()), m_);
        route = "CGAL::Euler::join_vertex";
        break;
      case CompositeKind::contract_edge:  // which end survives is CGAL's choice (rebind)
        CGAL::Euler::collapse_edge(m_.edge(h(op.args[0].as_dart())), m_);
        route = "CGAL::Euler::collapse_edge";
        break;
      case CompositeKind::flip_edge:
        CGAL::Euler::flip_edge(h(Dart::plus(op.args[0].as_edge())), m_);
        route = "CGAL::Euler::flip_edge";
        break;
      case CompositeKind::split_vertex:  // the halfedges after h1 up to h2 go to the new vertex
        CGAL::Euler::split_vertex(h(op.args[0].as_dart()), h(op.args[1].as_dart()), m_);
        route = "CGAL::Euler::split_vertex";
        break;
      case CompositeKind::join_loop:  // "The vertices in the cycle of h2 get removed."
        CGAL::Euler::join_loop(h(op.args[0].as_dart()), h(op.args[1].as_dart()), m_);
        route = "CGAL::Euler::join_loop";
        break;
      case CompositeKind::split_loop:  // h1, h2, h3 on the first new face, the copies on the second
      {
        const H h1 = h(op.args[0].as_dart()), h2 = h(op.args[1].as_dart()), h3 = h(op.args[2].as_dart());
        CGAL::Euler::split_loop(h1, h2, h3, m_);
        route = "CGAL::Euler::split_loop";
        // split_loop moves halfedges to the copies but never resets halfedge(v) of the old
        // vertices, which may name one that ends at a copy now: finding
        // cgal-native-disagreement-3917ef70, repaired here with workarounds (a border
        // halfedge into v first, as Surface_mesh keeps them)
        if (workarounds_)
          for (H x : {h1, h2, h3}) {
            const V v = m_.target(x);
            if (m_.target(m_.halfedge(v)) == v) continue;
            H pick = x;
            for (H y : CGAL::halfedges_around_target(x, m_))
              if (m_.is_border(y)) pick = y;
            m_.set_halfedge(v, pick);
          }
        break;
      }
      case CompositeKind::add_center_vertex:
        CGAL::Euler::add_center_vertex(h(op.args[0].as_dart()), m_);
        route = "CGAL::Euler::add_center_vertex";
        break;
      case CompositeKind::remove_center_vertex:  // removes target(h, g)
        CGAL::Euler::remove_center_vertex(h(before.rs.first_dart(op.args[0].as_vertex()).rev()), m_);
        route = "CGAL::Euler::remove_center_vertex";
        break;
      case CompositeKind::make_hole:
        CGAL::Euler::make_hole(h(op.args[0].as_dart()), m_);
        route = "CGAL::Euler::make_hole";
        break;
      case CompositeKind::fill_hole:
        CGAL::Euler::fill_hole(h(op.args[0].as_dart()), m_);
        route = "CGAL::Euler::fill_hole";
        break;
      case CompositeKind::remove_face:
        CGAL::Euler::remove_face(h(op.args[0].as_dart()), m_);
        route = "CGAL::Euler::remove_face";
        break;
      case CompositeKind::add_face_to_border:  // joins target(h2) to target(h1); the face on h2
        CGAL::Euler::add_face_to_border(h(op.args[0].as_dart()), h(op.args[1].as_dart()), m_);
        route = "CGAL::Euler::add_face_to_border";
        break;
      case CompositeKind::add_vertex_and_face_to_border:
        CGAL::Euler::add_vertex_and_face_to_border(h(op.args[0].as_dart()), h(op.args[1].as_dart()), m_);
        route = "CGAL::Euler::add_vertex_and_face_to_border";
        break;
      default: return diff::Applied::outside("not a native operator of this adapter");
    }
    ids_.rebind(before.rs, after.rs, Live{m_});
    return collected(diff::Applied::by(route));
  }

  diff::HalfEdgeView view() const override {
    std::vector<int> hi, vi;
    diff::HalfEdgeView v = view_of(m_, &hi, &vi);
    ids_.fill(v, hi, vi);
    return v;
  }
  std::vector<diff::LibraryVerdict> verdicts() const override { return verdicts_of(m_); }
  std::optional<diff::LibraryVerdict> verdict(const std::string& check) const override {
    if (check == "CGAL::is_valid_polygon_mesh")
      return diff::LibraryVerdict{check, CGAL::is_valid_polygon_mesh(m_, false), {}};
    if (check == "Surface_mesh::is_valid")
      return diff::LibraryVerdict{check, m_.is_valid(false), {}};
    return diff::Adapter::verdict(check);
  }
  // ---- builders and readers ----------------------------------------------------------
  std::vector<diff::SoupBuilder> soup_builders() const override {
    return {{"Surface_mesh::add_face", false},
            {"CGAL::Euler::add_face", false},
            {"CGAL::IO::read_polygon_mesh (OFF)", true}};
  }
  std::string soup_precondition(const std::string& builder, const diff::PolygonSoup& soup,
                                const std::string& strict_problem) const override {
    // Both builders take vertices of the mesh; Euler::add_face: "@pre vr contains at least 3
    // vertices" (Surface_mesh::add_face states none and is read the same way); a face of a
    // polygon mesh is a simple polygon (no vertex twice, as for the native operators).
    if (const std::string p = diff::soup_polygon_problem(soup); !p.empty())
      return "a polygon mesh of simple faces of three vertices or more (Euler::add_face: \"@pre "
             "vr contains at least 3 vertices\"): " + p;
    if (builder.find("read_polygon_mesh") != std::string::npos && !strict_problem.empty())
      // CGAL::IO::read_polygon_mesh (BGL, without Polygon_mesh_processing's repair): "The data
      // is expected to represent a 2-manifold (possibly with borders)."
      return "read_polygon_mesh: \"The data is expected to represent a 2-manifold (possibly "
             "with borders).\" (" + strict_problem + ")";
    return "";
  }
  diff::SoupBuild build_soup(const std::string& builder, const diff::PolygonSoup& soup) override {
    diff::SoupBuild b;
    SM m;
    if (builder == "CGAL::IO::read_polygon_mesh (OFF)") {
      // BGL's reader, without the repair of Polygon_mesh_processing's read_polygon_mesh
      captured([&] { b.read = CGAL::IO::read_polygon_mesh(soup.off_path, m); });
    } else {
      std::vector<V> vs;
      for (const auto& p : soup.positions) vs.push_back(m.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
      for (const auto& f : soup.faces) {
        std::vector<V> face;
        for (long long i : f) face.push_back(vs.at(static_cast<std::size_t>(i)));
        const F made = builder == "CGAL::Euler::add_face" ? CGAL::Euler::add_face(face, m)
                                                          : m.add_face(face);
        b.added.push_back(made != SM::null_face());
      }
    }
    b.mesh = view_of(m);
    b.verdicts = verdicts_of(m);
    return b;
  }

  diff::RawJudgement judge(const diff::HalfEdgeView& raw) const override {
    SM m;
    std::vector<H> hs;
    std::vector<V> vs;
    std::string why;
    if (!build(m, raw, hs, vs, why)) return diff::RawJudgement{false, why, {}};
    return diff::RawJudgement{true, {}, verdicts_of(m)};
  }

 private:
  /// The vertex of a corner and the incoming half-edge after which it lies (null for the
  /// corner of an isolated vertex). The corner after dart d follows H(rev d) on its face.
  std::pair<V, H> corner(Corner c) const {
    if (c.is_vertex()) return {ids_.verts.at(c.vertex().value), SM::null_halfedge()};
    const H in = ids_.darts.at(c.dart().rev().value);
    return {m_.target(in), in};
  }

  /// After an operator that left removed elements, about one time in four:
  /// Surface_mesh::collect_garbage(), which "really removes vertices, halfedges, edges, and
  /// faces which are marked removed" and renumbers the rest ("By garbage collecting elements
  /// get new indices. In case you store indices in an auxiliary data structure or in a
  /// property these indices are potentially no longer refering to the right elements."). So
  /// the id maps go through the collection as property values that are topofuzz ids, not
  /// indices: collect_garbage moves every property with its element. The comparison after the
  /// step then checks that the library's renumbering kept every element and link.
  diff::Applied collected(diff::Applied applied) {
    if (!m_.has_garbage()) return applied;
    garbage_draws_ ^= garbage_draws_ << 13;
    garbage_draws_ ^= garbage_draws_ >> 7;
    garbage_draws_ ^= garbage_draws_ << 17;
    if (garbage_draws_ % 4 != 0) return applied;
    auto dart_of = m_.add_property_map<H, Index>("h:topofuzz_dart", kNoIndex).first;
    auto vertex_of = m_.add_property_map<V, Index>("v:topofuzz_vertex", kNoIndex).first;
    for (std::size_t d = 0; d < ids_.darts.size(); ++d)
      if (ids_.darts[d] != SM::null_halfedge()) dart_of[ids_.darts[d]] = static_cast<Index>(d);
    for (std::size_t x = 0; x < ids_.verts.size(); ++x)
      if (ids_.verts[x] != SM::null_vertex()) vertex_of[ids_.verts[x]] = static_cast<Index>(x);
    m_.collect_garbage();
    // An id whose element the collection dropped stays unmapped, which compare() reports.
    std::fill(ids_.darts.begin(), ids_.darts.end(), SM::null_halfedge());
    std::fill(ids_.verts.begin(), ids_.verts.end(), SM::null_vertex());
    for (H h : m_.halfedges())
      if (const Index d = dart_of[h]; d != kNoIndex) ids_.darts.at(d) = h;
    for (V x : m_.vertices())
      if (const Index i = vertex_of[x]; i != kNoIndex) ids_.verts.at(i) = x;
    m_.remove_property_map(dart_of);
    m_.remove_property_map(vertex_of);
    applied.then = "Surface_mesh::collect_garbage";
    return applied;
  }

  bool workarounds_;
  SM m_;
  diff::IdMaps<H, V> ids_;
  std::uint64_t garbage_draws_ = 0x9E3779B97F4A7C15ull;
};

}  // namespace

ImportCounts read_surface_mesh(const std::string& path) {
  SM mesh;
  ImportCounts c;
  c.ok = CGAL::IO::read_polygon_mesh(path, mesh);
  c.vertices = mesh.number_of_vertices();
  c.edges = mesh.number_of_edges();
  c.faces = mesh.number_of_faces();
  return c;
}

std::string version() { return std::string("CGAL ") + CGAL_STR(CGAL_VERSION); }

std::unique_ptr<diff::Adapter> make_adapter(bool workarounds) {
  return std::make_unique<CgalAdapter>(workarounds);
}

diff::HalfEdgeView read_view(const std::string& path) {
  SM mesh;
  if (!CGAL::IO::read_polygon_mesh(path, mesh))
    throw std::runtime_error(path + ": CGAL::IO::read_polygon_mesh failed");
  return view_of(mesh);
}

}  // namespace topofuzz::cgal
