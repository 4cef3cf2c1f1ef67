// Remeshing schemes of the book (chapters 11 to 16), each a program of the four minimal
// operators run on any mesh that has them (Mesh<P>, CheckedMesh<P>, Lockstep), so that every
// oracle of that mesh runs after every operator of the scheme. The catalog, the programs, the
// rotations they make and their counts are in docs/schemes.md; the independent reference
// constructions and the count oracle are in oracles/scheme_reference.hpp.
//
// Every scheme is defined on every rotation system: 1-gons, 2-gons, self-loops, multi-edges,
// an edge with one face on both sides, any genus, several components. Point-spheres have no
// edge to refine and pass through every scheme unchanged. Loop and sqrt3 are defined for
// triangles only and reject any other face (require_scheme_domain names it). Hole flags are
// not supported yet: a scheme refuses a mesh with holes (the caller checks; see remesh).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "topofuzz/kernel/mesh.hpp"
#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz {

/// The catalog, in the order of docs/schemes.md.
enum class SchemeKind : std::uint8_t {
  dual,               ///< a vertex per face, an edge across each edge (V' = F, E' = E, F' = V)
  mid_edge,           ///< medial: a vertex per edge, a face per face and per vertex
  catmull_clark,      ///< vertex insertion: vertex, edge and face points, quadrilaterals
  doo_sabin,          ///< corner cutting, remeshing algorithm 1 of §11.5.1
  doo_sabin_2,        ///< corner cutting, remeshing algorithm 2 of §11.5.2 (CREATEFACEMANIFOLD)
  vertex_truncation,  ///< each vertex cut off by a polygon of its valence (ch. 16)
  loop,               ///< triangles: every edge split, each triangle into four
  sqrt3,              ///< triangles: a vertex per face, every old edge flipped
};

inline constexpr std::size_t kSchemeKinds = 8;

/// One catalog entry.
struct SchemeSpec {
  SchemeKind kind;
  std::string_view name;     ///< the command-line word (`catmull_clark`)
  std::string_view book;     ///< where the book derives it
  std::string_view counts;   ///< the count formula of one level, as docs/schemes.md states it
  std::string_view summary;  ///< one line
  bool triangles_only;       ///< every face with darts must have exactly 3 sides
};

[[nodiscard]] std::span<const SchemeSpec> scheme_catalog();
[[nodiscard]] const SchemeSpec& scheme_spec(SchemeKind kind);
/// The entry named `word`, if any.
[[nodiscard]] const SchemeSpec* find_scheme(std::string_view word);

/// A mesh outside a scheme's domain (a face that is not a triangle for loop and sqrt3).
class SchemeDomainError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Throws SchemeDomainError when `rs` is outside `kind`'s domain, naming the first face that
/// is (by a dart on it, its vertex cycle and its number of sides). O(V + E).
void require_scheme_domain(const RotationSystem& rs, SchemeKind kind);

/// Positions by vertex id (dead ids keep a slot). A scheme appends one per vertex it creates
/// and moves the old vertices it keeps as the scheme's smoothing rule says.
using Positions = std::vector<std::array<double, 3>>;

struct SchemeOptions {
  /// doo_sabin, doo_sabin_2: the tension parameter a of the book's corner cutting scheme
  /// (eq. 11.2; 0 < a < 1, a = 9/16 gives quadratic B-splines on quadrilaterals); unset: the
  /// Doo–Sabin coefficients (§11.4.1). Geometry only: the connectivity is the same.
  std::optional<double> tension;
};

/// The mesh before a scheme, read once: the faces as dart cycles (phi order, each face from
/// its smallest dart), the rotation successor and face successor of every old dart, and the
/// live vertices with darts.
struct SchemeInput {
  std::vector<Dart> face_darts;    ///< every live dart, face after face
  std::vector<Index> face_start;   ///< face i is face_darts[face_start[i] .. face_start[i+1])
  std::vector<Index> face_of;      ///< per dart id: its face's index (kNoIndex: dead)
  std::vector<Index> phi;          ///< per dart id: the face successor next(rev(d))
  std::vector<VertexId> vertices;  ///< live vertices with darts, by id
  std::vector<EdgeId> edges;       ///< live edges, by id
  Index dart_bound = 0;

  [[nodiscard]] std::size_t face_count() const { return face_start.size() - 1; }
  [[nodiscard]] std::span<const Dart> face(std::size_t i) const {
    return {face_darts.data() + face_start[i], face_start[i + 1] - face_start[i]};
  }
};
/// O(V + E).
[[nodiscard]] SchemeInput read_scheme_input(const RotationSystem& rs);

