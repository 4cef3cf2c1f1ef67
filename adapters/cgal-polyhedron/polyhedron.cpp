// The one translation unit that includes CGAL's Polyhedron_3: two adapters on the same
// structure (CGAL 5.5, HalfedgeDS_default: a list of nodes, handles that are node pointers).
//
// - "cgal-polyhedron": Polyhedron_3's own Euler operators (CGAL/Polyhedron_3.h, which call
//   HalfedgeDS_decorator and HalfedgeDS_items_decorator): split_facet, join_facet,
//   split_vertex, join_vertex, split_edge, flip_edge, create_center_vertex,
//   erase_center_vertex, split_loop, join_loop, make_hole, fill_hole, erase_facet,
//   add_facet_to_border and add_vertex_and_facet_to_border. Verdict: Polyhedron_3::is_valid.
// - "cgal-polyhedron-euler": the CGAL::Euler functions on Polyhedron_3 as a FaceGraph
//   (graph_traits_Polyhedron_3.h), the same calls as the Surface_mesh adapter
//   (adapters/cgal/euler_calls.hpp). Verdicts: Polyhedron_3::is_valid and the three BGL checkers.
//
// The library calls go through two functions that are never inlined (namespace calls): a crash
// inside CGAL is named by them in a finding's signature.
//
// Both drive native operators only (`topofuzz native`): Polyhedron_3 cannot hold an isolated
// vertex (Polyhedron_3::is_valid: "halfedge pointer in vertex corrupted" for a vertex without
// a halfedge), which CREATEVERTEX makes, so the minimal operators are declined.
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_incremental_builder_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/version.h>
#include <fmt/format.h>

#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "bgl_builders.hpp"
#include "captured_output.hpp"
#include "euler_calls.hpp"
#include "euler_preconditions.hpp"
#include "polyhedron_adapter.hpp"
#include "topofuzz/diff/builders.hpp"
#include "topofuzz/diff/compare.hpp"
#include "topofuzz/diff/id_maps.hpp"
#include "topofuzz/diff/native.hpp"

