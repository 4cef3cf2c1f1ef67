// The one translation unit that includes CGAL's combinatorial maps: the "cgal-lcc" adapter,
// CGAL::Linear_cell_complex_for_combinatorial_map<2, 2> (CGAL 5.5: Combinatorial_map.h,
// Combinatorial_map_operations.h, Linear_cell_complex_base.h).
//
// A 2-map is the library structure closest to a rotation system: a dart is a half-edge, beta1
// its successor on its face, beta0 the predecessor and beta2 its twin; a vertex is the orbit of
// a dart under beta2∘beta1 (nothing is stored for it but the vertex attribute, which holds the
// point), a face the orbit under beta1. A border is a 2-free dart: a hole of the reference has
// no darts in the map, so the adapter makes the border half-edges of the view (and of the id
// maps) from the 2-free darts, each the twin of one. Self-loops, 1-gons, 2-gons and parallel
// edges are all 2-maps; what a 2-map cannot hold is an isolated vertex, an edge with a hole on
// both sides (no darts) and a vertex on a hole twice (its darts fall into two orbits): the
// domain (combinatorial_map_problem).
//
// The library calls go through functions that are never inlined (namespace calls): a crash
// inside CGAL is named by them in a finding's signature.
#include <CGAL/Linear_cell_complex_for_combinatorial_map.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/version.h>
#include <fmt/format.h>

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "captured_output.hpp"
#include "lcc_adapter.hpp"
#include "topofuzz/diff/compare.hpp"
#include "topofuzz/diff/id_maps.hpp"
#include "topofuzz/diff/native.hpp"

