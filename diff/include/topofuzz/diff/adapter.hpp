// The adapter API: what a mesh library implements so topofuzz can drive it with the same
// operator sequences as the reference kernel and compare the two after every step.
//
// Why an abstract class and not a concept: adapters are chosen at run time by name
// (`topofuzz diff --against cgal,openmesh`), live in their own libraries (CGAL stays in one
// translation unit), and a third-party adapter is compiled against the installed package
// without recompiling the engine. One virtual call per operator is noise next to the
// comparison that follows it.
//
// The engine owns the reference mesh. For every operator it first checks the adapter's
// declared capabilities against what the operator would do (classify(), campaign.hpp), then
// calls the adapter, then compares view() with the reference. An adapter translates ids:
// the engine names vertices, edges and corners by their topofuzz ids (contracts §1), and
// the adapter keeps a map from those ids to its own handles.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "topofuzz/composite/composite.hpp"
#include "topofuzz/kernel/handles.hpp"

namespace topofuzz {
class RotationSystem;
}

namespace topofuzz::diff {

/// What a library can represent or do: one flag per distinguishable feature of an operator
/// instance (docs/adapter-contract.md). The generator draws only instances whose features
/// (classify()) are all declared; the others are counted, per flag, as "unsupported". An
/// instance the adapter cannot do after all may still be declined (Applied::outside): the
/// reference skips it too and the sequence goes on.
struct Capabilities {
  // what the library can hold
  bool self_loops = true;   ///< an edge whose two ends are one vertex
  bool multi_edges = true;  ///< two edges between the same two vertices
  bool one_gons = true;     ///< a face bounded by a single half-edge
  bool two_gons = true;     ///< a face bounded by two half-edges
  // INSERTEDGE instances
  bool same_corner = true;          ///< both ends in one corner (the same gap, or `v<i> v<i>`)
  bool point_sphere_corner = true;  ///< an end on a point-sphere (a corner `v<i>`)
  bool merge_faces = true;          ///< across two different faces (a handle or a join)
  bool handles = true;              ///< across two faces of one component: genus + 1
  bool join_components = true;      ///< across two components: C - 1
  // DELETEEDGE instances
  bool same_face_delete = true;        ///< of an edge with one face on both sides
  bool delete_bridge = true;           ///< … whose removal disconnects its component
  bool delete_handle = true;           ///< … whose removal lowers the genus
  bool delete_self_loop = true;        ///< of a self-loop
  bool delete_to_point_sphere = true;  ///< that leaves an end without edges (a point-sphere)
  // DELETEVERTEX
  bool delete_vertex = true;  ///< DELETEVERTEX
  // Borders: the library holds border half-edges and implements load_with_holes(). Not an
  // operator feature: the native lockstep starts sequences from open meshes only for such an
  // adapter (off by default, so an adapter of closed surfaces needs no change).
  bool borders = false;
  // Triangle meshes only (OpenMesh's TriMesh): the native lockstep starts such an adapter
  // from the start meshes whose faces are all triangles (holes of any length), and its
  // documented domain asks every face of a result to be a triangle. `diff` and `exhaust`,
  // whose minimal operators make faces of any length, do not take it.
  bool triangles_only = false;
  // CREATEVERTEX makes a point-sphere (an isolated vertex with one face). Nothing can be
  // built with the minimal operators without it, so every adapter must represent one.
};

/// The outcome of one operator on the library.
struct Applied {
  bool done = true;    ///< false: this instance is outside the library's domain
  std::string route;   ///< how it was done, e.g. "Euler::split_face" or "low-level"
  std::string reason;  ///< when !done: why (the reference skips the operator too)
  /// A second library call made after the operator, in the same step (CGAL's
  /// `collect_garbage()`, say): counted with the routes, not part of a finding's signature.
  std::string then;

