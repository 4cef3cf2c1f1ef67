// Composite operators: each one defined once as a program of the four minimal operators
// (CREATEVERTEX, DELETEVERTEX, INSERTEDGE, DELETEEDGE), with its operands, its preconditions
// (the reference domain, wider than any library's), the ids it removes and creates, and a
// prediction of what it does to the surface that is computed independently of the program
// (docs/composites.md has the catalog with worked examples).
//
// A composite statement in .ops version 2 (`split_edge 3`, `create_pipe 0+ 7-`) means
// exactly its expansion: the ids it creates are the ids that program creates, in order.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "topofuzz/kernel/holes.hpp"
#include "topofuzz/kernel/rotation_system.hpp"
#include "topofuzz/kernel/script.hpp"

namespace topofuzz {

/// The catalog, in the order of docs/composites.md.
enum class CompositeKind : std::uint8_t {
  split_face,            ///< c1 c2: INSERTEDGE between two corners of one face
  join_face,             ///< e: DELETEEDGE of an edge between two different faces
  split_edge,            ///< e: a new vertex of valence 2 inside edge e
  collapse_edge,         ///< d: contracts d's edge; origin(d) stays, target(d) goes
  flip_edge,             ///< e: turns e one step forward along both of its faces
  add_center_vertex,     ///< d: a new vertex joined to every corner of d's face
  remove_center_vertex,  ///< v: v and its edges removed, the faces around v merged
  triangulate_face,      ///< d: a fan of chords from origin(d) across d's face
  create_pipe,           ///< d1 d2: a tube of quadrilaterals between two faces of one degree
  contract_edge,         ///< d: collapse_edge, then each 2-gon it makes merged away
  split_vertex,   ///< d1 d2: darts into one vertex; a new vertex takes the darts after d1 up to d2
  join_loop,      ///< d1 d2: the faces of d1 and d2 glued edge to edge; d2's side goes
  split_loop,     ///< d1 d2 d3: the surface cut along the 3-cycle d1 d2 d3, both sides sealed
  cut,            ///< d: the ring of quadrilaterals through d's edge cut off (CREATEPIPE undone)
  contract_face,  ///< d: the face of d and its edges shrunk to origin(d)
  split_edge_and_faces,  ///< e: split_edge, then each face beside it (not a hole) cut from the new
                         ///< vertex
  vertex_split,  ///< d1 d2: split_vertex, then the faces of d1 and d2 cut: a triangle each side
  // ---- holes (borders): faces flagged as holes, kernel/holes.hpp ----
  make_hole,                      ///< d: the face of d becomes a hole
  fill_hole,                      ///< d: the hole of d becomes a face
  remove_face,                    ///< d: make_hole, then edges with a hole on both sides go
  add_face_to_border,             ///< d1 d2: an edge across a hole; the part of d2 a face
  add_vertex_and_face_to_border,  ///< d1 d2: a vertex in a hole joined to two corners
  remove_edge_and_faces,          ///< e: remove_face on each side of e that is no hole
  remove_vertex_and_faces,        ///< v: remove_face on each face at v that is no hole
};

inline constexpr std::size_t kCompositeKinds = 24;

/// What an operand names, as written in .ops: an edge `k`, a dart `k+` / `k-`, a corner
/// (`k+` / `k-`: the corner after that dart, or `v<i>`: an isolated vertex), a vertex `v<i>`.
enum class OperandKind : std::uint8_t { edge, dart, corner, vertex };

/// One operand of a composite statement.
struct Operand {
  OperandKind kind = OperandKind::edge;
  Index value = kNoIndex;  ///< edge id, dart id or vertex id (a corner: dart or vertex id)
  bool at_vertex = false;  ///< a corner written `v<i>`
  bool operator==(const Operand&) const = default;