namespace topofuzz::cgal_lcc {

using Traits = CGAL::Linear_cell_complex_traits<2, CGAL::Simple_cartesian<double>>;
using LCC = CGAL::Linear_cell_complex_for_combinatorial_map<2, 2, Traits>;
using DH = LCC::Dart_handle;
using AH = LCC::Vertex_attribute_handle;
using Point = LCC::Point;
using VP = const void*;  // what the id maps hold for a vertex: its attribute's address

/// A half-edge of the view: a dart, or the border half-edge that is the twin of a 2-free dart
/// (`border`). Default: the null handle.
struct LH {
  DH dart{};
  bool border = false;
  [[nodiscard]] bool is_valid() const { return dart != DH(); }
  [[nodiscard]] int idx() const {  // a hash for IdMaps' sets, never an index
    const auto a = reinterpret_cast<std::uintptr_t>(is_valid() ? &*dart : nullptr);
    return static_cast<int>((a >> 4) * 2 + (border ? 1 : 0));
  }
  bool operator==(const LH& o) const { return dart == o.dart && border == o.border; }
};

const void* address(DH d) { return d == DH() ? nullptr : static_cast<const void*>(&*d); }

// The library calls, outside the anonymous namespace and never inlined (a crash inside CGAL's
// code, inlined into these, is named by them in a finding's signature).
namespace calls {
[[gnu::noinline]] DH insert_cell_0_in_cell_1(LCC& m, DH d) {
  return m.insert_point_in_cell<1>(d, Point(0, 0));
}
[[gnu::noinline]] DH insert_cell_0_in_cell_2(LCC& m, DH d) {
  return m.insert_point_in_cell<2>(d, Point(0, 0));
}
[[gnu::noinline]] DH insert_dangling_cell_1_in_cell_2(LCC& m, DH d) {
  return m.insert_dangling_cell_1_in_cell_2(d, Point(0, 0));
}
[[gnu::noinline]] DH insert_cell_1_in_cell_2(LCC& m, DH a, DH b) {
  return m.insert_cell_1_in_cell_2(a, b);
}
[[gnu::noinline]] void remove_cell_0(LCC& m, DH d) { m.remove_cell<0>(d); }
[[gnu::noinline]] void remove_cell_1(LCC& m, DH d) { m.remove_cell<1>(d); }
[[gnu::noinline]] void remove_cell_2(LCC& m, DH d) { m.remove_cell<2>(d); }
[[gnu::noinline]] void contract_cell_1(LCC& m, DH d) { m.contract_cell<1>(d); }
[[gnu::noinline]] void contract_cell_2(LCC& m, DH d) { m.contract_cell<2>(d); }
[[gnu::noinline]] void sew_2(LCC& m, DH a, DH b) { m.sew<2>(a, b); }
[[gnu::noinline]] void unsew_2(LCC& m, DH d) { m.unsew<2>(d); }
[[gnu::noinline]] DH make_combinatorial_polygon(LCC& m, unsigned k) {
  return m.make_combinatorial_polygon(k);
}
}  // namespace calls

namespace {

/// The next border half-edge after the twin of the 2-free dart `d` (a hole's successor): the
/// twin of the 2-free dart that ends where `d` starts, found by turning around that vertex.
/// Null when a beta is missing or the turn does not end (a broken map).
DH border_next(LCC& m, DH d, std::size_t bound) {
  if (m.is_free<0>(d)) return DH();
  DH x = m.beta<0>(d);
  for (std::size_t step = 0; step <= bound; ++step) {
    if (m.is_free<2>(x)) return x;
    x = m.beta<2>(x);
    if (m.is_free<0>(x)) return DH();
    x = m.beta<0>(x);
  }
  return DH();
}

/// What IdMaps::rebind and the view ask of the map: its live darts and attributes, and the links
/// between the half-edges (darts and border half-edges).
struct Live {
  LCC& m;
  std::vector<LH> all;
  std::unordered_set<const void*> dart_set, vertex_set;
  explicit Live(LCC& map) : m(map) {
    for (DH d = m.darts().begin(); d != m.darts().end(); ++d) {
      all.push_back(LH{d, false});
      dart_set.insert(address(d));
      if (m.is_free<2>(d)) all.push_back(LH{d, true});
    }
    for (auto it = m.vertex_attributes().begin(); it != m.vertex_attributes().end(); ++it)
      vertex_set.insert(&*it);
  }
  [[nodiscard]] std::vector<LH> halfedges() const { return all; }
  [[nodiscard]] LH next(LH h) const {
    if (h.border) return LH{border_next(m, h.dart, all.size()), true};
    return m.is_free<1>(h.dart) ? LH{} : LH{m.beta<1>(h.dart), false};
  }
  [[nodiscard]] LH twin(LH h) const {
    if (h.border) return LH{h.dart, false};
    return m.is_free<2>(h.dart) ? LH{h.dart, true} : LH{m.beta<2>(h.dart), false};
  }
  [[nodiscard]] VP source(LH h) const {
    DH d = h.dart;
    if (h.border) {  // the twin of d starts where d ends
      if (m.is_free<1>(d)) return nullptr;
      d = m.beta<1>(d);
    }
    const auto a = m.vertex_attribute(d);
    return a == nullptr ? nullptr : static_cast<VP>(&*a);
  }
  [[nodiscard]] bool live(LH h) const {
    return dart_set.count(address(h.dart)) != 0 && (!h.border || m.is_free<2>(h.dart));
  }
  [[nodiscard]] bool live(VP v) const { return vertex_set.count(v) != 0; }
  [[nodiscard]] bool border(LH h) const { return h.border; }
};

/// One checker: run quietly (its complaints go to std::cerr), keeping the message when it fails.
diff::LibraryVerdict verdict_of(const char* name, const LCC& m) {
  bool ok = true;
  const std::string message = cgal::captured([&] { ok = m.is_valid(); });
  return diff::LibraryVerdict{name, ok, ok ? std::string() : message};
}

class LccAdapter final : public diff::NativeOnlyAdapter {
 public:
  explicit LccAdapter(bool workarounds)
      : NativeOnlyAdapter(
            "a combinatorial map holds no isolated vertex: this adapter drives native operators "
            "only"),
        workarounds_(workarounds) {}
  std::string name() const override { return "cgal-lcc"; }
  std::string version() const override {
    return std::string("CGAL ") + CGAL_STR(CGAL_VERSION) +
           " Linear_cell_complex_for_combinatorial_map<2,2>";
  }
  diff::Capabilities capabilities() const override {
    diff::Capabilities c;
    c.borders = true;  // 2-free darts: load_with_holes()
    return c;
  }