  static Applied by(std::string r) { return Applied{true, std::move(r), {}, {}}; }
  static Applied outside(std::string why) { return Applied{false, {}, std::move(why), {}}; }
};

/// A library's half-edge structure in a neutral form, indices dense (deleted elements of the
/// library left out). Everything is kNone (-1) where nothing is named. The full contract,
/// field by field, is docs/adapter-contract.md.
struct HalfEdgeView {
  static constexpr int kNone = -1;
  static constexpr int kBorder = -1;
  /// A face index the library holds but that names no live face (a dangling face pointer);
  /// any value outside [kBorder, faces) is reported the same way.
  static constexpr int kDeadFace = -2;
  /// Per half-edge: the vertex it leaves, its successor on its face, its twin, its face
  /// (kBorder for a border half-edge).
  std::vector<int> origin, next, twin, face;
  /// Per vertex: an outgoing half-edge, kNone for an isolated vertex (a point-sphere).
  std::vector<int> vertex_out;
  /// Per face the library stores: a half-edge on it. A library that stores a face for each
  /// point-sphere lists it here with kNone (a face without half-edges); one that does not,
  /// does not. Either way every point-sphere counts as one face of the surface.
  std::vector<int> face_halfedge;
  /// Optional (empty when the library does not store point-sphere faces): per vertex, the
  /// face of its point-sphere (an index with face_halfedge == kNone), kNone for others.
  std::vector<int> point_sphere_face;
  /// Per topofuzz dart id: the library half-edge that plays it (kNone: dead or unmapped).
  std::vector<int> dart_halfedge;
  /// Per topofuzz vertex id: the library vertex (kNone: dead or unmapped).
  std::vector<int> vertex_index;
  /// What the library itself reports (number_of_faces() and so on), compared with what the
  /// view lists (vertex_out.size(), origin.size() / 2, face_halfedge.size()); -1: unknown.
  long reported_vertices = -1, reported_edges = -1, reported_faces = -1;
};

/// A corner-based structure (a DLFL, a corner table, a quad-edge with corner records) in a
/// neutral form: what such a library stores, so stale entries of its own lists are visible.
/// Corner c at vertex v is a gap between two consecutive edge-ends at v; the boundary of
/// its face arrives at c along one edge and leaves along the next one, corner_edge[c].
/// docs/adapter-contract.md has the whole contract and a worked example.
struct CornerView {
  static constexpr int kNone = -1;
  /// Per library vertex: its corners in counter-clockwise order, as the library keeps them
  /// (a point-sphere: its one corner, whose corner_edge is kNone).
  std::vector<std::vector<int>> vertex_corners;
  /// Per corner: its vertex; its face (kNone when the library stores none, as for a
  /// point-sphere); the edge along which its face's boundary leaves it; which end of that
  /// edge (0 or 1) is at this corner. Edges are numbered 0 … edges-1.
  std::vector<int> corner_vertex, corner_face, corner_edge, corner_end;
  /// Optional (empty when not stored): per corner, the next corner along its face.
  std::vector<int> corner_next;
  /// Per library face: a corner on it.
  std::vector<int> face_corner;
  int edges = 0;
  /// Per topofuzz dart id: the corner after that dart (contracts: the gap between d and
  /// next(d)), kNone when dead. Per topofuzz vertex id: the library vertex.
  std::vector<int> dart_corner, vertex_index;
  long reported_vertices = -1, reported_edges = -1, reported_faces = -1;
};

/// A library's own validity checker on one state.
struct LibraryVerdict {
  std::string check;  ///< e.g. "CGAL::is_valid_polygon_mesh"
  bool valid = true;
  std::string message;  ///< what it printed or why, when invalid
};

/// The library's verdicts on a raw structure it was made to hold (judge()).
struct RawJudgement {
  bool representable = true;  ///< false: the library cannot hold this structure at all
  std::string why_not;        ///< when !representable
  std::vector<LibraryVerdict> verdicts;
};

/// A reference state as the native lockstep shows it to an adapter: the rotation system and its
/// hole flags. A hole is a border loop of the library (docs/conventions.md, "Holes"): its darts
/// are border half-edges, and the library stores no face for it.
struct Surface {
  const RotationSystem& rs;
  const HoleFlags& holes;
  [[nodiscard]] bool hole(Dart d) const { return holes.is_hole(d); }
};

/// A composite operator (composite/composite.hpp) that the library implements with a function
/// of its own, which the native lockstep (native.hpp) calls instead of the four operators.
struct NativeOperator {
  CompositeKind kind;
  std::string route;  ///< the library's function, e.g. "CGAL::Euler::split_edge"
};

/// A polygon soup as a library's face-by-face builder or file reader gets it (docs/builders.md):
/// vertex i at positions[i], every face a list of vertex indices (which may be out of range or
/// repeat, when the soup is meant to be broken).
struct PolygonSoup {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::vector<long long>> faces;
  std::string off_path;  ///< the same soup as an OFF file, for the readers
};

/// One way the library builds a mesh from a soup.
struct SoupBuilder {
  std::string name;  ///< e.g. "Surface_mesh::add_face", "OpenMesh::IO::read_mesh (OFF)"
  bool reads_file =
      false;  ///< a file reader (reads PolygonSoup::off_path) or a face-by-face builder
};

/// What a builder made of a soup.
struct SoupBuild {
  /// A face-by-face builder: per face of the soup, in order, whether the library made it (it
  /// adds the soup's vertices first, in order, so its vertex i is the soup's vertex i).
  std::vector<bool> added;
  bool read = true;   ///< a reader: whether it reported success
  HalfEdgeView mesh;  ///< what the library holds afterwards (the id maps empty)
  std::vector<LibraryVerdict> verdicts;
  /// subdivide(): the seconds the library's method took (the build, the view and the verdicts
  /// left out), for the benchmarks.
  double seconds = 0;
};

/// One of a library's subdivision methods and the topofuzz scheme (schemes/, docs/schemes.md)
/// whose connectivity its result must have.
struct SubdivisionMethod {
  std::string
      name;  ///< the library's function, e.g. "CGAL::Subdivision_method_3::Loop_subdivision"
  std::string scheme;  ///< the scheme's name, e.g. "loop"
};

/// One mesh library under test.
class Adapter {
 public:
  virtual ~Adapter() = default;

