// The one translation unit that includes CGAL.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/version.h>

#include <chrono>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "bgl_builders.hpp"
#include "captured_output.hpp"
#include "cgal_adapter.hpp"
#include "cgal_io.hpp"
#include "euler_calls.hpp"
#include "euler_preconditions.hpp"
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

/// The soup's vertices in order, then its faces one by one (Surface_mesh::add_face, or with
/// `euler` CGAL::Euler::add_face): per face, whether it was made.
std::vector<bool> add_soup(SM& m, const diff::PolygonSoup& soup, bool euler) {
  std::vector<V> vs;
  for (const auto& p : soup.positions) vs.push_back(m.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  std::vector<bool> added;
  for (const auto& f : soup.faces) {
    std::vector<V> face;
    for (long long i : f) face.push_back(vs.at(static_cast<std::size_t>(i)));
    const F made = euler ? CGAL::Euler::add_face(face, m) : m.add_face(face);
    added.push_back(made != SM::null_face());
  }
  return added;
}

class CgalAdapter final : public diff::Adapter {
 public:
  CgalAdapter(bool workarounds, bool collect_at_random)
      : workarounds_(workarounds), collect_at_random_(collect_at_random) {}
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
    return euler_native_operators();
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
    if (const std::string p = surface_problem(after.rs, after.holes); !p.empty())
      return "the result would be outside: " + p;
    return "";
  }
  std::string surface_problem(const RotationSystem& rs, const HoleFlags& holes) const override {
    if (const std::string p = diff::polygon_mesh_problem(rs, holes); !p.empty())
      return "HalfedgeGraph \"does not allow parallel edges\", polygon faces have three sides or "
             "more, an oriented manifold with or without boundary; it has " + p;
    return "";
  }
  /// The function's own documented preconditions on `before` ("" when they hold).
  std::string function_precondition(const diff::Surface& before, const CompositeOp& op) const {
    return euler_precondition(before, op, workarounds_, [&](Dart d) {
      return CGAL::Euler::does_satisfy_link_condition(m_.edge(ids_.darts.at(d.value)), m_);
    });
  }
  diff::Applied apply_native(const CompositeOp& op, const diff::Surface& before,
                             const diff::Surface& after) override {
    auto h = [&](Dart d) { return ids_.darts.at(d.value); };
    const std::string route = apply_euler(op, before, m_, h, workarounds_);
    if (route.empty()) return diff::Applied::outside("not a native operator of this adapter");
    ids_.rebind(before.rs, after.rs, Live{m_});
    return collected(diff::Applied::by(route));
  }

  std::function<void()> native_round(const std::string& workload, Dart a, Dart b) override {
    return euler_round(workload, m_, ids_.darts.at(a.value),
                       b.valid() ? ids_.darts.at(b.value) : SM::null_halfedge());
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
    if (std::string why = bgl_face_precondition(soup); !why.empty()) return why;
    return bgl_reader_precondition(builder, strict_problem);
  }
  diff::SoupBuild build_soup(const std::string& builder, const diff::PolygonSoup& soup) override {
    diff::SoupBuild b;
    SM m;
    if (builder == "CGAL::IO::read_polygon_mesh (OFF)") {
      // BGL's reader, without the repair of Polygon_mesh_processing's read_polygon_mesh
      captured([&] { b.read = CGAL::IO::read_polygon_mesh(soup.off_path, m); });
    } else {
      b.added = add_soup(m, soup, builder == "CGAL::Euler::add_face");
    }
    b.mesh = view_of(m);
    b.verdicts = verdicts_of(m);
    return b;
  }

  // Subdivision_method_3 (CGAL 5.5): the four methods, on a Surface_mesh built face by face.
  std::vector<diff::SubdivisionMethod> subdivision_methods() const override {
    return {{"CGAL::Subdivision_method_3::CatmullClark_subdivision", "catmull_clark"},
            {"CGAL::Subdivision_method_3::DooSabin_subdivision", "doo_sabin"},
            {"CGAL::Subdivision_method_3::Loop_subdivision", "loop"},
            {"CGAL::Subdivision_method_3::Sqrt3_subdivision", "sqrt3"}};
  }
  std::string subdivision_precondition(const std::string& method,
                                       const diff::PolygonSoup& soup) const override {
    // The reference manual of CGAL 5.5 writes "\pre `pmesh` must be a triangle mesh." under
    // CatmullClark_subdivision and Sqrt3_subdivision, none under Loop_subdivision and
    // DooSabin_subdivision; the namespace's documentation names Loop's refinement host "the
    // primal triangle quadrisection (PTQ)". The comparison takes those words as the domains
    // (the user manual has Catmull-Clark work on "arbitrary polygonal meshes": docs/schemes.md).
    if (method.find("DooSabin") != std::string::npos) return "";
    for (std::size_t i = 0; i < soup.faces.size(); ++i)
      if (soup.faces[i].size() != 3)
        return "face " + std::to_string(i) + " has " + std::to_string(soup.faces[i].size()) +
               " sides; " +
               (method.find("Loop") != std::string::npos
                    ? std::string("Subdivision_method_3's documentation: Loop's refinement host is "
                                  "\"the primal triangle quadrisection (PTQ)\"")
                    : std::string(
                          "the reference manual: \"\\pre `pmesh` must be a triangle mesh.\""));
    return "";
  }
  diff::SoupBuild subdivide(const std::string& method, const diff::PolygonSoup& soup,
                            unsigned levels) override {
    diff::SoupBuild b;
    SM m;
    b.added = add_soup(m, soup, false);
    if (std::find(b.added.begin(), b.added.end(), false) != b.added.end()) return b;  // not built
    namespace S = CGAL::Subdivision_method_3;
    const auto np = CGAL::parameters::number_of_iterations(levels);
    const auto start = std::chrono::steady_clock::now();
    if (method == "CGAL::Subdivision_method_3::CatmullClark_subdivision")
      S::CatmullClark_subdivision(m, np);
    else if (method == "CGAL::Subdivision_method_3::DooSabin_subdivision")
      S::DooSabin_subdivision(m, np);
    else if (method == "CGAL::Subdivision_method_3::Loop_subdivision")
      S::Loop_subdivision(m, np);
    else if (method == "CGAL::Subdivision_method_3::Sqrt3_subdivision")
      S::Sqrt3_subdivision(m, np);
    else
      throw std::invalid_argument("CGAL has no subdivision method " + method);
    b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    m.collect_garbage();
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
    if (!collect_at_random_ || !m_.has_garbage()) return applied;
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
  bool collect_at_random_;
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

std::unique_ptr<diff::Adapter> make_adapter(bool workarounds, bool collect_at_random) {
  return std::make_unique<CgalAdapter>(workarounds, collect_at_random);
}

diff::HalfEdgeView read_view(const std::string& path) {
  SM mesh;
  if (!CGAL::IO::read_polygon_mesh(path, mesh))
    throw std::runtime_error(path + ": CGAL::IO::read_polygon_mesh failed");
  return view_of(mesh);
}

}  // namespace topofuzz::cgal