  void clear() override {
    m_.clear();
    ids_.clear();
  }
  void load(const RotationSystem& rs) override { load_with_holes(rs, HoleFlags{}); }
  void load_with_holes(const RotationSystem& rs, const HoleFlags& holes) override {
    if (const std::string p = combinatorial_map_problem(rs, holes); !p.empty())
      throw std::invalid_argument("a 2-map cannot hold this surface: " + p);
    const diff::HalfEdgeView v = diff::reference_view(rs, holes);
    m_.clear();
    std::vector<AH> vh;
    for (std::size_t i = 0; i < v.vertex_out.size(); ++i)
      vh.push_back(m_.create_vertex_attribute(Point(static_cast<double>(i), 0)));
    const std::size_t n = v.next.size();
    std::vector<DH> d(n);
    auto border = [&](std::size_t i) { return v.face[i] == diff::HalfEdgeView::kBorder; };
    for (std::size_t i = 0; i < n; ++i)
      if (!border(i)) d[i] = m_.create_dart(vh.at(v.origin[i]));
    for (std::size_t i = 0; i < n; ++i) {
      if (border(i)) continue;
      m_.basic_link_beta_1(d[i], d.at(v.next[i]));
      const auto t = static_cast<std::size_t>(v.twin[i]);
      if (!border(t) && i < t) m_.basic_link_beta_for_involution<2>(d[i], d[t]);
    }
    std::vector<LH> hs(n);
    for (std::size_t i = 0; i < n; ++i)
      hs[i] = border(i) ? LH{d.at(v.twin[i]), true} : LH{d[i], false};
    std::vector<VP> vs;
    for (AH a : vh) vs.push_back(&*a);
    ids_.adopt(v, hs, vs);
  }

  std::vector<diff::NativeOperator> native_operators() const override {
    return {{CompositeKind::split_edge, "Combinatorial_map::insert_cell_0_in_cell_1"},
            {CompositeKind::add_center_vertex, "Combinatorial_map::insert_cell_0_in_cell_2"},
            {CompositeKind::split_face, "Combinatorial_map::insert_cell_1_in_cell_2"},
            {CompositeKind::join_face, "Combinatorial_map::remove_cell<1>"},
            {CompositeKind::collapse_edge, "Combinatorial_map::contract_cell<1>"},
            {CompositeKind::remove_face, "Combinatorial_map::remove_cell<2>"},
            {CompositeKind::make_hole, "Combinatorial_map::unsew<2>, then remove_cell<2>"},
            {CompositeKind::fill_hole, "Combinatorial_map::sew<2>"}};
  }

  std::string native_precondition(const diff::Surface& before, const CompositeOp& op,
                                  const diff::Surface& after) const override {
    if (std::string why = function_precondition(before, op); !why.empty()) return why;
    // The Combinatorial_map manual: "a 2D combinatorial map ... darts ... beta1 ... beta2",
    // a border is a 2-free dart ("a dart d is i-free if beta_i(d) = null"), a vertex the orbit
    // of a dart. So no isolated vertex, no edge with a hole on both sides (no dart), and no
    // vertex on a hole twice.
    if (const std::string p = surface_problem(after.rs, after.holes); !p.empty())
      return "the result would be outside: " + p;
    return "";
  }
  std::string surface_problem(const RotationSystem& rs, const HoleFlags& holes) const override {
    if (const std::string p = combinatorial_map_problem(rs, holes); !p.empty())
      return "a combinatorial map: a vertex is an orbit of darts and a border a dart without a "
             "twin (no isolated vertex, no edge with a border on both sides, no vertex on a "
             "border twice); it has " +
             p;
    return "";
  }