  /// Short name used on the command line and in findings: "cgal", "openmesh".
  [[nodiscard]] virtual std::string name() const = 0;
  /// Library and version, e.g. "CGAL 5.5.1".
  [[nodiscard]] virtual std::string version() const = 0;
  [[nodiscard]] virtual Capabilities capabilities() const = 0;

  /// Empties the mesh and every id map.
  virtual void clear() = 0;
  /// Conversion topofuzz → library: replaces the mesh by `rs` (point-spheres become isolated
  /// vertices, every face a face); dart d maps to a half-edge, vertex v to a vertex.
  virtual void load(const RotationSystem& rs) = 0;
  /// The same for a surface with holes: every dart on a hole face becomes a border half-edge
  /// and the hole no face. The default loads a surface without holes and throws
  /// std::invalid_argument for one with holes.
  virtual void load_with_holes(const RotationSystem& rs, const HoleFlags& holes);

  // ---- the four operators, named by topofuzz ids ---------------------------------------
  /// CREATEVERTEX; `v` is the id the reference gave the new vertex.
  virtual Applied create_vertex(VertexId v) = 0;
  virtual Applied delete_vertex(VertexId v) = 0;
  /// INSERTEDGE with contracts §2 semantics; `e` is the new edge's id. A corner names a
  /// reference dart (the corner after it) or an isolated vertex.
  virtual Applied insert_edge(EdgeId e, Corner c1, Corner c2) = 0;
  virtual Applied delete_edge(EdgeId e) = 0;
  /// The library's own reclamation of deleted elements, for long runs (the benchmarks call
  /// it now and then, as a long-lived application would): OpenMesh's garbage_collection(),
  /// its id maps remapped. The default does nothing (a library that recycles as it goes, as
  /// Surface_mesh does, needs none). The surface and every id stay the same.
  virtual void collect_garbage() {}

  /// Conversion library → neutral form, with the id maps. A half-edge library implements
  /// this; a corner-based one implements corner_view() instead (the engine then derives the
  /// half-edge view from it).
  [[nodiscard]] virtual HalfEdgeView view() const;
  /// A corner-based library's own lists (nullopt: the adapter gives view() instead). When
  /// given, the engine checks the corner lists themselves and compares their half-edge form.
  [[nodiscard]] virtual std::optional<CornerView> corner_view() const { return std::nullopt; }
  /// The library's own validity checkers on the current state (empty if it has none).
  [[nodiscard]] virtual std::vector<LibraryVerdict> verdicts() const { return {}; }
  /// One of the library's checkers by name (benchmarks time a single checker); the default
  /// runs them all and picks it.
  [[nodiscard]] virtual std::optional<LibraryVerdict> verdict(const std::string& check) const {
    for (LibraryVerdict& v : verdicts())
      if (v.check == check) return v;
    return std::nullopt;
  }
  // ---- the library's own composite operators (docs/adapter-contract.md, "Native operators")
  /// The composite operators this adapter drives with the library's own functions.
  [[nodiscard]] virtual std::vector<NativeOperator> native_operators() const { return {}; }
  /// What puts the surface `rs` (with `holes` as borders) outside the kind of mesh the library
  /// documents ("" when it holds such a mesh): a native program's start must be inside it, as
  /// every step's result is (native_precondition). The default: any surface.
  [[nodiscard]] virtual std::string surface_problem(const RotationSystem& rs,
                                                    const HoleFlags& holes) const {
    (void)rs;
    (void)holes;
    return "";
  }
  /// Whether `op`, whose reference preconditions hold on `before` and which takes the
  /// reference to `after`, is inside the library's documented domain: its function's
  /// preconditions on `before`, and the kind of mesh the library holds for `after` (no
  /// parallel edges in a CGAL HalfedgeGraph, say), holes being the library's borders. "" when it
  /// is, else the documented rule it breaks (the adapter quotes the documentation). apply_native()
  /// is called only inside.
  [[nodiscard]] virtual std::string native_precondition(const Surface& before,
                                                        const CompositeOp& op,
                                                        const Surface& after) const {
    (void)before;
    (void)op;
    (void)after;
    return "not a native operator of this adapter";
  }
  /// Applies `op` with the library's own function. `before` and `after` are the reference
  /// around it; the adapter then maps the ids the operator made and renamed (IdMaps::rebind).
  virtual Applied apply_native(const CompositeOp& op, const Surface& before, const Surface& after) {
    (void)op;
    (void)before;
    (void)after;
    return Applied::outside("not a native operator of this adapter");
  }