  [[nodiscard]] static Operand edge(EdgeId e) { return {OperandKind::edge, e.value, false}; }
  [[nodiscard]] static Operand dart(Dart d) { return {OperandKind::dart, d.value, false}; }
  [[nodiscard]] static Operand vertex(VertexId v) { return {OperandKind::vertex, v.value, true}; }
  [[nodiscard]] static Operand corner(Corner c) {
    return c.is_vertex() ? Operand{OperandKind::corner, c.vertex().value, true}
                         : Operand{OperandKind::corner, c.dart().value, false};
  }
  [[nodiscard]] EdgeId as_edge() const { return EdgeId{value}; }
  [[nodiscard]] Dart as_dart() const { return Dart{value}; }
  [[nodiscard]] VertexId as_vertex() const { return VertexId{value}; }
  [[nodiscard]] Corner as_corner() const {
    return at_vertex ? Corner::at_vertex(VertexId{value}) : Corner::after(Dart{value});
  }
};

/// A composite operator with its operands.
struct CompositeOp {
  CompositeKind kind = CompositeKind::split_face;
  std::array<Operand, 3> args{};  ///< the catalog's operands; the ones past its arity unset
  bool operator==(const CompositeOp&) const = default;
};

/// One catalog entry.
struct CompositeSpec {
  CompositeKind kind;
  std::string_view name;      ///< the .ops word
  std::string_view operands;  ///< "e", "d", "v", "c c", "d d", "d d d": one letter per operand
  std::string_view book;      ///< where the book derives it
  std::string_view summary;   ///< one line
  bool total;                 ///< defined for every operand that names a live element
  /// The operand kinds, from `operands`.
  [[nodiscard]] std::size_t arity() const { return (operands.size() + 1) / 2; }
  [[nodiscard]] OperandKind operand(std::size_t i) const;
};

/// Every entry, in CompositeKind order.
[[nodiscard]] std::span<const CompositeSpec> composite_catalog();
[[nodiscard]] const CompositeSpec& spec_of(CompositeKind kind);
/// The entry named `word` (`split_edge`), if any.
[[nodiscard]] const CompositeSpec* find_composite(std::string_view word);

/// The .ops statement, e.g. `split_edge 3`, `split_face 0+ v2`.
[[nodiscard]] std::string to_string(const CompositeOp& op);

/// A change of hole flags inside a composite's program: before operator `at` of the program
/// (at == its size: after the last one), the face of `dart` is marked (hole) or unmarked. In
/// .ops version 2 it reads `H dart` / `U dart`.
struct HoleMark {
  std::size_t at = 0;
  Dart dart;
  bool hole = true;
  bool operator==(const HoleMark&) const = default;
};

/// A composite's program on a surface with holes: its minimal operators and the hole marks
/// between them. The operators carry the flags by the kernel's rules (kernel/holes.hpp); the
/// marks then give every face the flag the composite defines (its prediction: a face it makes
/// takes the flag of the faces it comes from, or the one the operator sets, as make_hole's),
/// where the rules alone would give another.
struct Expansion {
  Script ops;
  std::vector<HoleMark> marks;
};

/// Runs `program` on a mesh: before its i-th operator (and after the last) the marks at i set
/// their faces' flags in `holes` on `rotations()`, the mesh's current rotation system; each
/// operator goes to `apply_one(op)` (holes.apply(mesh, op) carries the flags by the kernel's
/// rules). Every engine that applies a composite's program runs it through here.
template <class Rotations, class ApplyOne>
void run_program(const Expansion& program, HoleFlags& holes, Rotations&& rotations,
                 ApplyOne&& apply_one) {
  std::size_t mark = 0;
  for (std::size_t i = 0; i <= program.ops.size(); ++i) {
    for (; mark < program.marks.size() && program.marks[mark].at == i; ++mark)
      holes.set_face(rotations(), program.marks[mark].dart, program.marks[mark].hole);
    if (i < program.ops.size()) apply_one(program.ops[i]);
  }
}

/// The program of `op` on `rs` whose hole flags are `holes`. Throws as expand() below; the
/// preconditions that name holes (fill_hole: the face is a hole) read `holes`.
/// Cost: as expand(), plus O(size of the mesh) to place the marks when some face is a hole.
[[nodiscard]] Expansion expand(const RotationSystem& rs, const CompositeOp& op,
                               const HoleFlags& holes);

/// The minimal-operator program of `op` on `rs`, which has no holes; a composite that makes
/// one (make_hole, remove_face, …) throws `precondition_failed`, as a script of minimal
/// operators cannot hold a hole flag. Throws TopologyError when an operand names
/// no live element (the kernel's codes) or a precondition fails (`precondition_failed`, the
/// message naming the composite and the reason; the caller names the statement, as for a
/// kernel error); nothing is applied here.
/// Cost: O(size of the mesh) for a scratch copy plus the program's own operators.
[[nodiscard]] Script expand(const RotationSystem& rs, const CompositeOp& op);

/// A face as the cyclic sequence of the vertices its darts leave (a point-sphere: its vertex
/// alone, `point_sphere` set). Rotated so that the sequence is lexicographically smallest.
struct VertexCycle {
  std::vector<Index> vertices;
  bool point_sphere = false;
  bool hole = false;  ///< the face is a hole (kernel/holes.hpp); never for a point-sphere
  auto operator<=>(const VertexCycle&) const = default;
};
/// The canonical form of the cycle `vertices` (any rotation of it gives the same).
[[nodiscard]] VertexCycle vertex_cycle(std::vector<Index> vertices, bool point_sphere = false);
/// Every face of `rs` as a vertex cycle, sorted (a multiset), with its hole flag from `holes`.
[[nodiscard]] std::vector<VertexCycle> vertex_cycles(const RotationSystem& rs,
                                                     const HoleFlags& holes = HoleFlags{});

/// What a composite does, computed from the state before it and independently of its program:
/// the change of every count, the ids it removes, how many live vertices and edges it adds,
/// and the faces it replaces (given by a dart on each) with the faces it makes (as vertex
/// cycles). Every other face keeps its vertex cycle, each vertex of `renamed` read as its pair.
struct CompositePrediction {
  long dv = 0, de = 0, df = 0, dc = 0, dg = 0;
  std::vector<EdgeId> removed_edges;             ///< live before, dead after
  std::vector<VertexId> removed_vertices;        ///< live before, dead after
  std::size_t new_vertices = 0, new_edges = 0;   ///< live after, with ids above the old bounds
  std::vector<Dart> replaced_faces;              ///< one dart per face that is replaced
  std::vector<VertexId> replaced_point_spheres;  ///< point-sphere faces that are replaced
  std::vector<VertexCycle> made_faces;           ///< the faces that replace them
  /// Vertices that are merged into others (from, to): collapse_edge target(d) into origin(d).
  std::vector<std::pair<VertexId, VertexId>> renamed;
  /// The new vertices' ids, in order, are old vertex_id_bound(), +1, …: made_faces name them so.
};

/// Every face after a composite as its prediction `p` (made on `before`, whose hole flags are
/// `holes`) says: the faces before with their flags, less the replaced ones, renamed, plus
/// the made ones; sorted (a multiset, as vertex_cycles() gives).
[[nodiscard]] std::vector<VertexCycle> predicted_faces(const RotationSystem& before,
                                                       const HoleFlags& holes,
                                                       const CompositePrediction& p);

/// The prediction for `op` on `rs` (whose preconditions hold: call after expand succeeded),
/// the made faces with the hole flags the composite gives them on a surface whose flags are
/// `holes`.
[[nodiscard]] CompositePrediction predict(const RotationSystem& rs, const CompositeOp& op,
                                          const HoleFlags& holes = HoleFlags{});

}  // namespace topofuzz