  diff::Applied apply_native(const CompositeOp& op, const diff::Surface& before,
                             const diff::Surface& after) override {
    const std::string route = call(op, before);
    if (route.empty()) return diff::Applied::outside("not a native operator of this adapter");
    Live live(m_);
    ids_.rebind(before.rs, after.rs, live, &after.holes);
    return diff::Applied::by(route);
  }

  std::function<void()> native_round(const std::string& workload, Dart a, Dart) override {
    // split_collapse: insert_cell_0_in_cell_1 returns a dart of the new vertex (of valence 2),
    // and remove_cell<0> merges its two edges back; the dart of `a` stays
    if (workload != "split_collapse") return {};
    const DH h = on_edge(a.edge());
    return [this, h] { calls::remove_cell_0(m_, calls::insert_cell_0_in_cell_1(m_, h)); };
  }

  diff::HalfEdgeView view() const override {
    Live live(const_cast<LCC&>(m_));  // reads only
    diff::HalfEdgeView v;
    std::unordered_map<std::pair<const void*, bool>, int, PairHash> half;
    for (const LH& h : live.all) half.emplace(std::pair(address(h.dart), h.border), half.size());
    std::unordered_map<VP, int> vertex;
    for (auto it = m_.vertex_attributes().begin(); it != m_.vertex_attributes().end(); ++it)
      vertex.emplace(&*it, static_cast<int>(vertex.size()));
    auto half_index = [&](LH h) {
      if (!h.is_valid()) return diff::HalfEdgeView::kNone;
      const auto it = half.find(std::pair(address(h.dart), h.border));
      return it == half.end() ? diff::HalfEdgeView::kNone : it->second;
    };
    auto vertex_index = [&](VP p) {
      const auto it = vertex.find(p);
      return p == nullptr || it == vertex.end() ? diff::HalfEdgeView::kNone : it->second;
    };
    const std::size_t n = live.all.size();
    v.origin.resize(n);
    v.next.resize(n);
    v.twin.resize(n);
    v.face.assign(n, diff::HalfEdgeView::kNone);
    for (std::size_t i = 0; i < n; ++i) {
      const LH h = live.all[i];
      v.origin[i] = vertex_index(live.source(h));
      v.next[i] = half_index(live.next(h));
      v.twin[i] = half_index(live.twin(h));
      if (h.border) v.face[i] = diff::HalfEdgeView::kBorder;
    }
    // Faces: the beta1 orbits (a 2-map stores none), numbered in dart order.
    for (std::size_t i = 0; i < n; ++i) {
      if (live.all[i].border || v.face[i] != diff::HalfEdgeView::kNone) continue;
      const int f = static_cast<int>(v.face_halfedge.size());
      v.face_halfedge.push_back(static_cast<int>(i));
      for (int x = static_cast<int>(i), steps = 0;
           x >= 0 && v.face[x] == diff::HalfEdgeView::kNone && steps <= static_cast<int>(n);
           x = v.next[x], ++steps)
        v.face[x] = f;
    }
    // A vertex names the dart its attribute keeps (Cell_attribute::dart()).
    for (auto it = live.m.vertex_attributes().begin(); it != live.m.vertex_attributes().end(); ++it)
      v.vertex_out.push_back(half_index(LH{it->dart(), false}));
    // The map's own cell counts, when its betas are consistent: its orbit walks do not end on
    // a map whose beta0 is not the inverse of beta1 (the view above shows such a map as it is).
    if (consistent_betas(live)) {
      const std::vector<unsigned int> cells = live.m.count_all_cells();
      v.reported_vertices = cells.at(0);
      v.reported_edges = cells.at(1);
      v.reported_faces = cells.at(2);
    }
    ids_.fill_with(v.dart_halfedge, v.vertex_index, half_index, vertex_index);
    return v;
  }
  std::vector<diff::LibraryVerdict> verdicts() const override {
    // Linear_cell_complex::is_valid: Combinatorial_map::is_valid (the betas are consistent:
    // beta0 the inverse of beta1, beta2 an involution; every attribute on the darts of one
    // cell) and "an attribute associated to each dart".
    return {verdict_of("Linear_cell_complex::is_valid", m_)};
  }