/// How many vertex and edge ids one level of `kind`'s program creates on a mesh whose input
/// is `in` (so the mesh can reserve its arrays once).
struct SchemeGrowth {
  std::size_t vertices = 0, edges = 0;
};
[[nodiscard]] SchemeGrowth scheme_growth(SchemeKind kind, const SchemeInput& in);

/// The positions of what a scheme creates, computed from the old mesh before it changes:
/// per face index, per edge id, per dart id (corner and truncation points) and per vertex id
/// (the old vertices' new places). Only the arrays the scheme uses are filled.
struct SchemePoints {
  std::vector<std::array<double, 3>> face, edge, dart, vertex;
};
/// O(V + E) for every scheme (Doo–Sabin's cosine sums by one complex sum per face).
[[nodiscard]] SchemePoints scheme_points(const RotationSystem& rs, const SchemeInput& in,
                                         SchemeKind kind, const Positions& pos,
                                         const SchemeOptions& options = {});

namespace detail {

/// One run of a scheme on `mesh`: the old mesh read once, the per-dart records the steps
/// share, and the positions.
template <class M>
class SchemeRun {
 public:
  SchemeRun(M& mesh, SchemeKind kind, Positions* pos, const SchemeOptions& options)
      : m_(mesh), in_(read_scheme_input(rs())), pos_(pos) {
    if (pos_) {
      if (pos_->size() < rs().vertex_id_bound()) pos_->resize(rs().vertex_id_bound());
      points_ = scheme_points(rs(), in_, kind, *pos_, options);
    }
    const SchemeGrowth g = scheme_growth(kind, in_);
    if constexpr (requires { mesh.reserve(std::size_t{}, std::size_t{}); })
      mesh.reserve(rs().vertex_id_bound() + g.vertices, rs().edge_id_bound() + g.edges);
    if (pos_) pos_->reserve(rs().vertex_id_bound() + g.vertices);
    const std::size_t n = in_.dart_bound;
    toward_.assign(n, Dart{});
    away_.assign(n, Dart{});
    out_.assign(n, Dart{});
  }

  void run(SchemeKind kind) {
    switch (kind) {
      case SchemeKind::dual: dual(); break;
      case SchemeKind::mid_edge: mid_edge(); break;
      case SchemeKind::catmull_clark: catmull_clark(); break;
      case SchemeKind::doo_sabin: doo_sabin(); break;
      case SchemeKind::doo_sabin_2: doo_sabin_2(); break;
      case SchemeKind::vertex_truncation: vertex_truncation(); break;
      case SchemeKind::loop: loop(); break;
      case SchemeKind::sqrt3: sqrt3(); break;
    }
  }

 private:
  using Point = std::array<double, 3>;

  [[nodiscard]] const RotationSystem& rs() const { return rotations_of_mesh(m_); }

  VertexId vertex(const std::vector<Point>& points, std::size_t i) {
    const VertexId v = m_.create_vertex();
    if (pos_) {
      if (pos_->size() <= v.value) pos_->resize(std::size_t{v.value} + 1);
      (*pos_)[v.value] = points[i];
    }
    return v;
  }
  EdgeId edge(Corner a, Corner b) { return m_.insert_edge(a, b).edge; }
  void move_old_vertices() {
    if (!pos_) return;
    for (VertexId v : in_.vertices) (*pos_)[v.value] = points_.vertex[v.value];
  }

  // ---- the steps ------------------------------------------------------------------------

  /// SUBDIV(e, x) (§11.5.1) as split_edge's program: x = V; a = E(after e+, x);
  /// b = E(after a-, before e-); D e. a+ takes e+'s place, b- takes e-'s.
  struct Split {
    EdgeId first, second;  ///< origin(e+) -> x and x -> origin(e-)
  };
  Split split(EdgeId e, const std::vector<Point>& points, std::size_t point) {
    const Dart plus = Dart::plus(e), minus = Dart::minus(e);
    const VertexId x = vertex(points, point);
    const EdgeId a = edge(Corner::after(plus), Corner::at_vertex(x));
    const EdgeId b = edge(Corner::after(Dart::minus(a)), Corner::after(rs().prev(minus)));
    m_.delete_edge(e);
    return {a, b};
  }

  /// Every old edge split once at its edge point: per old dart d, toward_[d] is the new
  /// vertex's dart back to origin(d), away_[d] its dart on to the other end, out_[d] the
  /// dart from origin(d) to the new vertex.
  void split_edges_once() {
    for (EdgeId e : in_.edges) {
      const Split s = split(e, points_.edge, e.value);
      const Dart p = Dart::plus(e), q = Dart::minus(e);
      toward_[p.value] = Dart::minus(s.first);
      away_[p.value] = Dart::plus(s.second);
      out_[p.value] = Dart::plus(s.first);
      toward_[q.value] = Dart::plus(s.second);
      away_[q.value] = Dart::minus(s.first);
      out_[q.value] = Dart::minus(s.second);
    }
  }