namespace topofuzz::cgal_polyhedron {

using Kernel = CGAL::Simple_cartesian<double>;
using Poly = CGAL::Polyhedron_3<Kernel>;
using HH = Poly::Halfedge_handle;
using VH = Poly::Vertex_handle;
using FH = Poly::Facet_handle;
using HP = Poly::Halfedge*;  // what the id maps hold: a node's address names it
using VP = Poly::Vertex*;
using HBase = Poly::Halfedge::Base;
using Items = CGAL::HalfedgeDS_items_decorator<Poly::HalfedgeDS>;

// The library calls, outside the anonymous namespace and never inlined: a crash inside CGAL's
// code (inlined into these) is named by them in a finding's signature, which the engine takes
// from the dynamic symbol table (fuzz/src/crash_names.cpp), so it stays the same from build to
// build: calls::join_loop for Polyhedron_3::join_loop, and so on. polyhedron_operator and
// euler_operator apply `op` to `p` (darts[d]: the node that plays dart d) and return the
// function's name, "" when `op` is not one of their operators.
namespace calls {
[[gnu::noinline]] void add_facet_to_border(Poly& p, HH h, HH g) { p.add_facet_to_border(h, g); }
[[gnu::noinline]] void add_vertex_and_facet_to_border(Poly& p, HH h, HH g) {
  p.add_vertex_and_facet_to_border(h, g);
}
[[gnu::noinline]] void create_center_vertex(Poly& p, HH h) { p.create_center_vertex(h); }
[[gnu::noinline]] void erase_center_vertex(Poly& p, HH h) { p.erase_center_vertex(h); }
[[gnu::noinline]] void erase_facet(Poly& p, HH h) { p.erase_facet(h); }
[[gnu::noinline]] void fill_hole(Poly& p, HH h) { p.fill_hole(h); }
[[gnu::noinline]] void flip_edge(Poly& p, HH h) { p.flip_edge(h); }
[[gnu::noinline]] void join_facet(Poly& p, HH h) { p.join_facet(h); }
[[gnu::noinline]] void join_loop(Poly& p, HH h, HH g) { p.join_loop(h, g); }
[[gnu::noinline]] void join_vertex(Poly& p, HH h) { p.join_vertex(h); }
[[gnu::noinline]] void make_hole(Poly& p, HH h) { p.make_hole(h); }
[[gnu::noinline]] void split_edge(Poly& p, HH h) { p.split_edge(h); }
[[gnu::noinline]] void split_facet(Poly& p, HH h, HH g) { p.split_facet(h, g); }
[[gnu::noinline]] void split_loop(Poly& p, HH h, HH i, HH j) { p.split_loop(h, i, j); }
[[gnu::noinline]] void split_vertex(Poly& p, HH h, HH g) { p.split_vertex(h, g); }
[[gnu::noinline]] std::string polyhedron_operator(Poly& p, const CompositeOp& op,
                                                  const diff::Surface& before,
                                                  const std::vector<HP>& darts, bool workarounds);
[[gnu::noinline]] std::string euler_operator(Poly& p, const CompositeOp& op,
                                             const diff::Surface& before,
                                             const std::vector<HP>& darts, bool workarounds);
}  // namespace calls

namespace {

template <class Handle>
const void* address(Handle h) {
  return h == Handle() ? nullptr : static_cast<const void*>(&*h);
}
HP ptr(HH h) { return h == HH() ? nullptr : &*h; }
VP ptr(VH v) { return v == VH() ? nullptr : &*v; }

/// Dense numbers of the live nodes, by address (a dangling pointer finds none).
struct Numbering {
  std::unordered_map<const void*, int> halfedge, vertex, facet;
  static int of(const std::unordered_map<const void*, int>& m, const void* p) {
    const auto it = m.find(p);
    return p == nullptr || it == m.end() ? diff::HalfEdgeView::kNone : it->second;
  }
};

/// Polyhedron_3 → neutral view (every pointer resolved by address, never followed past a node
/// that is not live).
diff::HalfEdgeView view_of(const Poly& p, Numbering& n) {
  diff::HalfEdgeView v;
  for (auto h = p.halfedges_begin(); h != p.halfedges_end(); ++h)
    n.halfedge.emplace(address(h), static_cast<int>(n.halfedge.size()));
  for (auto x = p.vertices_begin(); x != p.vertices_end(); ++x)
    n.vertex.emplace(address(x), static_cast<int>(n.vertex.size()));
  for (auto f = p.facets_begin(); f != p.facets_end(); ++f)
    n.facet.emplace(address(f), static_cast<int>(n.facet.size()));
  const std::size_t hs = n.halfedge.size();
  v.origin.resize(hs);
  v.next.resize(hs);
  v.twin.resize(hs);
  v.face.resize(hs);
  int i = 0;
  for (auto h = p.halfedges_begin(); h != p.halfedges_end(); ++h, ++i) {
    // opposite() is the other half of the same node pair (edges_push_back), always live
    v.origin[i] = Numbering::of(n.vertex, address(h->opposite()->vertex()));
    v.next[i] = Numbering::of(n.halfedge, address(h->next()));
    v.twin[i] = Numbering::of(n.halfedge, address(h->opposite()));
    if (h->is_border()) {
      v.face[i] = diff::HalfEdgeView::kBorder;
    } else {
      const int f = Numbering::of(n.facet, address(h->facet()));
      v.face[i] = f == diff::HalfEdgeView::kNone ? diff::HalfEdgeView::kDeadFace : f;
    }
  }
  for (auto x = p.vertices_begin(); x != p.vertices_end(); ++x) {
    // halfedge(v) enters v; the view wants one that leaves it
    const int in = Numbering::of(n.halfedge, address(x->halfedge()));
    v.vertex_out.push_back(in == diff::HalfEdgeView::kNone ? in : v.twin[in]);
  }
  for (auto f = p.facets_begin(); f != p.facets_end(); ++f)
    v.face_halfedge.push_back(Numbering::of(n.halfedge, address(f->halfedge())));
  v.reported_vertices = static_cast<long>(p.size_of_vertices());
  v.reported_edges = static_cast<long>(p.size_of_halfedges() / 2);
  v.reported_faces = static_cast<long>(p.size_of_facets());
  return v;
}

/// Makes `p` hold `v` (a reference view: a valid surface, holes as border half-edges);
/// hs[i] and vs[i] receive the nodes of half-edge i and vertex i.
void build(Poly& p, const diff::HalfEdgeView& v, std::vector<HP>& hs, std::vector<VP>& vs) {
  p.clear();
  auto& hds = p.hds();
  Items items;
  const std::size_t n = v.next.size();
  std::vector<VH> vh;
  for (std::size_t i = 0; i < v.vertex_out.size(); ++i)
    vh.push_back(hds.vertices_push_back(Poly::Vertex()));
  std::vector<FH> fh;
  for (std::size_t i = 0; i < v.face_halfedge.size(); ++i)
    fh.push_back(hds.faces_push_back(Poly::Facet()));
  std::vector<HH> h(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (h[i] != HH()) continue;
    const auto t = static_cast<std::size_t>(v.twin[i]);
    if (t >= n || t == i || v.twin[t] != static_cast<int>(i))
      throw std::logic_error("Polyhedron_3 load: twin is no involution");
    h[i] = hds.edges_push_back(Poly::Halfedge(), Poly::Halfedge());
    h[t] = h[i]->opposite();
  }
  for (std::size_t i = 0; i < n; ++i) {
    items.set_vertex(h[i], vh.at(v.origin.at(v.twin[i])));  // a halfedge names its head
    h[i]->HBase::set_next(h[v.next[i]]);
    items.set_prev(h[v.next[i]], h[i]);
    items.set_face(h[i], v.face[i] >= 0 ? fh.at(v.face[i]) : FH());
  }
  for (std::size_t x = 0; x < vh.size(); ++x)
    if (v.vertex_out[x] >= 0) items.set_vertex_halfedge(vh[x], h[v.vertex_out[x]]->opposite());
  // a border vertex names a border halfedge into it, as Surface_mesh keeps them
  for (std::size_t i = 0; i < n; ++i)
    if (v.face[i] == diff::HalfEdgeView::kBorder) items.set_vertex_halfedge(h[i]->vertex(), h[i]);
  for (std::size_t f = 0; f < fh.size(); ++f)
    if (v.face_halfedge[f] >= 0) items.set_face_halfedge(fh[f], h[v.face_halfedge[f]]);
  hs.clear();
  for (HH x : h) hs.push_back(ptr(x));
  vs.clear();
  for (VH x : vh) vs.push_back(ptr(x));
}

/// What IdMaps::rebind asks of the library: the live nodes and the links between them.
struct Live {
  std::vector<HP> all;
  std::unordered_set<HP> halfedge_set;
  std::unordered_set<VP> vertex_set;
  explicit Live(Poly& p) {
    for (auto h = p.halfedges_begin(); h != p.halfedges_end(); ++h)
      all.push_back(&*h), halfedge_set.insert(&*h);
    for (auto x = p.vertices_begin(); x != p.vertices_end(); ++x) vertex_set.insert(&*x);
  }
  std::vector<HP> halfedges() const { return all; }
  HP next(HP h) const { return ptr(h->next()); }
  HP twin(HP h) const { return ptr(h->opposite()); }
  VP source(HP h) const { return ptr(h->opposite()->vertex()); }
  bool live(HP h) const { return halfedge_set.count(h) != 0; }
  bool live(VP v) const { return vertex_set.count(v) != 0; }
};

/// One checker: run quietly, and once more verbosely for its message only when it fails.
template <class Check>
diff::LibraryVerdict verdict_of(const char* name, Check&& check) {
  bool ok = check(false);
  std::string message;
  if (!ok) message = cgal::captured([&] { ok = check(true); });
  return diff::LibraryVerdict{name, ok, ok ? std::string() : message};
}

class PolyhedronAdapter final : public diff::NativeOnlyAdapter {
 public:
  PolyhedronAdapter(bool euler, bool workarounds)
      : NativeOnlyAdapter(
            "Polyhedron_3 cannot hold an isolated vertex: its adapters drive native operators "
            "only"),
        euler_(euler),
        workarounds_(workarounds) {}
  std::string name() const override { return euler_ ? "cgal-polyhedron-euler" : "cgal-polyhedron"; }
  std::string version() const override {
    return std::string("CGAL ") + CGAL_STR(CGAL_VERSION) +
           (euler_ ? " Polyhedron_3 (CGAL::Euler, FaceGraph)" : " Polyhedron_3");
  }
  diff::Capabilities capabilities() const override {
    diff::Capabilities c;
    c.borders = true;  // border halfedges: load_with_holes()
    return c;
  }