 private:
  struct PairHash {
    std::size_t operator()(const std::pair<const void*, bool>& p) const {
      return std::hash<const void*>()(p.first) * 2 + (p.second ? 1 : 0);
    }
  };
  /// beta0 the inverse of beta1 and beta2 an involution on every live dart, each pointing at a
  /// live dart (what Combinatorial_map::is_valid checks first).
  static bool consistent_betas(const Live& live) {
    LCC& m = live.m;
    for (const LH& h : live.all) {
      if (h.border) continue;
      const DH d = h.dart;
      if (m.is_free<1>(d) || m.is_free<0>(d)) return false;
      const DH n = m.beta<1>(d), p = m.beta<0>(d);
      if (!live.dart_set.count(address(n)) || !live.dart_set.count(address(p)) ||
          m.beta<0>(n) != d || m.beta<1>(p) != d)
        return false;
      if (!m.is_free<2>(d)) {
        const DH t = m.beta<2>(d);
        if (t == d || !live.dart_set.count(address(t)) || m.is_free<2>(t) || m.beta<2>(t) != d)
          return false;
      }
    }
    return true;
  }

  /// The darts of d's face from d on (its beta1 orbit); throws when the orbit does not close.
  std::vector<DH> face_of(DH d) {
    std::vector<DH> face{d};
    for (DH x = m_.beta<1>(d); x != d; x = m_.beta<1>(x)) {
      if (x == DH() || face.size() > m_.number_of_darts())
        throw std::runtime_error("the map's face of a dart does not close (beta1)");
      face.push_back(x);
    }
    return face;
  }

  /// The map's dart that plays reference dart `d`. A dart of a hole has none: then there is
  /// nothing to give the library (robustness mode draws such instances), and the adapter
  /// refuses by throwing, its map unchanged.
  DH real(Dart d) const {
    const LH h = ids_.darts.at(d.value);
    if (h.border || h.dart == DH())
      throw std::invalid_argument(to_string(d) + " lies on a hole: a 2-map has no dart there");
    return h.dart;
  }
  /// A dart of the map on `e` (either side).
  DH on_edge(EdgeId e) const {
    const LH h = ids_.darts.at(Dart::plus(e).value);
    return h.border || h.dart == DH() ? real(Dart::minus(e)) : h.dart;
  }

  /// The documented preconditions of the route `op` takes, on `before` ("" when they hold).
  std::string function_precondition(const diff::Surface& before, const CompositeOp& op) const {
    const RotationSystem& rs = before.rs;
    switch (op.kind) {
      case CompositeKind::split_edge: return "";  // insert_cell_0_in_cell_1: any dart of the edge
      case CompositeKind::add_center_vertex:
      case CompositeKind::remove_face:
      case CompositeKind::make_hole:
        if (before.hole(op.args[0].as_dart()))
          return "a hole has no darts in a combinatorial map: an operation on a face needs a dart "
                 "of it";
        return "";
      case CompositeKind::fill_hole: return "";
      case CompositeKind::split_face: {
        // insert_cell_1_in_cell_2: "Precondition: is_insertable_cell_1_in_cell_2(dh1, dh2)":
        // "dh1 != dh2 and dh1 in <beta1>(dh2)" (the darts that leave the two corners).
        const Corner a = op.args[0].as_corner(), b = op.args[1].as_corner();
        if (a.is_vertex() || b.is_vertex() || before.hole(a.dart().rev()))
          return "an edge inserted into a face (insert_cell_1_in_cell_2) needs two of its darts: a "
                 "hole has none";
        if (a == b)
          return "insert_cell_1_in_cell_2: is_insertable_cell_1_in_cell_2: \"dh1 != dh2\" (one "
                 "corner twice)";
        return "";
      }
      case CompositeKind::join_face: {
        // remove_cell<1>: "is_removable: ... if i == CMap::dimension - 1" (always). A border
        // edge (a 2-free dart) has one face: removing its dart is not the catalog's join_face
        // with a hole (which turns the face into hole), so only edges between two faces.
        const EdgeId e = op.args[0].as_edge();
        if (before.hole(Dart::plus(e)) || before.hole(Dart::minus(e)))
          return "removing a border edge (a dart without a twin) keeps its face: the catalog's "
                 "join_face with a hole is no edge removal in a combinatorial map";
        return "";
      }
      case CompositeKind::collapse_edge: {
        // contract_cell<1>: "is_contractible<1>" holds for every edge. A self-loop's contraction
        // has no vertex to merge (the catalog rejects it too).
        const Dart d = op.args[0].as_dart();
        if (rs.origin(d) == rs.target(d)) return "contracting a self-loop (contract_cell<1>)";
        return "";
      }
      default: return "not a native operator of this adapter";
    }
  }