  /// Every old edge split twice, at a point near each end (§11.5.1 step 1, Remark 2): per
  /// old dart d a new vertex t(d) near origin(d); toward_[d] and away_[d] are its darts back
  /// to origin(d) and on along the edge, out_[d] the dart from origin(d) to t(d); middle_[e]
  /// is the edge t(e+) -> t(e-).
  void split_edges_twice() {
    middle_.assign(in_.dart_bound / 2, EdgeId{});
    for (EdgeId e : in_.edges) {
      const Dart p = Dart::plus(e), q = Dart::minus(e);
      const Split s = split(e, points_.dart, p.value);
      const Split t = split(s.second, points_.dart, q.value);
      toward_[p.value] = Dart::minus(s.first);
      away_[p.value] = Dart::plus(t.first);
      out_[p.value] = Dart::plus(s.first);
      toward_[q.value] = Dart::plus(t.second);
      away_[q.value] = Dart::minus(t.first);
      out_[q.value] = Dart::minus(t.second);
      middle_[e.value] = t.first;
    }
  }

  /// The face polygon of every old face (§11.5.1 step 1.3): an edge from the new vertex on
  /// each dart x to the one on phi(x), inside the face. At the vertex on x the polygon's
  /// darts sit right after toward_[x], the one to phi^-1(x)'s vertex first.
  void face_polygons() {
    for (std::size_t f = 0; f < in_.face_count(); ++f) {
      const auto darts = in_.face(f);
      Dart previous;  // the last polygon edge's dart at the current vertex
      for (std::size_t n = 0; n < darts.size(); ++n) {
        const Dart x = darts[n], y = darts[(n + 1) % darts.size()];
        const Corner c1 = n == 0 ? Corner::after(toward_[x.value]) : Corner::after(previous);
        const EdgeId g = edge(c1, Corner::after(toward_[y.value]));
        previous = Dart::minus(g);
      }
    }
  }

  /// The vertex polygon of every old vertex (§11.5.1 step 2): for consecutive darts d, d'
  /// of its rotation an edge from t(d) to t(d'), in the face between them: after away_[d]
  /// at t(d), after toward_[d'] at t(d').
  void vertex_polygons() {
    for (VertexId v : in_.vertices) {
      const Dart first = rs_before_first_[v.value];
      Dart d = first;
      do {
        const Dart n = old_next(d);
        edge(Corner::after(away_[d.value]), Corner::after(toward_[n.value]));
        d = n;
      } while (d != first);
    }
  }

  /// Removes the old vertices and the edges from them to the new vertices (out_), as §11.5.1
  /// step 3: each edge deleted, then the vertex, a point-sphere by then.
  void remove_old_vertices() {
    for (Dart d : in_.face_darts) m_.delete_edge(out_[d.value].edge());
    for (VertexId v : in_.vertices) m_.delete_vertex(v);
  }

  /// A vertex at each face's face point joined to the corner of each of its darts: a
  /// corner's position is `corner(x)` (evaluated at insertion). At the new vertex the spokes
  /// are in phi^-1 order; spoke_[x] is the spoke's dart at the new vertex.
  template <class CornerOf>
  void face_points(CornerOf&& corner) {
    spoke_.assign(in_.dart_bound, Dart{});
    for (std::size_t f = 0; f < in_.face_count(); ++f) {
      const auto darts = in_.face(f);
      const VertexId c = vertex(points_.face, f);
      for (std::size_t n = 0; n < darts.size(); ++n) {
        const Dart x = darts[n];
        const Corner at_c = n == 0 ? Corner::at_vertex(c) : Corner::after(spoke_[darts[0].value]);
        spoke_[x.value] = Dart::minus(edge(corner(x), at_c));
      }
    }
  }

  /// kis: face points joined to every corner (the corner of dart x: after prev(x)).
  void kis() {
    face_points([&](Dart x) { return Corner::after(rs().prev(x)); });
  }

  /// After kis: every old edge removed and replaced by the edge between the face points on
  /// its two sides (the flip of sqrt3, the dual's edge).
  void flip_old_edges() {
    for (EdgeId e : in_.edges) m_.delete_edge(e);
    for (EdgeId e : in_.edges) {
      const Dart d = Dart::plus(e), r = Dart::minus(e);
      edge(Corner::after(spoke_[in_.phi[d.value]]), Corner::after(spoke_[in_.phi[r.value]]));
    }
  }

  // ---- the schemes ----------------------------------------------------------------------

  void dual() {
    kis();
    flip_old_edges();
    for (Dart d : in_.face_darts) m_.delete_edge(spoke_[d.value].edge());
    for (VertexId v : in_.vertices) m_.delete_vertex(v);
  }