  void clear() override {
    p_.clear();
    ids_.clear();
  }
  void load(const RotationSystem& rs) override { load_with_holes(rs, HoleFlags{}); }
  void load_with_holes(const RotationSystem& rs, const HoleFlags& holes) override {
    const diff::HalfEdgeView v = diff::reference_view(rs, holes);
    std::vector<HP> hs;
    std::vector<VP> vs;
    build(p_, v, hs, vs);
    ids_.adopt(v, hs, vs);
  }

  std::vector<diff::NativeOperator> native_operators() const override {
    if (euler_) return cgal::euler_native_operators();
    return {{CompositeKind::split_face, "Polyhedron_3::split_facet"},
            {CompositeKind::join_face, "Polyhedron_3::join_facet"},
            {CompositeKind::split_edge, "Polyhedron_3::split_edge"},
            {CompositeKind::collapse_edge, "Polyhedron_3::join_vertex"},
            {CompositeKind::split_vertex, "Polyhedron_3::split_vertex"},
            {CompositeKind::join_loop, "Polyhedron_3::join_loop"},
            {CompositeKind::split_loop, "Polyhedron_3::split_loop"},
            {CompositeKind::flip_edge, "Polyhedron_3::flip_edge"},
            {CompositeKind::add_center_vertex, "Polyhedron_3::create_center_vertex"},
            {CompositeKind::remove_center_vertex, "Polyhedron_3::erase_center_vertex"},
            {CompositeKind::make_hole, "Polyhedron_3::make_hole"},
            {CompositeKind::fill_hole, "Polyhedron_3::fill_hole"},
            {CompositeKind::remove_face, "Polyhedron_3::erase_facet"},
            {CompositeKind::add_face_to_border, "Polyhedron_3::add_facet_to_border"},
            {CompositeKind::add_vertex_and_face_to_border,
             "Polyhedron_3::add_vertex_and_facet_to_border"}};
  }