  // ---- benchmarks of the library's own operators (bench/bench_native.cpp) --------------
  /// One round of a benchmark workload on the mesh load() made, with the library's own
  /// functions; each call of the returned function applies it, and every round gives the
  /// surface back up to a renaming (bench/README.md, "Native operators"):
  /// - "split_collapse": split the edge of dart `a`, then join the new vertex back;
  /// - "split_vertex_join": split the vertex that darts `a` and `b` enter (the half-edges after
  ///   `a` up to `b` to the new vertex), then join the two vertices back;
  /// - "flip_flip": flip the edge of dart `a` twice.
  /// An empty function: the adapter does not offer that workload. The id maps do not follow the
  /// rounds: load() again before any other call.
  [[nodiscard]] virtual std::function<void()> native_round(const std::string& workload, Dart a,
                                                           Dart b) {
    (void)workload;
    (void)a;
    (void)b;
    return {};
  }

  // ---- the library's builders and readers (docs/builders.md) ---------------------------
  [[nodiscard]] virtual std::vector<SoupBuilder> soup_builders() const { return {}; }
  /// The builder's documented preconditions on `soup` ("" when they hold, else the rule it
  /// breaks, quoted): the campaign gives it soups outside them too, where only a crash counts.
  /// `strict_problem` is the strict reader's first problem with the soup (formats/manifold.hpp:
  /// "non_manifold_edge", …), "" when it reads a 2-manifold with boundary.
  [[nodiscard]] virtual std::string soup_precondition(const std::string& builder,
                                                      const PolygonSoup& soup,
                                                      const std::string& strict_problem) const {
    (void)builder;
    (void)soup;
    (void)strict_problem;
    return "";
  }
  /// Builds a fresh mesh from `soup` with `builder`; the adapter's own mesh is not touched.
  /// May crash on a soup outside the preconditions: the engine calls it in a forked worker.
  virtual SoupBuild build_soup(const std::string& builder, const PolygonSoup& soup) {
    (void)soup;
    throw std::invalid_argument("this adapter has no builder " + builder);
  }

  // ---- the library's subdivision methods (docs/schemes.md, "The libraries") ------------
  [[nodiscard]] virtual std::vector<SubdivisionMethod> subdivision_methods() const { return {}; }
  /// The method's documented domain on `soup`, a closed polygon mesh ("" inside, else the rule
  /// it breaks, quoted from the library's documentation). The comparison runs outside too,
  /// and reports there only what the library does, as an observation.
  [[nodiscard]] virtual std::string subdivision_precondition(const std::string& method,
                                                             const PolygonSoup& soup) const {
    (void)method;
    (void)soup;
    return "";
  }
  /// Builds a fresh mesh from `soup` face by face, applies `method` `levels` times, and gives
  /// what the library then holds (id maps empty) with its checkers' verdicts. May crash: the
  /// engine calls it in a forked worker.
  virtual SoupBuild subdivide(const std::string& method, const PolygonSoup& soup, unsigned levels) {
    (void)soup;
    (void)levels;
    throw std::invalid_argument("this adapter has no subdivision method " + method);
  }

  /// Makes the library hold `raw` (which may be corrupt) and runs its checkers. May crash or
  /// hang on a corrupt structure: the engine calls it in a forked worker.
  [[nodiscard]] virtual RawJudgement judge(const HalfEdgeView& raw) const {
    (void)raw;
    return RawJudgement{false, "this adapter does not load raw structures", {}};
  }
};

/// Makes a fresh adapter (one per worker process).
/// An adapter of `topofuzz native` only, for a library that cannot hold what the minimal
/// operators make (an isolated vertex, say): the four are declined with `why`, so `diff` and
/// `exhaust` skip every sequence on it.
class NativeOnlyAdapter : public Adapter {
 public:
  explicit NativeOnlyAdapter(std::string why) : why_(std::move(why)) {}
  Applied create_vertex(VertexId) override { return Applied::outside(why_); }
  Applied delete_vertex(VertexId) override { return Applied::outside(why_); }
  Applied insert_edge(EdgeId, Corner, Corner) override { return Applied::outside(why_); }
  Applied delete_edge(EdgeId) override { return Applied::outside(why_); }

 private:
  std::string why_;
};

using AdapterFactory = std::function<std::unique_ptr<Adapter>()>;

}  // namespace topofuzz::diff