  void sqrt3() {
    kis();
    flip_old_edges();
    move_old_vertices();
  }

  void mid_edge() {
    split_edges_once();
    face_polygons();
    remove_old_vertices();
  }

  void loop() {
    split_edges_once();
    face_polygons();
    move_old_vertices();
  }

  void catmull_clark() {
    split_edges_once();
    face_points([&](Dart x) { return Corner::after(toward_[x.value]); });
    move_old_vertices();
  }

  /// The old rotation successor, from the old face successors: next(d) = phi(rev(d)).
  [[nodiscard]] Dart old_next(Dart d) const { return Dart{in_.phi[d.rev().value]}; }

  /// A dart at each old vertex, read before the program changes the rotations.
  void remember_rotations() {
    rs_before_first_.assign(rs().vertex_id_bound(), Dart{});
    for (VertexId v : in_.vertices) rs_before_first_[v.value] = rs().first_dart(v);
  }

  void vertex_truncation() {
    remember_rotations();
    split_edges_twice();
    vertex_polygons();
    remove_old_vertices();
  }

  void doo_sabin() {
    remember_rotations();
    split_edges_twice();
    face_polygons();
    vertex_polygons();
    for (EdgeId e : in_.edges) m_.delete_edge(middle_[e.value]);
    remove_old_vertices();
  }

  /// §11.5.2: per old face CREATEFACEMANIFOLD of its corner points (a two-sided polygon whose
  /// front face is the new face), then per old dart d the edge between the back corners of
  /// the corner points of d and next(d); the old mesh, kept intact until then, is removed.
  /// The back corner of a corner point is split by the first edge inserted there; the second
  /// goes into the half next to the polygon edge of the same side (the reading guide's
  /// "back corner" defect): the edge to next(d)'s point right after the polygon edge to
  /// phi(d)'s, the one to prev(d)'s right before the polygon edge to phi^-1(d)'s.
  void doo_sabin_2() {
    remember_rotations();
    to_next_.assign(in_.dart_bound, Dart{});  // at c(x): the polygon dart to c(phi x)
    to_prev_.assign(in_.dart_bound, Dart{});  // at c(x): the polygon dart to c(phi^-1 x)
    corner_point_.assign(in_.dart_bound, VertexId{});
    for (std::size_t f = 0; f < in_.face_count(); ++f) {
      const auto darts = in_.face(f);
      for (Dart x : darts) corner_point_[x.value] = vertex(points_.dart, x.value);
      const std::size_t n = darts.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Dart x = darts[i], y = darts[(i + 1) % n];
        const Corner cx =
            i == 0 ? Corner::at_vertex(corner_point_[x.value]) : Corner::after(to_prev_[x.value]);
        // c(y) is isolated until the last edge, which closes the polygon at g_0's dart
        const Corner cy = i + 1 < n || n == 1 ? Corner::at_vertex(corner_point_[y.value])
                                              : Corner::after(to_next_[y.value]);
        const EdgeId g = edge(cx, cy);
        to_next_[x.value] = Dart::plus(g);
        to_prev_[y.value] = Dart::minus(g);
      }
    }
    for (Dart x : in_.face_darts) {
      const Dart y = old_next(x);
      edge(Corner::after(to_next_[x.value]), Corner::after(rs().prev(to_prev_[y.value])));
    }
    for (EdgeId e : in_.edges) m_.delete_edge(e);
    for (VertexId v : in_.vertices) m_.delete_vertex(v);
  }

  M& m_;
  SchemeInput in_;
  Positions* pos_;
  SchemePoints points_;
  std::vector<Dart> toward_, away_, out_, spoke_, to_next_, to_prev_;
  std::vector<EdgeId> middle_;
  std::vector<VertexId> corner_point_;
  std::vector<Dart> rs_before_first_;
};

}  // namespace detail

/// Applies one level of `kind` to `mesh` (Mesh<P>, CheckedMesh<P> or Lockstep) by its
/// program of minimal operators. Throws SchemeDomainError, before any change, when the mesh
/// is outside the scheme's domain. `pos` (optional) holds a position per vertex id and
/// receives the new vertices' positions. Ids: the old vertices and edges a scheme removes
/// stay dead; Mesh::compact() numbers the result densely. O(V + E) operators.
template <class M>
void apply_scheme(M& mesh, SchemeKind kind, Positions* pos = nullptr,
                  const SchemeOptions& options = {}) {
  require_scheme_domain(rotations_of_mesh(mesh), kind);
  detail::SchemeRun<M> run(mesh, kind, pos, options);
  run.run(kind);
}

}  // namespace topofuzz