  std::string native_precondition(const diff::Surface& before, const CompositeOp& op,
                                  const diff::Surface& after) const override {
    if (std::string why = function_precondition(before, op); !why.empty()) return why;
    // Polyhedron_3::is_valid, the structure's own rules: "incident facet is not at least a
    // triangle" (no 1-gon or 2-gon, no vertex twice in a row), "both incident facets are
    // equal" (no edge with one face, or one border, on both sides); and the Polyhedron_3
    // manual: "an orientable 2-manifold, possibly with boundary". CGAL::Euler on it as a
    // FaceGraph adds the HalfedgeGraph concept: "does not allow parallel edges". The HalfedgeDS
    // operators are held to the same polygon-mesh rule, so both adapters share one domain.
    if (const std::string p = surface_problem(after.rs, after.holes); !p.empty())
      return "the result would be outside: " + p;
    return "";
  }
  std::string surface_problem(const RotationSystem& rs, const HoleFlags& holes) const override {
    if (const std::string p = diff::polygon_mesh_problem(rs, holes); !p.empty())
      return "Polyhedron_3: at least triangular facets, distinct facets on the two sides of an "
             "edge, an orientable 2-manifold with boundary (and for CGAL::Euler: HalfedgeGraph "
             "\"does not allow parallel edges\"); it has " +
             p;
    return "";
  }