  /// Whether an instance on edge `e` takes its operator's second route: the parity of the
  /// surface around the edge (its ends' valences and its two faces' sizes), never of an id, so
  /// that a replay and a shrunk reproducer (whose ids are renumbered) take the same route.
  static bool second_route(const RotationSystem& rs, EdgeId e) {
    const Dart p = Dart::plus(e), m = Dart::minus(e);
    return (rs.valence(rs.origin(p)) + rs.valence(rs.origin(m)) + rs.face_degree_by_tracing(p) +
            rs.face_degree_by_tracing(m)) %
               2 ==
           1;
  }

  /// Calls the library for `op`; the route taken ("" when `op` is none of its operators). Three
  /// operators have a second route, taken by second_route() on the operand's edge: join_face contracts a 2-gon instead (contract_cell<2>: "at most two (i-1)-cells
  /// incident"; a 1-gon is contractible too, but CGAL makes its loop a border then, which is
  /// no join_face: not taken), collapse_edge removes a vertex of valence at most two
  /// (remove_cell<0>: "incident to at most two (i+1)-cells"), add_center_vertex is built from a
  /// dangling edge and insert_cell_1_in_cell_2 to every other corner.
  std::string call(const CompositeOp& op, const diff::Surface& before) {
    const RotationSystem& rs = before.rs;
    switch (op.kind) {
      case CompositeKind::split_edge:
        calls::insert_cell_0_in_cell_1(m_, on_edge(op.args[0].as_edge()));
        return "Combinatorial_map::insert_cell_0_in_cell_1";
      case CompositeKind::add_center_vertex: {
        const Dart d = op.args[0].as_dart();
        if (!second_route(rs, d.edge())) {
          calls::insert_cell_0_in_cell_2(m_, real(d));
          return "Combinatorial_map::insert_cell_0_in_cell_2";
        }
        // the face's darts f0 = d, f1, …: a dangling edge at origin(f0) into the face, then an
        // edge from the new vertex to each other corner, which cuts a triangle off each time
        const std::vector<DH> face = face_of(real(d));
        DH from_new = calls::insert_dangling_cell_1_in_cell_2(m_, face[0]);
        for (std::size_t j = 1; j < face.size(); ++j) {
          calls::insert_cell_1_in_cell_2(m_, from_new, face[j]);
          from_new = m_.beta<0>(face[j]);  // the new edge's dart into the rest of the face
        }
        return "Combinatorial_map::insert_dangling_cell_1_in_cell_2, then insert_cell_1_in_cell_2";
      }
      case CompositeKind::split_face: {
        // the darts that leave the two corners (each corner's dart into it is rev(c.dart()))
        const DH a = m_.beta<1>(real(op.args[0].as_corner().dart().rev()));
        const DH b = m_.beta<1>(real(op.args[1].as_corner().dart().rev()));
        calls::insert_cell_1_in_cell_2(m_, a, b);
        return "Combinatorial_map::insert_cell_1_in_cell_2";
      }
      case CompositeKind::join_face: {
        const EdgeId e = op.args[0].as_edge();
        for (Dart side : {Dart::plus(e), Dart::minus(e)})
          if (second_route(rs, e) && rs.face_degree_by_tracing(side) == 2) {
            calls::contract_cell_2(m_, real(side));
            return "Combinatorial_map::contract_cell<2>";
          }
        calls::remove_cell_1(m_, real(Dart::plus(e)));
        return "Combinatorial_map::remove_cell<1>";
      }
      case CompositeKind::collapse_edge: {
        const Dart d = op.args[0].as_dart();
        const VertexId gone = rs.target(d);
        // remove_cell<0> of a vertex of valence 1 makes the dart left of its edge its own
        // beta2 (finding cgal-lcc-native-…, reports/native): with workarounds such an edge is
        // contracted instead
        if (second_route(rs, d.edge()) && rs.valence(gone) <= 2 &&
            !(workarounds_ && rs.valence(gone) == 1)) {
          DH at = DH();  // a dart of the map that leaves the vertex that goes
          rs.for_each_dart_at(gone, [&](Dart x) {
            if (at == DH() && !before.hole(x)) at = real(x);
          });
          calls::remove_cell_0(m_, at);
          return "Combinatorial_map::remove_cell<0>";
        }
        calls::contract_cell_1(m_, on_edge(EdgeId{d.value / 2}));
        return "Combinatorial_map::contract_cell<1>";
      }
      case CompositeKind::remove_face:
        calls::remove_cell_2(m_, real(op.args[0].as_dart()));
        return "Combinatorial_map::remove_cell<2>";
      case CompositeKind::make_hole: {
        // unsew the face from its neighbours, then remove the face, which is alone by then
        const DH d = real(op.args[0].as_dart());
        for (DH x : face_of(d))
          if (!m_.is_free<2>(x)) calls::unsew_2(m_, x);
        calls::remove_cell_2(m_, d);
        return "Combinatorial_map::unsew<2>, then remove_cell<2>";
      }
      case CompositeKind::fill_hole: {
        // a new polygon with a dart for each border half-edge of the hole, sewn to the 2-free
        // darts: polygon dart j plays border half-edge j, the twin of hole[j]
        const LH start = ids_.darts.at(op.args[0].as_dart().value);
        std::vector<DH> hole{start.dart};
        for (DH x = border_next(m_, start.dart, m_.number_of_darts()); x != start.dart;
             x = border_next(m_, x, m_.number_of_darts())) {
          if (x == DH() || hole.size() > m_.number_of_darts())
            throw std::runtime_error("the map's border loop through the hole does not close");
          hole.push_back(x);
        }
        DH p = calls::make_combinatorial_polygon(m_, static_cast<unsigned>(hole.size()));
        for (DH x : hole) {
          calls::sew_2(m_, p, x);
          p = m_.beta<1>(p);
        }
        return "Combinatorial_map::sew<2>";
      }
      default: return "";
    }
  }

  bool workarounds_;
  LCC m_;
  diff::IdMaps<LH, VP> ids_;
};

}  // namespace

std::string combinatorial_map_problem(const RotationSystem& rs, const HoleFlags& holes) {
  for (Index x = 0; x < rs.vertex_id_bound(); ++x) {
    const VertexId v{x};
    if (!rs.has_vertex(v)) continue;
    if (rs.valence(v) == 0) return fmt::format("v{} isolated (a vertex with no dart)", x);
    std::size_t on_holes = 0;  // darts that leave v on a hole: v's corners in holes
    rs.for_each_dart_at(v, [&](Dart d) { on_holes += holes.is_hole(d) ? 1 : 0; });
    if (on_holes == rs.valence(v))
      return fmt::format("v{} on holes only (no dart of the map at it)", x);
    if (on_holes > 1)
      return fmt::format("v{} on a border {} times (its darts would be {} vertices)", x, on_holes,
                         on_holes);
  }
  return "";
}

std::unique_ptr<diff::Adapter> make_adapter(bool workarounds) {
  return std::make_unique<LccAdapter>(workarounds);
}

}  // namespace topofuzz::cgal_lcc
