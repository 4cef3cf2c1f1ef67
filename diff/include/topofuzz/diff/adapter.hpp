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

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "topofuzz/kernel/handles.hpp"

namespace topofuzz {
class RotationSystem;
}

namespace topofuzz::diff {

/// What a library can represent or do. The generator only produces operators whose features
/// (classify()) are all declared; the others are counted as "unsupported".
struct Capabilities {
  bool self_loops = true;        ///< an edge whose two ends are one vertex
  bool multi_edges = true;       ///< two edges between the same two vertices
  bool one_gons = true;          ///< a face bounded by a single half-edge
  bool two_gons = true;          ///< a face bounded by two half-edges
  bool merge_faces = true;       ///< INSERTEDGE across two faces (a handle or a join)
  bool same_face_delete = true;  ///< DELETEEDGE of an edge with one face on both sides
  bool delete_vertex = true;     ///< DELETEVERTEX
  // CREATEVERTEX makes a point-sphere (an isolated vertex with one face). Nothing can be
  // built with the minimal operators without it, so every adapter must represent one.
};

/// The outcome of one operator on the library.
struct Applied {
  bool done = true;    ///< false: this instance is outside the library's domain
  std::string route;   ///< how it was done, e.g. "Euler::split_face" or "low-level"
  std::string reason;  ///< when !done: why (the reference skips the operator too)

  static Applied by(std::string r) { return Applied{true, std::move(r), {}}; }
  static Applied outside(std::string why) { return Applied{false, {}, std::move(why)}; }
};

/// A library's half-edge structure in a neutral form, indices dense (deleted elements of the
/// library left out). Everything is -1 where nothing is named.
struct HalfEdgeView {
  static constexpr int kNone = -1;
  static constexpr int kBorder = -1;
  /// Per half-edge: the vertex it leaves, its successor on its face, its twin, its face
  /// (kBorder for a border half-edge).
  std::vector<int> origin, next, twin, face;
  /// Per vertex: an outgoing half-edge, kNone for an isolated vertex.
  std::vector<int> vertex_out;
  /// Per face: a half-edge on it.
  std::vector<int> face_halfedge;
  /// Per topofuzz dart id: the library half-edge that plays it (kNone: dead or unmapped).
  std::vector<int> dart_halfedge;
  /// Per topofuzz vertex id: the library vertex (kNone: dead or unmapped).
  std::vector<int> vertex_index;
  /// What the library itself reports (number_of_faces() and so on); -1 when unknown.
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

  // ---- the four operators, named by topofuzz ids ---------------------------------------
  /// CREATEVERTEX; `v` is the id the reference gave the new vertex.
  virtual Applied create_vertex(VertexId v) = 0;
  virtual Applied delete_vertex(VertexId v) = 0;
  /// INSERTEDGE with contracts §2 semantics; `e` is the new edge's id. A corner names a
  /// reference dart (the corner after it) or an isolated vertex.
  virtual Applied insert_edge(EdgeId e, Corner c1, Corner c2) = 0;
  virtual Applied delete_edge(EdgeId e) = 0;

  /// Conversion library → neutral form, with the id maps.
  [[nodiscard]] virtual HalfEdgeView view() const = 0;
  /// The library's own validity checkers on the current state (empty if it has none).
  [[nodiscard]] virtual std::vector<LibraryVerdict> verdicts() const { return {}; }
  /// One of the library's checkers by name (benchmarks time a single checker); the default
  /// runs them all and picks it.
  [[nodiscard]] virtual std::optional<LibraryVerdict> verdict(const std::string& check) const {
    for (LibraryVerdict& v : verdicts())
      if (v.check == check) return v;
    return std::nullopt;
  }
  /// Makes the library hold `raw` (which may be corrupt) and runs its checkers. May crash or
  /// hang on a corrupt structure: the engine calls it in a forked worker.
  [[nodiscard]] virtual RawJudgement judge(const HalfEdgeView& raw) const {
    (void)raw;
    return RawJudgement{false, "this adapter does not load raw structures", {}};
  }
};

/// Makes a fresh adapter (one per worker process).
using AdapterFactory = std::function<std::unique_ptr<Adapter>()>;

}  // namespace topofuzz::diff