  diff::Applied apply_native(const CompositeOp& op, const diff::Surface& before,
                             const diff::Surface& after) override {
    const std::string route =
        euler_ ? calls::euler_operator(p_, op, before, ids_.darts, workarounds_)
               : calls::polyhedron_operator(p_, op, before, ids_.darts, workarounds_);
    if (route.empty()) return diff::Applied::outside("not a native operator of this adapter");
    Live live(p_);
    ids_.rebind(before.rs, after.rs, live);
    return diff::Applied::by(route);
  }

  std::function<void()> native_round(const std::string& workload, Dart a, Dart b) override {
    const HH h1(ids_.darts.at(a.value)), h2 = b.valid() ? HH(ids_.darts.at(b.value)) : HH();
    if (euler_) return cgal::euler_round(workload, p_, h1, h2);
    // Polyhedron_3's own: split_edge(h) returns hnew into the new vertex with hnew->next() == h,
    // and join_vertex(hnew) removes "the vertex denoted by h->opposite()", the old one
    if (workload == "split_collapse") return [this, h1] { p_.join_vertex(p_.split_edge(h1)); };
    if (workload == "split_vertex_join")
      return [this, h1, h2] { p_.join_vertex(p_.split_vertex(h1, h2)); };
    if (workload == "flip_flip")
      return [this, h1] {
        p_.flip_edge(h1);
        p_.flip_edge(h1);
      };
    return {};
  }

  diff::HalfEdgeView view() const override {
    Numbering n;
    diff::HalfEdgeView v = view_of(p_, n);
    ids_.fill_with(
        v.dart_halfedge, v.vertex_index, [&](HP x) { return Numbering::of(n.halfedge, x); },
        [&](VP x) { return Numbering::of(n.vertex, x); });
    return v;
  }
  std::vector<diff::LibraryVerdict> verdicts() const override { return verdicts_of(p_); }

  // ---- builders and readers ----------------------------------------------------------
  // The HalfedgeDS adapter: Polyhedron_incremental_builder_3, the structure's own builder; the
  // CGAL::Euler one: the BGL builders on Polyhedron_3 as a MutableFaceGraph.
  std::vector<diff::SoupBuilder> soup_builders() const override {
    if (euler_)
      return {{"CGAL::Euler::add_face (Polyhedron_3)", false},
              {"CGAL::IO::read_polygon_mesh (OFF, Polyhedron_3)", true}};
    return {{"Polyhedron_incremental_builder_3", false}};
  }
  std::string soup_precondition(const std::string& builder, const diff::PolygonSoup& soup,
                                const std::string& strict_problem) const override {
    // The incremental builder: add_vertex_to_facet "Precondition: 0 <= i < new_vertices"
    // (CGAL_precondition), and test_facet() returns false for fewer than three indices or one
    // twice, so a facet is a simple polygon of soup vertices; Euler::add_face: "@pre vr
    // contains at least 3 vertices".
    if (builder != "Polyhedron_incremental_builder_3") {
      if (std::string why = cgal::bgl_face_precondition(soup); !why.empty()) return why;
    } else if (const std::string p = diff::soup_polygon_problem(soup); !p.empty()) {
      return "Polyhedron_incremental_builder_3: vertex indices \"0 <= i < new_vertices\", a "
             "facet of three vertices or more, none twice: " +
             p;
    }
    // A Polyhedron_3 vertex has a halfedge: Polyhedron_3::is_valid reports "halfedge pointer in
    // vertex corrupted" for one without, and the incremental builder names it "unconnected"
    // (check_unconnected_vertices / remove_unconnected_vertices). So every soup vertex is on
    // a face.
    std::vector<bool> used(soup.positions.size(), false);
    for (const auto& f : soup.faces)
      for (long long i : f) used[static_cast<std::size_t>(i)] = true;
    for (std::size_t v = 0; v < used.size(); ++v)
      if (!used[v])
        return fmt::format(
            "Polyhedron_3 holds no vertex without a halfedge (is_valid: \"halfedge "
            "pointer in vertex corrupted\"): vertex {} is on no face",
            v);
    return cgal::bgl_reader_precondition(builder, strict_problem);
  }
  diff::SoupBuild build_soup(const std::string& builder, const diff::PolygonSoup& soup) override {
    diff::SoupBuild b;
    Poly p;
    if (builder == "Polyhedron_incremental_builder_3") {
      // add_vertex_to_facet's "0 <= i < new_vertices" is a CGAL_precondition, compiled out in a
      // release build: an index out of range reads past the builder's vertex map (undefined
      // behaviour, a different crash or none from run to run). The adapter does not pass such
      // a soup on, as a caller honouring the precondition would not: every face refused.
      for (const auto& f : soup.faces)
        for (long long i : f)
          if (i < 0 || static_cast<std::size_t>(i) >= soup.positions.size()) {
            b.added.assign(soup.faces.size(), false);
            Numbering none;
            b.mesh = view_of(p, none);
            return b;
          }
      // Each facet only when test_facet() says it can be inserted "without creating a
      // non-manifold (and therefore invalid) situation": add_facet() on one it refuses sets the
      // builder's error and rolls the whole surface back. Vertices of refused facets stay
      // unconnected (no remove_unconnected_vertices()), so vertex i is the soup's vertex i.
      IncrementalSoup modifier(soup, b.added);
      p.delegate(modifier);
    } else if (builder == "CGAL::IO::read_polygon_mesh (OFF, Polyhedron_3)") {
      cgal::captured([&] { b.read = CGAL::IO::read_polygon_mesh(soup.off_path, p); });
    } else {
      std::vector<VH> vs;
      for (const auto& x : soup.positions)
        vs.push_back(CGAL::add_vertex(Kernel::Point_3(x[0], x[1], x[2]), p));
      for (const auto& f : soup.faces) {
        std::vector<VH> face;
        for (long long i : f) face.push_back(vs.at(static_cast<std::size_t>(i)));
        b.added.push_back(CGAL::Euler::add_face(face, p) != boost::graph_traits<Poly>::null_face());
      }
    }
    Numbering n;
    b.mesh = view_of(p, n);
    b.verdicts = verdicts_of(p);
    return b;
  }

 private:
  /// The builder as a modifier: the soup's vertices, then each facet test_facet() accepts.
  struct IncrementalSoup final : CGAL::Modifier_base<Poly::HalfedgeDS> {
    IncrementalSoup(const diff::PolygonSoup& soup, std::vector<bool>& added)
        : soup_(soup), added_(added) {}
    void operator()(Poly::HalfedgeDS& hds) override {
      CGAL::Polyhedron_incremental_builder_3<Poly::HalfedgeDS> builder(hds, false);
      builder.begin_surface(soup_.positions.size(), soup_.faces.size());
      for (const auto& x : soup_.positions) builder.add_vertex(Kernel::Point_3(x[0], x[1], x[2]));
      for (const auto& f : soup_.faces) {
        const std::vector<std::size_t> indices(f.begin(), f.end());
        const bool ok = builder.test_facet(indices.begin(), indices.end());
        if (ok) builder.add_facet(indices.begin(), indices.end());
        added_.push_back(ok && !builder.error());
      }
      builder.end_surface();
    }
    const diff::PolygonSoup& soup_;
    std::vector<bool>& added_;
  };

  /// Polyhedron_3::is_valid(verbose, level): level 0 (the HalfedgeDS checks up to the face
  /// cycles, then the polyhedral ones). Level 1 and above also ask for a normalized border
  /// ("normalize_border() has been called"), which no Euler operator keeps, so they are not
  /// verdicts on the operators' results. With CGAL::Euler, the BGL checkers too.
  std::vector<diff::LibraryVerdict> verdicts_of(const Poly& p) const {
    std::vector<diff::LibraryVerdict> out;
    out.push_back(
        verdict_of("Polyhedron_3::is_valid", [&](bool verbose) { return p.is_valid(verbose, 0); }));
    if (euler_) {
      out.push_back(verdict_of("CGAL::is_valid_halfedge_graph", [&](bool verbose) {
        return CGAL::is_valid_halfedge_graph(p, verbose);
      }));
      out.push_back(verdict_of("CGAL::is_valid_face_graph", [&](bool verbose) {
        return CGAL::is_valid_face_graph(p, verbose);
      }));
      out.push_back(verdict_of("CGAL::is_valid_polygon_mesh", [&](bool verbose) {
        return CGAL::is_valid_polygon_mesh(p, verbose);
      }));
    }
    return out;
  }

  /// The documented preconditions of the operator's function on `before` ("" when they hold).
  std::string function_precondition(const diff::Surface& before, const CompositeOp& op) const {
    if (euler_)
      return cgal::euler_precondition(before, op, workarounds_, [&](Dart d) {
        return CGAL::Euler::does_satisfy_link_condition(edge(HH(ids_.darts.at(d.value)), p_), p_);
      });
    switch (op.kind) {
      case CompositeKind::join_face: {
        // join_facet: "The facet incident to h->opposite() gets removed. Both facets might be
        // holes." "Precondition: ... The degree of both vertices incident to h is at least three
        // (no antennas)." A border on one side is allowed (apply_hds keeps the hole).
        const EdgeId e = op.args[0].as_edge();
        if (before.rs.valence(before.rs.origin(Dart::plus(e))) < 3 ||
            before.rs.valence(before.rs.origin(Dart::minus(e))) < 3)
          return "join_facet: \"The degree of both vertices incident to h is at least three (no "
                 "antennas).\"";
        return "";
      }
      case CompositeKind::make_hole:    // make_hole: "Precondition: ! h.is_border()"
      case CompositeKind::remove_face:  // erase_facet: the same (HalfedgeDS_decorator::erase_face)
        return "";
      case CompositeKind::contract_edge: return "not a native operator of this adapter";
      default:
        // The other operators' preconditions in CGAL/Polyhedron_3.h read as CGAL::Euler's (the
        // BGL functions were written after them): split_facet "h and g are incident to the same
        // facet. h != g (no loops). h->next() != g and g->next() != h (no multi-edges)";
        // join_vertex "The size of both facets incident to h is at least four"; flip_edge "both
        // incident faces of h are triangles"; create_center_vertex on a facet; split_loop "The six
        // facets incident to h,i,j are all distinct"; join_loop "The facets denoted by h and g
        // have equal size"; fill_hole "h.is_border()"; add_facet_to_border "h->is_border(),
        // g->is_border(), h != g, h->next() != g, and g can be reached along the same hole
        // starting with h". Polyhedron_3::join_loop (HalfedgeDS_decorator::join_loop) has the
        // crash of CGAL::Euler::join_loop with a border beside g's loop (finding
        // cgal-polyhedron-native-crash-…, reports/native), avoided with workarounds the same way.
        return cgal::euler_precondition(before, op, workarounds_, [](Dart) { return true; });
    }
  }

  bool euler_;
  bool workarounds_;
  Poly p_;
  diff::IdMaps<HP, VP> ids_;
};

}  // namespace

std::string calls::polyhedron_operator(Poly& p, const CompositeOp& op, const diff::Surface& before,
                                       const std::vector<HP>& darts, bool workarounds) {
  auto h = [&](Dart d) { return HH(darts.at(d.value)); };
  const Dart d = op.args[0].as_dart();
  switch (op.kind) {
    case CompositeKind::split_face:  // "new diagonal between the two vertices denoted by h and g"
      calls::split_facet(p, h(op.args[0].as_corner().dart().rev()),
                         h(op.args[1].as_corner().dart().rev()));
      return "Polyhedron_3::split_facet";
    case CompositeKind::join_face: {
      // "The facet incident to h->opposite() gets removed": with a hole on one side, h is the
      // border halfedge, so the merged face stays a hole (the catalog's rule)
      const EdgeId e = op.args[0].as_edge();
      calls::join_facet(p, h(before.hole(Dart::minus(e)) ? Dart::minus(e) : Dart::plus(e)));
      return "Polyhedron_3::join_facet";
    }
    case CompositeKind::split_edge:
      calls::split_edge(p, h(Dart::plus(op.args[0].as_edge())));
      return "Polyhedron_3::split_edge";
    case CompositeKind::collapse_edge:  // "The vertex denoted by h->opposite() gets removed"
      calls::join_vertex(p, h(d.rev()));
      return "Polyhedron_3::join_vertex";
    case CompositeKind::split_vertex:
      calls::split_vertex(p, h(d), h(op.args[1].as_dart()));
      return "Polyhedron_3::split_vertex";
    case CompositeKind::join_loop:  // "Both facets and the vertices of g gets removed."
      calls::join_loop(p, h(d), h(op.args[1].as_dart()));
      return "Polyhedron_3::join_loop";
    case CompositeKind::split_loop: {  // "h,i,j will be incident to the first new triangle"
      const HH h1 = h(d), h2 = h(op.args[1].as_dart()), h3 = h(op.args[2].as_dart());
      calls::split_loop(p, h1, h2, h3);
      // HalfedgeDS_decorator::split_loop has the stale halfedge() of CGAL::Euler::split_loop
      // (finding cgal-polyhedron-native-disagreement-0aa0c26d): repaired with workarounds
      if (workarounds) cgal::repair_split_loop_halfedges(p, {h1, h2, h3});
      return "Polyhedron_3::split_loop";
    }
    case CompositeKind::flip_edge:
      calls::flip_edge(p, h(Dart::plus(op.args[0].as_edge())));
      return "Polyhedron_3::flip_edge";
    case CompositeKind::add_center_vertex:
      calls::create_center_vertex(p, h(d));
      return "Polyhedron_3::create_center_vertex";
    case CompositeKind::remove_center_vertex:  // "h points to the vertex that gets removed"
      calls::erase_center_vertex(p, h(before.rs.first_dart(op.args[0].as_vertex()).rev()));
      return "Polyhedron_3::erase_center_vertex";
    case CompositeKind::make_hole: calls::make_hole(p, h(d)); return "Polyhedron_3::make_hole";
    case CompositeKind::fill_hole: calls::fill_hole(p, h(d)); return "Polyhedron_3::fill_hole";
    case CompositeKind::remove_face:
      calls::erase_facet(p, h(d));
      return "Polyhedron_3::erase_facet";
    case CompositeKind::add_face_to_border:  // "connecting the tip of g with the tip of h"
      calls::add_facet_to_border(p, h(d), h(op.args[1].as_dart()));
      return "Polyhedron_3::add_facet_to_border";
    case CompositeKind::add_vertex_and_face_to_border:
      calls::add_vertex_and_facet_to_border(p, h(d), h(op.args[1].as_dart()));
      return "Polyhedron_3::add_vertex_and_facet_to_border";
    default: return "";
  }
}

std::string calls::euler_operator(Poly& p, const CompositeOp& op, const diff::Surface& before,
                                  const std::vector<HP>& darts, bool workarounds) {
  return cgal::apply_euler(
      op, before, p, [&](Dart d) { return HH(darts.at(d.value)); }, workarounds);
}

std::unique_ptr<diff::Adapter> make_adapter(bool workarounds) {
  return std::make_unique<PolyhedronAdapter>(false, workarounds);
}
std::unique_ptr<diff::Adapter> make_euler_adapter(bool workarounds) {
  return std::make_unique<PolyhedronAdapter>(true, workarounds);
}

}  // namespace topofuzz::cgal_polyhedron
