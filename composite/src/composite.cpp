#include "topofuzz/composite/composite.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>

#include "topofuzz/kernel/error.hpp"
#include "topofuzz/kernel/implicit_faces.hpp"
#include "topofuzz/kernel/mesh.hpp"
#include "topofuzz/kernel/mutation.hpp"
#include "topofuzz/kernel/queries.hpp"

namespace topofuzz {

namespace {

constexpr CompositeSpec kCatalog[] = {
    {CompositeKind::split_face, "split_face", "c c",
     "§5.2 (INSERTEDGE between two corners of one face)",
     "an edge between two corners of one face, which it splits in two", false},
    {CompositeKind::join_face, "join_face", "e", "§5.2 (DELETEEDGE between two faces)",
     "removes an edge with a different face on each side, merging the two", false},
    {CompositeKind::split_edge, "split_edge", "e",
     "§11.5.1 (SUBDIV: an edge subdivided by a vertex of valence 2)",
     "a new vertex of valence 2 in the middle of the edge", true},
    {CompositeKind::collapse_edge, "collapse_edge", "d",
     "§18.1 (EDGE COLLAPSE of progressive meshes; not written as a program there)",
     "contracts the edge of d: origin(d) stays and takes target(d)'s edges, target(d) goes", false},
    {CompositeKind::flip_edge, "flip_edge", "e",
     "not in the book (CGAL::Euler::flip_edge, OpenMesh flip on triangles)",
     "turns the edge one step forward along both of its faces", false},
    {CompositeKind::add_center_vertex, "add_center_vertex", "d",
     "§12.5.1 step 2 (a point-sphere in a face joined to its corners)",
     "a new vertex joined to every corner of the face of d: s triangles", true},
    {CompositeKind::remove_center_vertex, "remove_center_vertex", "v",
     "§5.2 (DELETEEDGE repeated, then DELETEVERTEX)",
     "removes v and its edges; the faces around v become one", false},
    {CompositeKind::triangulate_face, "triangulate_face", "d",
     "§5.2 (INSERTEDGE inside a face, repeated)",
     "a fan of chords from origin(d): the face of d becomes s - 2 triangles", true},
    {CompositeKind::create_pipe, "create_pipe", "d d",
     "§7.1, Fig. 7.1 (CREATEPIPE as a sequence of INSERTEDGE)",
     "a tube of quadrilaterals between two faces of one degree: a handle or a join", false},
    {CompositeKind::contract_edge, "contract_edge", "d",
     "§18.1 (EDGE COLLAPSE on a triangulated surface: the two triangles on the edge vanish)",
     "collapse_edge, then each triangle on the edge (a 2-gon now) merged into its neighbour",
     false},
    {CompositeKind::split_vertex, "split_vertex", "d d",
     "§18.1 (VERTEX SPLIT of progressive meshes, the inverse of EDGE COLLAPSE)",
     "d1, d2 enter one vertex v: a new vertex w joined to v takes the edges of v after rev(d1) "
     "up to rev(d2) in v's rotation; the faces of d1 and d2 gain w",
     false},
    {CompositeKind::join_loop, "join_loop", "d d",
     "§7 (CREATEPIPE where \"vertices on pipe ends are simply merged\"; CGAL::Euler::join_loop)",
     "the faces of d1 and d2 (one degree) glued edge to edge, d1's edge to d2's reversed: both "
     "faces go, d2's edges and vertices merge into d1's",
     false},
    {CompositeKind::split_loop, "split_loop", "d d d",
     "§7 (CUT along a cycle of three edges, each side sealed by a triangle; "
     "CGAL::Euler::split_loop)",
     "d1 d2 d3 a 3-cycle: the surface is cut along it; its vertices and edges are doubled, the "
     "new ones on the side of d1's face, and two triangles seal the two sides",
     false},
    {CompositeKind::cut, "cut", "d", "§7.1, Fig. 7.1 (CUT as a sequence of DELETEEDGE)",
     "the ring of quadrilaterals through the edge of d loses its rungs: the pipe is cut off and "
     "its two ends sealed by two faces",
     false},
    {CompositeKind::contract_face, "contract_face", "d",
     "§18.1 (EDGE COLLAPSE repeated round a face; Combinatorial_map's contract_cell<2>)",
     "the face of d and its edges shrink to origin(d): its other vertices merge into it", false},
    {CompositeKind::split_edge_and_faces, "split_edge_and_faces", "e",
     "§11.5.1 (SUBDIV) and §5.2 (INSERTEDGE inside a face): the edge split of Loop's scheme; "
     "OpenMesh TriConnectivity::split(EdgeHandle, VertexHandle), the 2-to-4 split",
     "split_edge, then in each face beside the edge that is not a hole an edge from the new "
     "vertex to the corner two steps along the face (a triangle's opposite corner)",
     false},
    {CompositeKind::vertex_split, "vertex_split", "d d",
     "§18.1 (VERTEX SPLIT of progressive meshes, the inverse of EDGE COLLAPSE on a "
     "triangulated surface; OpenMesh TriConnectivity::vertex_split)",
     "split_vertex d1 d2, then the faces of d1 and d2 each cut so that the new edge has a "
     "triangle on both sides: contract_edge undone",
     false},
    {CompositeKind::make_hole, "make_hole", "d",
     "§2.3 and §3.2 (a surface with boundary as a closed one with marked faces)",
     "the face of d becomes a hole: no operator, one flag", false},
    {CompositeKind::fill_hole, "fill_hole", "d",
     "§2.3 and §3.2 (a surface with boundary as a closed one with marked faces)",
     "the hole of d becomes a face: no operator, one flag", false},
    {CompositeKind::remove_face, "remove_face", "d",
     "§5.2 (DELETEEDGE repeated, then DELETEVERTEX)",
     "the face of d becomes a hole; its edges with a hole on both sides and the vertices they "
     "leave alone go",
     false},
    {CompositeKind::add_face_to_border, "add_face_to_border", "d d",
     "§5.2 (INSERTEDGE inside a face, here a hole)",
     "an edge from target(d1) to target(d2) across their hole; the part of d2 becomes a face",
     false},
    {CompositeKind::add_vertex_and_face_to_border, "add_vertex_and_face_to_border", "d d",
     "§5.2 (CREATEVERTEX, then INSERTEDGE twice inside a hole)",
     "a new vertex in the hole joined to target(d1) and target(d2); the part of d2 becomes a "
     "face",
     false},
    {CompositeKind::remove_edge_and_faces, "remove_edge_and_faces", "e",
     "§5.2 (DELETEEDGE repeated, then DELETEVERTEX; OpenMesh PolyConnectivity::delete_edge)",
     "the faces on both sides of e become holes (remove_face on each): e and every other edge "
     "left with a hole on both sides go, and the vertices they leave alone",
     false},
    {CompositeKind::remove_vertex_and_faces, "remove_vertex_and_faces", "v",
     "§5.2 (DELETEEDGE repeated, then DELETEVERTEX; OpenMesh PolyConnectivity::delete_vertex)",
     "every face at v becomes a hole (remove_face on each): v's edges and every other edge left "
     "with a hole on both sides go, v and the vertices they leave alone too",
     false},
};
static_assert(std::size(kCatalog) == kCompositeKinds);

/// A failed precondition; the caller names the statement (as for the kernel's errors).
[[noreturn]] void fail(const CompositeOp& op, const std::string& why) {
  throw TopologyError(
      ErrorCode::precondition_failed,
      "the precondition of " + std::string(spec_of(op.kind).name) + " fails: " + why);
}

/// The darts of the face of d, from d on.
std::vector<Dart> face_darts(const RotationSystem& rs, Dart d) {
  std::vector<Dart> out;
  rs.for_each_dart_of_face(d, [&](Dart x) { out.push_back(x); });
  return out;
}

/// The smallest dart id on the face of d: a face's name that needs no face policy.
Index face_key(const RotationSystem& rs, Dart d) {
  Index best = d.value;
  rs.for_each_dart_of_face(d, [&](Dart x) { best = std::min(best, x.value); });
  return best;
}

/// The face a corner lies on: the face of the dart after it, or the point-sphere (its vertex
/// id, offset past every dart id).
Index corner_face_key(const RotationSystem& rs, Corner c) {
  return c.is_vertex() ? rs.dart_id_bound() + c.vertex().value : face_key(rs, rs.next(c.dart()));
}

/// The corner on the face of d just before d: between rev(phi^-1(d)) and d.
Corner corner_before(const RotationSystem& rs, Dart d) { return Corner::after(rs.prev(d)); }

/// Applies minimal operators to a scratch copy and records them: the program is written
/// against the state it will meet.
class Recorder {
 public:
  explicit Recorder(const RotationSystem& rs) : mesh_(rs) {}
  [[nodiscard]] const RotationSystem& rs() const { return mesh_.rotations(); }
  VertexId create_vertex() {
    script_.push_back(Op::create_vertex());
    return mesh_.create_vertex();
  }
  EdgeId insert_edge(Corner c1, Corner c2) {
    script_.push_back(Op::insert_edge(c1, c2));
    return mesh_.insert_edge(c1, c2).edge;
  }
  void delete_edge(EdgeId e) {
    script_.push_back(Op::delete_edge(e));
    mesh_.delete_edge(e);
  }
  void delete_vertex(VertexId v) {
    script_.push_back(Op::delete_vertex(v));
    mesh_.delete_vertex(v);
  }
  /// Applies `program` (written against the current state) and records it; returns the
  /// edges it inserted, in order.
  std::vector<EdgeId> replay(const Script& program) {
    std::vector<EdgeId> inserted;
    for (const Op& o : program) {
      switch (o.kind) {
        case OpKind::insert_edge: inserted.push_back(insert_edge(o.c1, o.c2)); break;
        case OpKind::delete_edge: delete_edge(o.edge); break;
        case OpKind::delete_vertex: delete_vertex(o.vertex); break;
        case OpKind::create_vertex: create_vertex(); break;
      }
    }
    return inserted;
  }
  Script take() { return std::move(script_); }

 private:
  Mesh<ImplicitFaces> mesh_;
  Script script_;
};

void require_operands(const RotationSystem& rs, const CompositeOp& op) {
  const CompositeSpec& s = spec_of(op.kind);
  for (std::size_t i = 0; i < s.arity(); ++i) {
    const Operand& a = op.args[i];
    if (a.kind != s.operand(i))
      fail(op, "operand " + std::to_string(i + 1) + " has the wrong kind (the catalog asks for " +
                   std::string(s.operands) + ")");
    switch (a.kind) {
      case OperandKind::edge: rs.require_edge(a.as_edge()); break;
      case OperandKind::dart: rs.require_dart(a.as_dart()); break;
      case OperandKind::corner: rs.require_corner(a.as_corner()); break;
      case OperandKind::vertex: rs.require_vertex(a.as_vertex()); break;
    }
  }
}

// ---- the programs ---------------------------------------------------------------------

Script expand_split_edge(const RotationSystem& rs, EdgeId e) {
  // x = V; a = E(after e+, x); b = E(after a-, before e-); D e: e+ becomes a+ b+, e- b- a-
  Recorder r(rs);
  const Dart plus = Dart::plus(e), minus = Dart::minus(e);
  const VertexId x = r.create_vertex();
  const EdgeId a = r.insert_edge(Corner::after(plus), Corner::at_vertex(x));
  r.insert_edge(Corner::after(Dart::minus(a)), TOPOFUZZ_MUTANT(37)
                                                   ? Corner::after(r.rs().next(minus))
                                                   : corner_before(r.rs(), minus));
  r.delete_edge(e);
  return r.take();
}

/// `renamed` (when given) receives, per moved dart, {the new dart, the dart it replaces}: the
/// faces collapse_edge keeps, with their hole flags, are the ones these darts lie on.
Script expand_collapse_edge(const RotationSystem& rs, const CompositeOp& op, Dart d,
                            std::vector<std::pair<Dart, Dart>>* renamed = nullptr) {
  if (rs.origin(d) == rs.target(d)) fail(op, "the edge is a self-loop (it has one vertex)");
  // Every dart at t = target(d) but rev(d), in rotation order from next(rev(d)), is moved to
  // s = origin(d) in d's place: its edge is inserted anew from s, next to its other end, and
  // the old edge deleted. Then d's edge and the now isolated t go.
  Recorder r(rs);
  const VertexId t = rs.target(d);
  std::vector<Dart> at_t;
  for (Dart x = rs.next(d.rev()); x != d.rev(); x = rs.next(x)) at_t.push_back(x);
  std::map<Index, Dart> moved;  // a loop at t: its second dart, after the first end moved
  Dart anchor = d;
  for (Dart x0 : at_t) {
    const auto m = moved.find(x0.value);
    const Dart x = m == moved.end() ? x0 : m->second;
    const Dart back = x.rev();  // the other end, at y
    const Corner at_y = Corner::after(r.rs().prev(back));
    const EdgeId n = r.insert_edge(Corner::after(anchor), at_y);
    if (r.rs().origin(back) == t) moved[back.value] = Dart::minus(n);
    if (renamed) {
      renamed->emplace_back(Dart::plus(n), x);
      renamed->emplace_back(Dart::minus(n), back);
    }
    r.delete_edge(x.edge());
    if (!TOPOFUZZ_MUTANT(38)) anchor = Dart::plus(n);
  }
  r.delete_edge(d.edge());
  if (!TOPOFUZZ_MUTANT(39)) r.delete_vertex(t);
  return r.take();
}

/// The darts that survive collapse_edge on the triangles of d's edge and bound the 2-gons it
/// makes: per triangle, the dart that touches neither t = target(d) nor the edge (for the
/// face of d it ends at s, for the face of rev(d) it leaves s). Fails unless contract_edge's
/// preconditions hold.
std::vector<Dart> contracted_triangles(const RotationSystem& rs, const CompositeOp& op, Dart d,
                                       const HoleFlags& holes) {
  if (rs.origin(d) == rs.target(d)) fail(op, "the edge is a self-loop (it has one vertex)");
  if (face_key(rs, d) == face_key(rs, d.rev()))
    fail(op, "the edge has the same face on both sides");
  std::vector<Dart> out;
  std::vector<VertexId> third;
  for (Dart side : {d, d.rev()}) {
    // a hole of three sides is no triangle: it stays, a 2-gon hole
    if (face_darts(rs, side).size() != 3 || (holes.is_hole(side) && !TOPOFUZZ_MUTANT(56))) continue;
    const Dart a = rs.phi(side), b = rs.phi(a);
    const VertexId y = rs.origin(b);
    if (y == rs.origin(d) || y == rs.target(d))
      fail(op, "a triangle on the edge has its third corner at an end of the edge");
    if (!third.empty() && third.front() == y)
      fail(op, "the two triangles on the edge have the same third vertex");
    third.push_back(y);
    out.push_back(side == d ? b : a);
  }
  return out;
}

/// split_vertex d1 d2: the darts at v = target(d1) = target(d2) from next(rev(d1)) up to
/// rev(d2), in rotation order (CGAL's Euler::split_vertex moves the same ones).
std::vector<Dart> split_vertex_moved(const RotationSystem& rs, const CompositeOp& op, Dart d1,
                                     Dart d2) {
  if (rs.target(d1) != rs.target(d2))
    fail(op, "the two darts enter different vertices (" + to_string(rs.target(d1)) + " and " +
                 to_string(rs.target(d2)) + ")");
  if (d1 == d2) fail(op, "the two darts are one (CGAL: \"no antennas\")");
  std::vector<Dart> moved;
  const Dart o1 = d1.rev(), o2 = d2.rev();
  for (Dart x = rs.next(o1);; x = rs.next(x)) {
    if (x == o2 && TOPOFUZZ_MUTANT(58)) break;
    moved.push_back(x);
    if (x == o2) break;
  }
  return moved;
}

Script expand_split_vertex(const RotationSystem& rs, const CompositeOp& op, Dart d1, Dart d2) {
  // w = V; k = E(after rev(d1) at v, w): k+ leaves v between rev(d1) and the first moved dart.
  // Then each moved dart x (other end y) is inserted anew from w, after the last one there
  // (k- first), at y in x's place, and x's edge deleted: w's rotation is k-, x1, …, xk.
  const std::vector<Dart> moved = split_vertex_moved(rs, op, d1, d2);
  Recorder r(rs);
  const VertexId v = rs.target(d1);
  const VertexId w = r.create_vertex();
  const EdgeId k = r.insert_edge(Corner::after(d1.rev()), Corner::at_vertex(w));
  std::map<Index, Dart> now;  // a loop at v whose first end moved: its second dart now
  Dart anchor = Dart::minus(k);
  for (Dart x0 : moved) {
    const auto m = now.find(x0.value);
    const Dart x = m == now.end() ? x0 : m->second;
    const Dart back = x.rev();
    const Corner at_y = Corner::after(r.rs().prev(back));
    const EdgeId n = r.insert_edge(Corner::after(anchor), at_y);
    if (r.rs().origin(back) == v) now[back.value] = Dart::minus(n);
    r.delete_edge(x.edge());
    if (!TOPOFUZZ_MUTANT(57)) anchor = Dart::plus(n);
  }
  return r.take();
}

Script expand_contract_edge(const RotationSystem& rs, const CompositeOp& op, Dart d,
                            const HoleFlags& holes) {
  const std::vector<Dart> keep = contracted_triangles(rs, op, d, holes);
  Recorder r(rs);
  r.replay(expand_collapse_edge(rs, op, d));
  // Each triangle is now a 2-gon (w, phi(w)): its new edge goes, w's edge stays.
  for (Dart w : keep) r.delete_edge(r.rs().phi(w).edge());
  return r.take();
}

Script expand_flip_edge(const RotationSystem& rs, const CompositeOp& op, EdgeId e) {
  const Dart plus = Dart::plus(e), minus = Dart::minus(e);
  if (face_key(rs, plus) == face_key(rs, minus))
    fail(op, "the edge has the same face on both sides");
  if (rs.phi(plus) == plus || rs.phi(minus) == minus)
    fail(op, "a side of the edge is a 1-gon (a self-loop cannot turn inside it)");
  const Dart n1 = rs.phi(plus), n2 = rs.phi(minus);
  Recorder r(rs);
  r.delete_edge(e);
  r.insert_edge(Corner::after(n1.rev()), Corner::after(TOPOFUZZ_MUTANT(40) ? n2 : n2.rev()));
  return r.take();
}

Script expand_add_center_vertex(const RotationSystem& rs, Dart d) {
  const std::vector<Dart> f = face_darts(rs, d);
  const std::size_t s = f.size();
  Recorder r(rs);
  const VertexId x = r.create_vertex();
  const EdgeId a0 = r.insert_edge(Corner::after(f[s - 1].rev()), Corner::at_vertex(x));
  for (std::size_t i = 1; i < s; ++i)
    r.insert_edge(Corner::after(f[i - 1].rev()),
                  Corner::after(TOPOFUZZ_MUTANT(41) ? Dart::plus(a0) : Dart::minus(a0)));
  return r.take();
}

Script expand_remove_center_vertex(const RotationSystem& rs, const CompositeOp& op, VertexId v) {
  std::vector<Dart> star;
  if (!rs.is_isolated(v)) {
    const Dart first = rs.first_dart(v);
    Dart x = first;
    do {
      star.push_back(x);
      x = rs.next(x);
    } while (x != first);
  }
  std::vector<Index> faces;
  for (Dart x : star) {
    if (rs.target(x) == v)
      fail(op, "edge " + std::to_string(x.edge().value) + " is a self-loop at " + to_string(v));
    faces.push_back(face_key(rs, rs.next(x)));
  }
  std::sort(faces.begin(), faces.end());
  if (std::adjacent_find(faces.begin(), faces.end()) != faces.end())
    fail(op, "a face meets " + to_string(v) + " at more than one corner (its star is not a disk)");
  Recorder r(rs);
  for (std::size_t i = 0; i < star.size(); ++i)
    if (!(TOPOFUZZ_MUTANT(46) && i + 1 == star.size() && star.size() > 1))
      r.delete_edge(star[i].edge());
  r.delete_vertex(v);
  return r.take();
}

Script expand_triangulate_face(const RotationSystem& rs, Dart d) {
  const std::vector<Dart> f = face_darts(rs, d);
  const std::size_t s = f.size();
  Recorder r(rs);
  // chord i from origin(f[i]) to origin(f[0]); the corner at origin(f[0]) on the rest of the
  // face is always the one after rev(f[s-1])
  for (std::size_t i = TOPOFUZZ_MUTANT(42) ? 3 : 2; i + 1 < s; ++i)
    r.insert_edge(Corner::after(f[i - 1].rev()), Corner::after(f[s - 1].rev()));
  return r.take();
}

Script expand_create_pipe(const RotationSystem& rs, const CompositeOp& op, Dart d1, Dart d2) {
  if (face_key(rs, d1) == face_key(rs, d2)) fail(op, "both darts are on one face");
  const std::vector<Dart> a = face_darts(rs, d1), b = face_darts(rs, d2);
  const std::size_t n = a.size();
  if (b.size() != n)
    fail(op, "the faces have degrees " + std::to_string(n) + " and " + std::to_string(b.size()) +
                 " (a pipe needs one degree)");
  Recorder r(rs);
  // p0 joins origin(a0) to origin(b0) (merging the faces); p_i joins origin(a_i) to
  // origin(b_{n-i}), each splitting off the quadrilateral a_{i-1}, p_i+, b_{n-i}, p_{i-1}-
  r.insert_edge(Corner::after(a[n - 1].rev()), Corner::after(b[n - 1].rev()));
  for (std::size_t i = 1; i < n; ++i)
    r.insert_edge(Corner::after(a[i - 1].rev()),
                  Corner::after(b[TOPOFUZZ_MUTANT(43) ? (n - i) % n : n - 1 - i].rev()));
  return r.take();
}

/// join_loop d1 d2: the faces of d1 and d2, distinct, of one degree n, each through n distinct
/// vertices, sharing none. Returns (a, b): a_i = the darts of d1's face from d1, b the darts of
/// d2's face from phi(d2), so that origin(a_i) is glued to origin(b_{-i}) (d1 runs against d2).
std::pair<std::vector<Dart>, std::vector<Dart>> loops_to_join(const RotationSystem& rs,
                                                              const CompositeOp& op, Dart d1,
                                                              Dart d2) {
  if (face_key(rs, d1) == face_key(rs, d2)) fail(op, "both darts are on one face");
  std::vector<Dart> a = face_darts(rs, d1), b = face_darts(rs, rs.phi(d2));
  if (a.size() != b.size())
    fail(op, "the faces have degrees " + std::to_string(a.size()) + " and " +
                 std::to_string(b.size()) + " (CGAL: \"have equal number of edges\")");
  std::vector<Index> seen;
  for (const std::vector<Dart>* f : {&a, &b})
    for (Dart x : *f) {
      if (face_key(rs, x.rev()) == face_key(rs, x))
        fail(op, "edge " + std::to_string(x.edge().value) +
                     " has the same face on both sides (the glue would leave it no face)");
      seen.push_back(rs.origin(x).value);
    }
  std::sort(seen.begin(), seen.end());
  if (std::adjacent_find(seen.begin(), seen.end()) != seen.end())
    fail(op,
         "a vertex is twice on the two faces (each face must pass n distinct vertices, "
         "the two none in common)");
  return {std::move(a), std::move(b)};
}

Script expand_join_loop(const RotationSystem& rs, const CompositeOp& op, Dart d1, Dart d2) {
  // CREATEPIPE between the faces (rung i from origin(a_i) to origin(b_{-i})), each rung then
  // collapsed onto its end on d1's face, and each 2-gon (a_i, b') this leaves merged away by
  // deleting b': a_i takes the face beyond b'.
  const auto [a, b] = loops_to_join(rs, op, d1, d2);
  const std::size_t n = a.size();
  Recorder r(rs);
  const CompositeOp pipe{CompositeKind::create_pipe, {Operand::dart(a[0]), Operand::dart(b[0])}};
  // rung i (inserted i-th) leaves origin(a_i); collapsing one moves only the darts at its end
  // on d2's face, so the later rungs keep their ids
  const std::vector<EdgeId> rungs = r.replay(expand_create_pipe(rs, pipe, a[0], b[0]));
  for (std::size_t i = 0; i < (TOPOFUZZ_MUTANT(60) ? n - 1 : n); ++i)
    r.replay(expand_collapse_edge(r.rs(), op, Dart::plus(rungs[i])));
  for (std::size_t i = 0; i < n; ++i) r.delete_edge(r.rs().phi(a[i]).edge());
  return r.take();
}

/// cut d: the ring of quadrilaterals through d's edge: x_0 = d, x_{i+1} = rev(phi^2(x_i)) until
/// it comes back to d. Each face on it a quadrilateral that is no hole, none twice.
std::vector<Dart> cut_ring(const RotationSystem& rs, const HoleFlags& holes, const CompositeOp& op,
                           Dart d) {
  std::vector<Dart> ring;
  std::vector<Index> faces;
  Dart x = d;
  do {
    if (face_darts(rs, x).size() != 4)
      fail(op, "the face of " + to_string(x) + " on the ring is no quadrilateral");
    if (holes.is_hole(x)) fail(op, "the face of " + to_string(x) + " on the ring is a hole");
    const Index key = face_key(rs, x);
    if (std::find(faces.begin(), faces.end(), key) != faces.end())
      fail(op, "the ring passes the face of " + to_string(x) + " twice");
    faces.push_back(key);
    ring.push_back(x);
    x = rs.phi(rs.phi(x)).rev();
  } while (x != d);
  return ring;
}

Script expand_cut(const RotationSystem& rs, const HoleFlags& holes, const CompositeOp& op, Dart d) {
  const std::vector<Dart> ring = cut_ring(rs, holes, op, d);
  Recorder r(rs);
  // every rung deleted: the first k-1 merge the quadrilaterals into one face, the last (the
  // same face on both sides) splits it into the two ends
  for (std::size_t i = TOPOFUZZ_MUTANT(61) ? 1 : 0; i < ring.size(); ++i)
    r.delete_edge(ring[i].edge());
  return r.take();
}

/// split_loop d1 d2 d3: a cycle through three distinct vertices (d1: u -> v, d2: v -> w,
/// d3: w -> u) whose six faces (on each side of each dart) are distinct. Returns, per vertex
/// of the cycle in the order v, w, u, the dart a entering it and the dart b leaving it.
std::array<std::pair<Dart, Dart>, 3> loop_to_split(const RotationSystem& rs, const CompositeOp& op,
                                                   Dart d1, Dart d2, Dart d3) {
  if (rs.target(d1) != rs.origin(d2) || rs.target(d2) != rs.origin(d3) ||
      rs.target(d3) != rs.origin(d1))
    fail(op,
         "the darts do not form a cycle (target(d1) = origin(d2), target(d2) = origin(d3), "
         "target(d3) = origin(d1))");
  const VertexId u = rs.origin(d1), v = rs.origin(d2), w = rs.origin(d3);
  if (u == v || v == w || w == u) fail(op, "the cycle passes a vertex twice");
  std::vector<Index> faces;
  for (Dart x : {d1, d2, d3, d1.rev(), d2.rev(), d3.rev()}) faces.push_back(face_key(rs, x));
  std::sort(faces.begin(), faces.end());
  if (std::adjacent_find(faces.begin(), faces.end()) != faces.end())
    fail(op,
         "two of the six faces on the sides of the cycle are one (CGAL: \"The six faces "
         "incident to h1, h2, and h3 are all distinct.\")");
  return {{{d1, d2}, {d2, d3}, {d3, d1}}};
}

Script expand_split_loop(const RotationSystem& rs, const CompositeOp& op, Dart d1, Dart d2,
                         Dart d3) {
  // Each vertex of the cycle split (split_vertex), its side on the face of the entering dart
  // going to the new vertex, joined to it by a connector k; the copies of the cycle's edges
  // inserted between the new vertices, across those faces; the three connectors then form a
  // ring of quadrilaterals, which cut removes, sealing both sides.
  const auto ends = loop_to_split(rs, op, d1, d2, d3);
  Recorder r(rs);
  std::array<EdgeId, 3> k{};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto [a, b] = ends[i];
    const Dart last = r.rs().prev(b);  // the last dart of the side that moves
    const CompositeOp split{CompositeKind::split_vertex,
                            {Operand::dart(a), Operand::dart(last.rev())}};
    k[i] = EdgeId{r.rs().edge_id_bound()};
    r.replay(expand_split_vertex(r.rs(), split, a, last.rev()));
  }
  // k[i]+ leaves the old vertex, k[i]- the new one; copy i runs from the new vertex before
  // ends[i]'s entering dart to the new vertex of ends[i]: on the face of that dart, from the
  // corner before k[i-1]- to the corner after k[i]-
  for (std::size_t i = 0; i < 3; ++i) {
    const EdgeId from = k[(i + 2) % 3], to = k[i];
    r.insert_edge(corner_before(r.rs(), Dart::minus(from)),
                  Corner::after(Dart::minus(TOPOFUZZ_MUTANT(66) ? from : to)));
  }
  const CompositeOp ring{CompositeKind::cut, {Operand::dart(Dart::plus(k[0]))}};
  r.replay(expand_cut(r.rs(), HoleFlags{}, ring, Dart::plus(k[0])));
  return r.take();
}

/// contract_face d: the face's vertices distinct, and no edge of it with the face on both sides.
std::vector<Dart> face_to_contract(const RotationSystem& rs, const CompositeOp& op, Dart d) {
  const std::vector<Dart> f = face_darts(rs, d);
  const Index key = face_key(rs, d);
  std::vector<Index> seen;
  for (Dart x : f) {
    if (face_key(rs, x.rev()) == key)
      fail(op, "edge " + std::to_string(x.edge().value) + " has the face on both sides");
    seen.push_back(rs.origin(x).value);
  }
  std::sort(seen.begin(), seen.end());
  if (std::adjacent_find(seen.begin(), seen.end()) != seen.end())
    fail(op, "the face passes a vertex twice");
  return f;
}

Script expand_contract_face(const RotationSystem& rs, const CompositeOp& op, Dart d) {
  // With last = the dart of the face into s = origin(d): collapse phi(last) (s stays) until
  // the face is a 2-gon (phi(last), last), then delete last's edge (the face merges into the
  // one beyond) and collapse the edge left. A 1-gon: its loop deleted.
  const std::vector<Dart> f = face_to_contract(rs, op, d);
  Recorder r(rs);
  if (f.size() == 1) {
    r.delete_edge(d.edge());
    return r.take();
  }
  const Dart last = f.back();
  while (face_darts(r.rs(), last).size() > 2)
    r.replay(expand_collapse_edge(r.rs(), op, r.rs().phi(last)));
  const Dart x = r.rs().phi(last);
  r.delete_edge(last.edge());
  if (!TOPOFUZZ_MUTANT(62)) r.replay(expand_collapse_edge(r.rs(), op, x));
  return r.take();
}

/// The faces of d1 and d2 are one hole, and d1 != d2 (add_face_to_border and
/// add_vertex_and_face_to_border).
void require_one_hole(const RotationSystem& rs, const CompositeOp& op, const HoleFlags& holes,
                      Dart d1, Dart d2) {
  if (d1 == d2) fail(op, "both darts are " + to_string(d1));
  if (!holes.is_hole(d1)) fail(op, "the face of " + to_string(d1) + " is not a hole");
  if (face_key(rs, d1) != face_key(rs, d2)) fail(op, "the darts are on different faces");
}

/// The edges remove_face deletes: those of the face of d with a hole on the other side (the
/// face of d itself counting as one), each once, in the order of the face from d.
/// The faces that remove_face (d), remove_edge_and_faces (the sides of e) and
/// remove_vertex_and_faces (the faces at v) make holes: one dart on each, none a hole, each
/// face once.
std::vector<Dart> faces_to_remove(const RotationSystem& rs, const HoleFlags& holes,
                                  const CompositeOp& op) {
  std::vector<Dart> around;
  switch (op.kind) {
    case CompositeKind::remove_edge_and_faces:
      around = {Dart::plus(op.args[0].as_edge()), Dart::minus(op.args[0].as_edge())};
      break;
    case CompositeKind::remove_vertex_and_faces:
      rs.for_each_dart_at(op.args[0].as_vertex(), [&](Dart x) { around.push_back(x); });
      break;
    default: around = {op.args[0].as_dart()};
  }
  std::vector<Dart> out;
  std::vector<Index> keys;
  for (Dart x : around) {
    if (holes.is_hole(x)) continue;
    const Index k = face_key(rs, x);
    if (std::find(keys.begin(), keys.end(), k) != keys.end()) continue;
    keys.push_back(k);
    out.push_back(x);
  }
  return out;
}

/// The edges that go when the faces of `faces` become holes: those of their edges with a hole
/// or one of them on the other side, in face order.
std::vector<EdgeId> removed_with_faces(const RotationSystem& rs, const HoleFlags& holes,
                                       const std::vector<Dart>& faces) {
  std::vector<Index> keys;
  for (Dart f : faces) keys.push_back(face_key(rs, f));
  std::vector<EdgeId> out;
  for (Dart f : faces)
    for (Dart x : face_darts(rs, f))
      if ((holes.is_hole(x.rev()) ||
           std::find(keys.begin(), keys.end(), face_key(rs, x.rev())) != keys.end()) &&
          std::find(out.begin(), out.end(), x.edge()) == out.end())
        out.push_back(x.edge());
  return out;
}

/// remove_face and its kin: the faces of `faces` become holes (the marks, from the
/// prediction); each edge left with a hole on both sides goes, then each of their vertices
/// left without edges.
Script expand_remove_faces(const RotationSystem& rs, const HoleFlags& holes,
                           const std::vector<Dart>& faces) {
  Recorder r(rs);
  std::vector<VertexId> on_faces;
  for (Dart f : faces)
    for (Dart x : face_darts(rs, f))
      if (std::find(on_faces.begin(), on_faces.end(), rs.origin(x)) == on_faces.end())
        on_faces.push_back(rs.origin(x));
  std::vector<EdgeId> removed = removed_with_faces(rs, holes, faces);
  if (TOPOFUZZ_MUTANT(48) && !removed.empty()) removed.pop_back();
  if (TOPOFUZZ_MUTANT(49))  // every edge of the face, a face across it or not
    for (Dart x : face_darts(rs, faces.front()))
      if (std::find(removed.begin(), removed.end(), x.edge()) == removed.end()) {
        removed.push_back(x.edge());
        break;
      }
  for (EdgeId e : removed) r.delete_edge(e);
  bool kept_one = false;
  for (VertexId v : on_faces)
    if (r.rs().is_isolated(v)) {
      if (TOPOFUZZ_MUTANT(47) && !kept_one) {
        kept_one = true;
        continue;
      }
      r.delete_vertex(v);
    }
  return r.take();
}

Script expand_add_vertex_and_face_to_border(const RotationSystem& rs, Dart d1, Dart d2) {
  // x = V; a = E(after rev d1, x); E(after rev d2, after a-): the part from phi(d1) to d2
  // closes through target(d2) -> x -> target(d1)
  Recorder r(rs);
  const VertexId x = r.create_vertex();
  const EdgeId a = r.insert_edge(Corner::after(d1.rev()), Corner::at_vertex(x));
  r.insert_edge(Corner::after(d2.rev()),
                Corner::after(TOPOFUZZ_MUTANT(51) ? Dart::plus(a) : Dart::minus(a)));
  return r.take();
}

/// The ops of `op`, every precondition checked (the hole ones on `holes`).
/// split_edge_and_faces e: split_edge, then per side of e that is not a hole an edge from the
/// new vertex x to the corner two steps along that face from x.
Script expand_split_edge_and_faces(const RotationSystem& rs, const HoleFlags& holes,
                                   const CompositeOp& op, EdgeId e) {
  const Dart plus = Dart::plus(e), minus = Dart::minus(e);
  if (face_key(rs, plus) == face_key(rs, minus))
    fail(op, "the edge has the same face on both sides");
  for (Dart side : {plus, minus})
    if (!holes.is_hole(side) && face_darts(rs, side).size() < 3)
      fail(op, "the face of " + to_string(side) +
                   " has fewer than three sides: no corner two steps along it from the new vertex");
  Recorder r(rs);
  const std::vector<EdgeId> made = r.replay(expand_split_edge(rs, e));
  // e+ is now a+ b+ (b+ leaves x), e- is b- a- (a- leaves x)
  const std::array<std::pair<Dart, Dart>, 2> sides{
      {{plus, Dart::plus(made[1])}, {minus, Dart::minus(made[0])}}};
  for (const auto& [side, leaving] : sides) {
    if (holes.is_hole(side)) continue;
    const Dart far = TOPOFUZZ_MUTANT(68) ? r.rs().phi(leaving) : r.rs().phi(r.rs().phi(leaving));
    r.insert_edge(corner_before(r.rs(), leaving), corner_before(r.rs(), far));
  }
  return r.take();
}

/// vertex_split d1 d2: split_vertex d1 d2 (new vertex w, edge k from v to w), then the face of
/// d1 (vl, v, w, ...) cut between w and vl, and the face of d2 (vr, w, v, ...) between v and vr.
Script expand_vertex_split(const RotationSystem& rs, const HoleFlags& holes, const CompositeOp& op,
                           Dart d1, Dart d2) {
  if (rs.target(d1) != rs.target(d2))
    fail(op, "the two darts enter different vertices (" + to_string(rs.target(d1)) + " and " +
                 to_string(rs.target(d2)) + ")");
  if (d1 == d2) fail(op, "the two darts are one");
  for (Dart d : {d1, d2}) {
    if (rs.origin(d) == rs.target(d)) fail(op, to_string(d) + " is on a self-loop");
    if (holes.is_hole(d)) fail(op, "the face of " + to_string(d) + " is a hole");
  }
  if (face_key(rs, d1) == face_key(rs, d2)) fail(op, "the two darts are on one face");
  const CompositeOp split{CompositeKind::split_vertex, {Operand::dart(d1), Operand::dart(d2)}};
  Recorder r(rs);
  const EdgeId k = r.replay(expand_split_vertex(rs, split, d1, d2)).front();
  const Dart kp = Dart::plus(k), km = Dart::minus(k);
  r.insert_edge(corner_before(r.rs(), r.rs().phi(kp)), corner_before(r.rs(), d1));
  if (!TOPOFUZZ_MUTANT(69))
    r.insert_edge(corner_before(r.rs(), r.rs().phi(km)),
                  corner_before(r.rs(), r.rs().phi_inverse(km)));
  return r.take();
}

Script program_of(const RotationSystem& rs, const CompositeOp& op, const HoleFlags& holes);

// ---- predictions ------------------------------------------------------------------------

std::vector<Index> origins(const RotationSystem& rs, const std::vector<Dart>& darts) {
  std::vector<Index> out;
  out.reserve(darts.size());
  for (Dart d : darts) out.push_back(rs.origin(d).value);
  return out;
}

Index component_of(const std::vector<Index>& labels, VertexId v) { return labels[v.value]; }

/// Whether u and w are joined by a path of `rs` that uses no edge flagged in `gone` (per
/// edge id).
bool connected_without(const RotationSystem& rs, const std::vector<char>& gone, VertexId u,
                       VertexId w) {
  std::vector<char> seen(rs.vertex_id_bound(), 0);
  std::vector<VertexId> todo{u};
  seen[u.value] = 1;
  while (!todo.empty()) {
    const VertexId v = todo.back();
    todo.pop_back();
    if (v == w) return true;
    if (rs.is_isolated(v)) continue;
    rs.for_each_dart_at(v, [&](Dart x) {
      const VertexId y = rs.target(x);
      if (gone[x.edge().value] || seen[y.value]) return;
      seen[y.value] = 1;
      todo.push_back(y);
    });
  }
  return false;
}

/// Every edge at the vertices `vs` (each once), and how many of them are not in `skip`: the
/// edges collapse_edge inserts anew when it moves the darts at those vertices.
std::size_t edges_at(const RotationSystem& rs, const std::vector<VertexId>& vs,
                     const std::vector<EdgeId>& skip, std::vector<EdgeId>& out) {
  std::size_t fresh = 0;
  for (VertexId v : vs) {
    if (rs.is_isolated(v)) continue;
    rs.for_each_dart_at(v, [&](Dart x) {
      if (std::find(out.begin(), out.end(), x.edge()) != out.end()) return;
      out.push_back(x.edge());
      if (std::find(skip.begin(), skip.end(), x.edge()) == skip.end()) ++fresh;
    });
  }
  return fresh;
}

}  // namespace

OperandKind CompositeSpec::operand(std::size_t i) const {
  switch (operands[2 * i]) {
    case 'e': return OperandKind::edge;
    case 'd': return OperandKind::dart;
    case 'c': return OperandKind::corner;
    default: return OperandKind::vertex;
  }
}

std::span<const CompositeSpec> composite_catalog() { return kCatalog; }

const CompositeSpec& spec_of(CompositeKind kind) {
  return kCatalog[static_cast<std::size_t>(kind)];
}

const CompositeSpec* find_composite(std::string_view word) {
  for (const CompositeSpec& s : kCatalog)
    if (s.name == word) return &s;
  return nullptr;
}

std::string to_string(const CompositeOp& op) {
  const CompositeSpec& s = spec_of(op.kind);
  std::string out(s.name);
  for (std::size_t i = 0; i < s.arity(); ++i) {
    const Operand& a = op.args[i];
    out += ' ';
    switch (a.kind) {
      case OperandKind::edge: out += std::to_string(a.value); break;
      case OperandKind::dart: out += to_string(a.as_dart()); break;
      case OperandKind::corner: out += to_string(a.as_corner()); break;
      case OperandKind::vertex: out += to_string(a.as_vertex()); break;
    }
  }
  return out;
}

namespace {

Script program_of(const RotationSystem& rs, const CompositeOp& op, const HoleFlags& holes) {
  require_operands(rs, op);
  const Operand& a = op.args[0];
  const Operand& b = op.args[1];
  switch (op.kind) {
    case CompositeKind::split_face:
      if (corner_face_key(rs, a.as_corner()) != corner_face_key(rs, b.as_corner()))
        fail(op, "the corners are on different faces (that INSERTEDGE merges them)");
      return {Op::insert_edge(a.as_corner(), b.as_corner())};
    case CompositeKind::join_face:
      if (face_key(rs, Dart::plus(a.as_edge())) == face_key(rs, Dart::minus(a.as_edge())))
        fail(op, "the edge has the same face on both sides (that DELETEEDGE splits it)");
      return {Op::delete_edge(a.as_edge())};
    case CompositeKind::split_edge: return expand_split_edge(rs, a.as_edge());
    case CompositeKind::collapse_edge: return expand_collapse_edge(rs, op, a.as_dart());
    case CompositeKind::flip_edge: return expand_flip_edge(rs, op, a.as_edge());
    case CompositeKind::add_center_vertex: return expand_add_center_vertex(rs, a.as_dart());
    case CompositeKind::remove_center_vertex:
      return expand_remove_center_vertex(rs, op, a.as_vertex());
    case CompositeKind::triangulate_face: return expand_triangulate_face(rs, a.as_dart());
    case CompositeKind::create_pipe: return expand_create_pipe(rs, op, a.as_dart(), b.as_dart());
    case CompositeKind::contract_edge: return expand_contract_edge(rs, op, a.as_dart(), holes);
    case CompositeKind::split_vertex: return expand_split_vertex(rs, op, a.as_dart(), b.as_dart());
    case CompositeKind::join_loop: return expand_join_loop(rs, op, a.as_dart(), b.as_dart());
    case CompositeKind::split_loop:
      return expand_split_loop(rs, op, a.as_dart(), b.as_dart(), op.args[2].as_dart());
    case CompositeKind::cut: return expand_cut(rs, holes, op, a.as_dart());
    case CompositeKind::contract_face: return expand_contract_face(rs, op, a.as_dart());
    case CompositeKind::split_edge_and_faces:
      return expand_split_edge_and_faces(rs, holes, op, a.as_edge());
    case CompositeKind::vertex_split:
      return expand_vertex_split(rs, holes, op, a.as_dart(), b.as_dart());
    case CompositeKind::make_hole:
      if (holes.is_hole(a.as_dart()))
        fail(op, "the face of " + to_string(a.as_dart()) + " is a hole already");
      return {};
    case CompositeKind::fill_hole:
      if (!holes.is_hole(a.as_dart()))
        fail(op, "the face of " + to_string(a.as_dart()) + " is not a hole");
      return {};
    case CompositeKind::remove_face:
      if (holes.is_hole(a.as_dart()))
        fail(op, "the face of " + to_string(a.as_dart()) + " is a hole already");
      return expand_remove_faces(rs, holes, {a.as_dart()});
    case CompositeKind::remove_edge_and_faces:
    case CompositeKind::remove_vertex_and_faces: {
      const bool at_vertex = op.kind == CompositeKind::remove_vertex_and_faces;
      if (at_vertex && rs.is_isolated(a.as_vertex()))
        fail(op, to_string(a.as_vertex()) + " is isolated (a point-sphere: no face but its own)");
      const std::vector<Dart> faces = faces_to_remove(rs, holes, op);
      if (faces.empty())
        fail(op, at_vertex ? "every face at " + to_string(a.as_vertex()) + " is a hole already"
                           : "both sides of edge " + std::to_string(a.as_edge().value) +
                                 " are holes already");
      return expand_remove_faces(rs, holes, faces);
    }
    case CompositeKind::add_face_to_border:
      require_one_hole(rs, op, holes, a.as_dart(), b.as_dart());
      return {
          Op::insert_edge(Corner::after(a.as_dart().rev()),
                          Corner::after(TOPOFUZZ_MUTANT(50) ? b.as_dart() : b.as_dart().rev()))};
    case CompositeKind::add_vertex_and_face_to_border:
      require_one_hole(rs, op, holes, a.as_dart(), b.as_dart());
      return expand_add_vertex_and_face_to_border(rs, a.as_dart(), b.as_dart());
  }
  fail(op, "unknown composite");
}

bool makes_holes(CompositeKind k) {
  return k == CompositeKind::make_hole || k == CompositeKind::fill_hole ||
         k == CompositeKind::remove_face || k == CompositeKind::add_face_to_border ||
         k == CompositeKind::add_vertex_and_face_to_border ||
         k == CompositeKind::remove_edge_and_faces || k == CompositeKind::remove_vertex_and_faces;
}

/// The vertex cycle of the face of d (its hole flag not set).
VertexCycle cycle_at(const RotationSystem& rs, Dart d) {
  std::vector<Index> v;
  rs.for_each_dart_of_face(d, [&](Dart x) { v.push_back(rs.origin(x).value); });
  return vertex_cycle(std::move(v));
}

}  // namespace

Expansion expand(const RotationSystem& rs, const CompositeOp& op, const HoleFlags& holes) {
  Expansion x;
  // collapse_edge on a surface with holes: its program and, per moved dart, {the new dart, the
  // dart it replaces}, from one call (program_of makes the same program)
  const bool collapse_with_holes = op.kind == CompositeKind::collapse_edge && holes.any();
  std::vector<std::pair<Dart, Dart>> renamed;
  if (collapse_with_holes) {
    require_operands(rs, op);
    x.ops = expand_collapse_edge(rs, op, op.args[0].as_dart(), &renamed);
  } else {
    x.ops = program_of(rs, op, holes);
  }
  if (!holes.any() && !makes_holes(op.kind)) return x;
  // The flags the composite defines: the faces before (renamed), less the replaced ones, plus
  // the made ones, each with its flag.
  std::vector<VertexCycle> expected = predicted_faces(rs, holes, predict(rs, op, holes));
  // The program on a scratch copy, the flags carried by the kernel's rules (remove_face marks
  // its face first, so that its deletions merge holes).
  static thread_local Mesh<ImplicitFaces> m;  // scratch, its storage reused between calls
  m.assign(rs);
  HoleFlags carried = holes;
  // make_hole and fill_hole flag their face, by its dart: the matching by vertex cycle below
  // cannot tell the face from another with the same corners (a 2-gon beside a 2-gon hole).
  if (op.kind == CompositeKind::remove_face || op.kind == CompositeKind::make_hole ||
      op.kind == CompositeKind::fill_hole) {
    const bool hole = op.kind != CompositeKind::fill_hole;
    x.marks.push_back(HoleMark{0, op.args[0].as_dart(), hole});
    carried.set_face(rs, op.args[0].as_dart(), hole);
  }
  for (const Op& o : x.ops) carried.apply(m, o);
  const RotationSystem& after = m.rotations();
  if (collapse_with_holes) {
    // collapse_edge keeps every face (less d's edge), its moved darts renamed: each face takes
    // the flag of the dart it came from. The kernel's rules do not carry flags through a move
    // (its insertion splits the face on one side, its deletion merges the piece into the
    // other), and faces with the same vertex cycle (2-gons on the same two vertices, one a
    // hole) cannot be told apart by the matching below.
    std::unordered_map<Index, Dart> origin_of;  // a renamed dart: the dart of `rs` it replaces
    for (const auto& [now, was] : renamed) {
      const auto it = origin_of.find(was.value);
      origin_of[now.value] = it == origin_of.end() ? was : it->second;
    }
    std::vector<char> done(after.dart_id_bound(), 0);
    for (Index i = 0; i < after.dart_id_bound(); ++i) {
      if (!after.has_dart(Dart{i}) || done[i]) continue;
      after.for_each_dart_of_face(Dart{i}, [&](Dart y) { done[y.value] = 1; });
      const auto it = origin_of.find(i);
      const bool hole = holes.is_hole(it == origin_of.end() ? Dart{i} : it->second);
      if (carried.is_hole(Dart{i}) == hole) continue;
      carried.set_face(after, Dart{i}, hole);
      x.marks.push_back(HoleMark{x.ops.size(), Dart{i}, hole});
    }
  }
  std::vector<char> seen(after.dart_id_bound(), 0);
  for (Index i = 0; i < after.dart_id_bound(); ++i) {
    if (!after.has_dart(Dart{i}) || seen[i]) continue;
    after.for_each_dart_of_face(Dart{i}, [&](Dart y) { seen[y.value] = 1; });
    VertexCycle c = cycle_at(after, Dart{i});
    c.hole = carried.is_hole(Dart{i});
    // the same cycle with the carried flag if expected, else with the other one
    auto it = std::lower_bound(expected.begin(), expected.end(), c);
    if (it == expected.end() || *it != c) {
      VertexCycle other = c;
      other.hole = !c.hole;
      it = std::lower_bound(expected.begin(), expected.end(), other);
      if (it == expected.end() || *it != other) continue;  // the check reports it
      if (!TOPOFUZZ_MUTANT(55)) x.marks.push_back(HoleMark{x.ops.size(), Dart{i}, other.hole});
    }
    expected.erase(it);
  }
  return x;
}

std::vector<VertexCycle> predicted_faces(const RotationSystem& before, const HoleFlags& holes,
                                         const CompositePrediction& p) {
  std::vector<VertexCycle> expected = vertex_cycles(before, holes);
  auto drop = [&](const VertexCycle& c) {
    const auto it = std::lower_bound(expected.begin(), expected.end(), c);
    if (it != expected.end() && *it == c) expected.erase(it);
  };
  for (Dart d : p.replaced_faces) {
    VertexCycle c = cycle_at(before, d);
    c.hole = holes.is_hole(d);
    drop(c);
  }
  for (VertexId v : p.replaced_point_spheres) drop(VertexCycle{{v.value}, true, false});
  if (!p.renamed.empty())
    for (VertexCycle& c : expected) {
      for (Index& v : c.vertices)
        for (const auto& [from, to] : p.renamed)
          if (v == from.value) {
            v = to.value;
            break;
          }
      const bool hole = c.hole;
      c = vertex_cycle(std::move(c.vertices), c.point_sphere);
      c.hole = hole;
    }
  expected.insert(expected.end(), p.made_faces.begin(), p.made_faces.end());
  std::sort(expected.begin(), expected.end());
  return expected;
}

Script expand(const RotationSystem& rs, const CompositeOp& op) {
  Expansion x = expand(rs, op, HoleFlags{});
  if (!x.marks.empty())
    fail(op,
         "it changes hole flags, which a script of minimal operators cannot hold (in .ops "
         "version 2 they are H and U statements)");
  return std::move(x.ops);
}

VertexCycle vertex_cycle(std::vector<Index> vertices, bool point_sphere) {
  // The lexicographically least rotation, found by comparing rotations in place (no copy per
  // candidate), then made by one rotate.
  const std::size_t n = vertices.size();
  std::size_t best = 0;
  for (std::size_t k = 1; k < n; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      const Index a = vertices[(k + i) % n], b = vertices[(best + i) % n];
      if (a != b) {
        if (a < b) best = k;
        break;
      }
    }
  }
  std::rotate(vertices.begin(), vertices.begin() + static_cast<std::ptrdiff_t>(best),
              vertices.end());
  return VertexCycle{std::move(vertices), point_sphere};
}

std::vector<VertexCycle> vertex_cycles(const RotationSystem& rs, const HoleFlags& holes) {
  std::vector<VertexCycle> out;
  out.reserve(rs.dart_count() / 2 + 2);
  static thread_local std::vector<char> seen;  // reused between calls
  seen.assign(rs.dart_id_bound(), 0);
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    if (!rs.has_dart(Dart{i}) || seen[i]) continue;
    std::vector<Index> cycle;
    rs.for_each_dart_of_face(Dart{i}, [&](Dart d) {
      seen[d.value] = 1;
      cycle.push_back(rs.origin(d).value);
    });
    out.push_back(vertex_cycle(std::move(cycle)));
    out.back().hole = holes.is_hole(Dart{i});
  }
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.is_isolated(VertexId{v})) out.push_back(VertexCycle{{v}, true});
  std::sort(out.begin(), out.end());
  return out;
}

CompositePrediction predict(const RotationSystem& rs, const CompositeOp& op,
                            const HoleFlags& holes) {
  CompositePrediction p;
  const auto hole = [&](Dart d) { return holes.is_hole(d); };
  const auto all_made = [&](bool h) {
    for (VertexCycle& c : p.made_faces) c.hole = h && !c.point_sphere;
  };
  const Operand& a = op.args[0];
  const Operand& b = op.args[1];
  const Index x = rs.vertex_id_bound();  // the first new vertex
  switch (op.kind) {
    case CompositeKind::split_face: {
      // The face of the corners, cut at the two corners into two cycles, the new edge's
      // ends at c1's and c2's vertices on both.
      const Corner c1 = a.as_corner(), c2 = b.as_corner();
      p.de = 1;
      p.df = 1;
      p.new_edges = 1;
      if (c1.is_vertex()) {  // a point-sphere: a self-loop and two 1-gons
        p.replaced_point_spheres.push_back(c1.vertex());
        p.made_faces = {vertex_cycle({c1.vertex().value}), vertex_cycle({c1.vertex().value})};
        break;
      }
      const Dart s1 = rs.next(c1.dart()), s2 = rs.next(c2.dart());
      const std::vector<Dart> f = face_darts(rs, s1);
      p.replaced_faces.push_back(s1);
      const std::size_t j = static_cast<std::size_t>(std::find(f.begin(), f.end(), s2) - f.begin());
      // from s1 up to s2 (exclusive) then the new edge from origin(s2) back to origin(s1)
      std::vector<Index> one, two;
      for (std::size_t k = 0; k < j; ++k) one.push_back(rs.origin(f[k]).value);
      one.push_back(rs.origin(s2).value);
      for (std::size_t k = j; k < f.size(); ++k) two.push_back(rs.origin(f[k]).value);
      two.push_back(rs.origin(s1).value);
      if (s1 == s2) {  // the same gap: a 1-gon split off, and the face with the loop in it
        one = {rs.origin(s1).value};
        two = origins(rs, f);
        two.push_back(rs.origin(s1).value);
      }
      p.made_faces = {vertex_cycle(one), vertex_cycle(two)};
      all_made(hole(s1));  // both parts keep the face's flag
      break;
    }
    case CompositeKind::join_face: {
      const EdgeId e = a.as_edge();
      const Dart plus = Dart::plus(e), minus = Dart::minus(e);
      p.de = -1;
      p.df = -1;
      p.removed_edges = {e};
      p.replaced_faces = {plus, minus};
      // the face of e+ from phi(e+) round to before e+, then the face of e- likewise
      std::vector<Index> merged;
      for (Dart d = rs.phi(plus); d != plus; d = rs.phi(d)) merged.push_back(rs.origin(d).value);
      for (Dart d = rs.phi(minus); d != minus; d = rs.phi(d)) merged.push_back(rs.origin(d).value);
      // a self-loop between two 1-gons (alone at its vertex): a point-sphere is left
      p.made_faces = {merged.empty() ? VertexCycle{{rs.origin(plus).value}, true}
                                     : vertex_cycle(merged)};
      all_made(hole(plus) || hole(minus));  // a hole when either was one
      break;
    }
    case CompositeKind::split_edge: {
      const EdgeId e = a.as_edge();
      p.dv = 1;
      p.de = 1;
      p.removed_edges = {e};
      p.new_vertices = 1;
      p.new_edges = 2;
      // every face through e+ (u -> w) now passes u, x; through e- (w -> u): w, x
      const Dart plus = Dart::plus(e), minus = Dart::minus(e);
      const bool one_face = face_key(rs, plus) == face_key(rs, minus);
      for (Dart start : one_face ? std::vector<Dart>{plus} : std::vector<Dart>{plus, minus}) {
        p.replaced_faces.push_back(start);
        std::vector<Index> cycle;
        rs.for_each_dart_of_face(start, [&](Dart d) {
          cycle.push_back(rs.origin(d).value);
          if (d.edge() == e) cycle.push_back(x);
        });
        p.made_faces.push_back(vertex_cycle(cycle));
        p.made_faces.back().hole = hole(start);
      }
      break;
    }
    case CompositeKind::collapse_edge: {
      const Dart d = a.as_dart();
      const VertexId s = rs.origin(d), t = rs.target(d);
      p.dv = -1;
      p.de = -1;
      p.removed_edges.push_back(d.edge());
      p.removed_vertices = {t};
      std::vector<Index> seen_edge;
      for (Dart y = rs.next(d.rev()); y != d.rev(); y = rs.next(y))
        if (std::find(seen_edge.begin(), seen_edge.end(), y.edge().value) == seen_edge.end()) {
          seen_edge.push_back(y.edge().value);
          p.removed_edges.push_back(y.edge());
          ++p.new_edges;
        }
      if (!TOPOFUZZ_MUTANT(44)) p.renamed = {{t, s}};
      // the faces through d and rev(d) lose that dart (t read as s everywhere)
      const bool one_face = face_key(rs, d) == face_key(rs, d.rev());
      for (Dart start : one_face ? std::vector<Dart>{d} : std::vector<Dart>{d, d.rev()}) {
        p.replaced_faces.push_back(start);
        std::vector<Index> cycle;
        rs.for_each_dart_of_face(start, [&](Dart y) {
          if (y.edge() != d.edge())
            cycle.push_back(rs.origin(y) == t ? s.value : rs.origin(y).value);
        });
        // a lone edge: s is left as a point-sphere
        p.made_faces.push_back(cycle.empty() ? VertexCycle{{s.value}, true} : vertex_cycle(cycle));
        p.made_faces.back().hole = hole(start) && !cycle.empty();
      }
      break;
    }
    case CompositeKind::flip_edge: {
      const EdgeId e = a.as_edge();
      const Dart plus = Dart::plus(e), minus = Dart::minus(e);
      p.removed_edges = {e};
      p.new_edges = 1;
      p.replaced_faces = {plus, minus};
      // F+ = e+ n1 ... (vertices u w x ...), F- = e- n2 ... (w u y ...): the flipped edge
      // joins x and y; the faces become  w x | F-[2..]  and  y | F+[2..] | u
      const std::vector<Index> fp = origins(rs, face_darts(rs, plus)),
                               fm = origins(rs, face_darts(rs, minus));
      std::vector<Index> one{fp[1], fp.size() > 2 ? fp[2] : fp[0]};
      std::vector<Index> two{fm.size() > 2 ? fm[2] : fm[0]};
      one.insert(one.end(), fm.begin() + std::min<std::size_t>(2, fm.size()), fm.end());
      two.insert(two.end(), fp.begin() + std::min<std::size_t>(2, fp.size()), fp.end());
      two.push_back(fm[1]);
      // (a 2-gon on a side: x = u, or y = w, the index 2 wraps round to 0)
      p.made_faces = {vertex_cycle(one), vertex_cycle(two)};
      all_made(hole(plus) || hole(minus));  // both mix the two faces
      break;
    }
    case CompositeKind::add_center_vertex: {
      const std::vector<Dart> f = face_darts(rs, a.as_dart());
      const std::size_t s = f.size();
      p.dv = 1;
      p.de = static_cast<long>(s);
      p.df = static_cast<long>(s) - 1;
      p.new_vertices = 1;
      p.new_edges = s;
      p.replaced_faces = {f[0]};
      for (std::size_t i = 0; i < s; ++i)
        p.made_faces.push_back(vertex_cycle({rs.origin(f[i]).value, rs.target(f[i]).value, x}));
      all_made(hole(f[0]));
      break;
    }
    case CompositeKind::remove_center_vertex: {
      const VertexId v = a.as_vertex();
      p.dv = -1;
      p.removed_vertices = {v};
      if (rs.is_isolated(v)) {  // a point-sphere: it goes, with its face and its component
        p.df = -1;
        p.dc = -1;
        p.replaced_point_spheres = {v};
        break;
      }
      std::vector<Dart> star;
      const Dart first = rs.first_dart(v);
      Dart y = first;
      do {
        star.push_back(y);
        y = rs.next(y);
      } while (y != first);
      const long k = static_cast<long>(star.size());
      p.de = -k;
      p.df = -(k - 1);
      for (Dart z : star) p.removed_edges.push_back(z.edge());
      // the faces around v, each without its two darts at v, joined in reverse rotation
      // order: the face of the corner after z runs next(z) (leaving v), then a run of darts,
      // then rev(z) (back to v); the run of the face after z is followed by the run of the
      // face before z
      std::vector<Index> merged;
      bool any_hole = false;
      for (std::size_t i = star.size(); i-- > 0;) {
        p.replaced_faces.push_back(rs.next(star[i]));
        any_hole = any_hole || hole(rs.next(star[i]));
        for (Dart w = rs.phi(rs.next(star[i])); w != star[i].rev(); w = rs.phi(w))
          merged.push_back(rs.origin(w).value);
      }
      if (merged.empty()) {  // v was the only neighbour of a lone vertex: a point-sphere
        p.made_faces = {VertexCycle{{rs.target(first).value}, true}};
      } else {
        p.made_faces = {vertex_cycle(merged)};
        all_made(any_hole);  // merged: a hole when any of them was one
      }
      break;
    }
    case CompositeKind::triangulate_face: {
      const std::vector<Dart> f = face_darts(rs, a.as_dart());
      const std::size_t s = f.size();
      if (s <= 3) break;
      p.de = static_cast<long>(s) - 3;
      p.df = static_cast<long>(s) - 3;
      p.new_edges = s - 3;
      p.replaced_faces = {f[0]};
      const Index o = rs.origin(f[0]).value;
      for (std::size_t i = 1; i + 1 < s; ++i)
        p.made_faces.push_back(vertex_cycle({o, rs.origin(f[i]).value, rs.target(f[i]).value}));
      all_made(hole(f[0]));
      break;
    }
    case CompositeKind::create_pipe: {
      const std::vector<Dart> fa = face_darts(rs, a.as_dart()), fb = face_darts(rs, b.as_dart());
      const std::size_t n = fa.size();
      p.de = static_cast<long>(n);
      p.df = static_cast<long>(n) - 2;
      p.new_edges = n;
      const std::vector<Index> labels = component_labels(rs);
      if (TOPOFUZZ_MUTANT(45) ||
          component_of(labels, rs.origin(fa[0])) == component_of(labels, rs.origin(fb[0])))
        p.dg = 1;
      else
        p.dc = -1;
      p.replaced_faces = {fa[0], fb[0]};
      // quadrilateral i: origin(a_i), origin(a_i+1), origin(b_{n-1-i}), origin(b_{n-i})
      for (std::size_t i = 0; i < n; ++i)
        p.made_faces.push_back(
            vertex_cycle({rs.origin(fa[i]).value, rs.origin(fa[(i + 1) % n]).value,
                          rs.origin(fb[n - 1 - i]).value, rs.origin(fb[(n - i) % n]).value}));
      all_made(hole(fa[0]) || hole(fb[0]));  // merged first, then split
      break;
    }
    case CompositeKind::contract_edge: {
      // collapse_edge's prediction, less the triangles on the edge: each one's 2-gon (s, y)
      // is merged away with the edge collapse_edge made for it.
      CompositeOp collapse = op;
      collapse.kind = CompositeKind::collapse_edge;
      p = predict(rs, collapse, holes);
      const Dart d = a.as_dart();
      for (Dart side : {d, d.rev()}) {
        const std::vector<Dart> f = face_darts(rs, side);
        if (f.size() != 3 || hole(side)) continue;
        const VertexCycle two = vertex_cycle({rs.origin(d).value, rs.origin(f[2]).value});
        if (const auto it = std::find(p.made_faces.begin(), p.made_faces.end(), two);
            it != p.made_faces.end())
          p.made_faces.erase(it);
        --p.de;
        --p.df;
        --p.new_edges;
      }
      break;
    }
    case CompositeKind::split_vertex:
    case CompositeKind::vertex_split: {
      // Every face through v = target(d1) keeps v at each of its corners there, but: the
      // corner after rev(d1) becomes v then w (the face goes from v to w along the new edge),
      // the corner after rev(d2) becomes w then v, and a corner between two moved darts is w.
      // (the moved darts walked here again, not taken from the program's helper, so that the
      // prediction stays independent of the program)
      const Dart o1 = a.as_dart().rev(), o2 = b.as_dart().rev();
      std::vector<Dart> moved;
      for (Dart y = rs.next(o1);; y = rs.next(y)) {
        moved.push_back(y);
        if (y == o2) break;
      }
      const VertexId v = rs.origin(o1);
      p.dv = 1;
      p.de = 1;
      p.new_vertices = 1;
      p.new_edges = 1;
      for (Dart y : moved)
        if (std::find(p.removed_edges.begin(), p.removed_edges.end(), y.edge()) ==
            p.removed_edges.end()) {
          p.removed_edges.push_back(y.edge());
          ++p.new_edges;
        }
      // vertex_split then cuts the face of d1, (vl, v, w, ...), into (vl, v, w) and
      // (vl, w, ...), and the face of d2, (vr, w, v, ...), into (vr, w, v) and (vr, v, ...)
      const bool vs = op.kind == CompositeKind::vertex_split;
      const Index key1 = face_key(rs, a.as_dart()), key2 = face_key(rs, b.as_dart());
      if (vs) {
        p.de = 3;
        p.df = 2;
        p.new_edges += 2;
      }
      std::vector<Index> faces_seen;
      rs.for_each_dart_at(v, [&](Dart y0) {
        const Index key = face_key(rs, y0);
        if (std::find(faces_seen.begin(), faces_seen.end(), key) != faces_seen.end()) return;
        faces_seen.push_back(key);
        const bool cut = vs && (key == key1 || key == key2);
        const Dart y = !cut ? y0 : key == key1 ? a.as_dart() : b.as_dart();
        p.replaced_faces.push_back(y);
        std::vector<Index> cycle;
        rs.for_each_dart_of_face(y, [&](Dart z) {
          if (rs.origin(z) != v) {
            cycle.push_back(rs.origin(z).value);
            return;
          }
          const Dart before = rs.prev(z);  // the corner (before, z) at v
          if (before == o1) {
            cycle.push_back(v.value);
            cycle.push_back(x);
          } else if (before == o2) {
            if (!TOPOFUZZ_MUTANT(59)) cycle.push_back(x);
            cycle.push_back(v.value);
          } else {
            const bool goes = std::find(moved.begin(), moved.end(), z) != moved.end();
            cycle.push_back(goes ? x : v.value);
          }
        });
        if (cut) {  // cycle = (vl, v, w, ...) or (vr, w, v, ...): the triangle and the rest
          const std::size_t at = TOPOFUZZ_MUTANT(71) && key == key2 ? 1 : 2;
          std::vector<Index> rest{cycle[0]};
          rest.insert(rest.end(), cycle.begin() + static_cast<std::ptrdiff_t>(at), cycle.end());
          p.made_faces.push_back(vertex_cycle({cycle[0], cycle[1], cycle[2]}));
          p.made_faces.push_back(vertex_cycle(rest));
          return;
        }
        p.made_faces.push_back(vertex_cycle(cycle));
        p.made_faces.back().hole = hole(y);
      });
      break;
    }
    case CompositeKind::split_edge_and_faces: {
      // split_edge's faces, each side that is no hole, (p, x, q, c, ...) from the side's dart p ->
      // q, cut from x to c: (x, q, c) and (c, ..., p, x)
      const EdgeId e = a.as_edge();
      p.dv = 1;
      p.de = 1;
      p.removed_edges = {e};
      p.new_vertices = 1;
      p.new_edges = 2;
      for (Dart side : {Dart::plus(e), Dart::minus(e)}) {
        p.replaced_faces.push_back(side);
        const std::vector<Index> f = origins(rs, face_darts(rs, side));  // p, q, c, ...
        if (hole(side) || TOPOFUZZ_MUTANT(70)) {
          std::vector<Index> cycle{f[0], x};
          cycle.insert(cycle.end(), f.begin() + 1, f.end());
          p.made_faces.push_back(vertex_cycle(cycle));
          p.made_faces.back().hole = hole(side);
          continue;
        }
        ++p.de;
        ++p.df;
        ++p.new_edges;
        std::vector<Index> rest(f.begin() + 2, f.end());
        rest.push_back(f[0]);
        rest.push_back(x);
        p.made_faces.push_back(vertex_cycle({x, f[1], f[2]}));
        p.made_faces.push_back(vertex_cycle(rest));
      }
      break;
    }
    case CompositeKind::join_loop: {
      // origin(a_i) is glued to origin(b_{-i}), a from d1 and b from phi(d2): both faces go,
      // b's vertices are read as a's, b's edges go, and every other edge at a vertex of b is
      // made anew (the collapses move it); the faces beyond b now run along a's edges, with the
      // same vertex cycles once renamed.
      const std::vector<Dart> fa = face_darts(rs, a.as_dart()),
                              fb = face_darts(rs, rs.phi(b.as_dart()));
      const std::size_t n = fa.size();
      p.dv = -static_cast<long>(n);
      p.de = -static_cast<long>(n);
      p.df = -2;
      const std::vector<Index> labels = component_labels(rs);
      if (component_of(labels, rs.origin(fa[0])) == component_of(labels, rs.origin(fb[0])))
        p.dg = TOPOFUZZ_MUTANT(63) ? 0 : 1;
      else
        p.dc = -1;
      p.replaced_faces = {fa[0], fb[0]};
      std::vector<EdgeId> b_edges;
      for (std::size_t i = 0; i < n; ++i) {
        const VertexId from = rs.origin(fb[(n - i) % n]);
        p.renamed.emplace_back(from, rs.origin(fa[i]));
        p.removed_vertices.push_back(from);
        b_edges.push_back(fb[i].edge());
      }
      p.new_edges = edges_at(rs, p.removed_vertices, b_edges, p.removed_edges);
      break;
    }
    case CompositeKind::split_loop: {
      // Walked again on the state before: at each vertex x of the cycle (entered by a, left by
      // b) the darts strictly between rev(a) and b go to x's copy x'; a face's corner at x is
      // x' when the dart before it in x's rotation is rev(a) or one of those. New vertices, in
      // order: v', w', u' (the copies of target(d1), target(d2), target(d3)).
      const Dart c[3] = {a.as_dart(), b.as_dart(), op.args[2].as_dart()};
      p.dv = 3;
      p.de = 3;
      p.df = 2;
      p.new_vertices = 3;
      std::map<Index, Index> copy_of;  // a vertex of the cycle -> its copy's id
      std::set<Index> left_gap;        // darts whose following gap is on the copy's side
      std::set<Index> moved;           // darts that leave a copy
      for (std::size_t i = 0; i < 3; ++i) {
        const Dart in = c[i], out = c[(i + 1) % 3];
        copy_of[rs.target(in).value] = x + static_cast<Index>(i);
        left_gap.insert(in.rev().value);
        for (Dart y = rs.next(in.rev()); y != out; y = rs.next(y)) {
          left_gap.insert(y.value);
          moved.insert(y.value);
          if (std::find(p.removed_edges.begin(), p.removed_edges.end(), y.edge()) ==
              p.removed_edges.end())
            p.removed_edges.push_back(y.edge());
        }
      }
      p.new_edges = 3 + p.removed_edges.size();
      const auto corner_vertex = [&](Dart y) {  // the vertex of the corner before y (y leaves it)
        const Index o = rs.origin(y).value;
        if (!copy_of.count(o) || TOPOFUZZ_MUTANT(67)) return o;
        return left_gap.count(rs.prev(y).value) ? copy_of[o] : o;
      };
      std::vector<Index> seen_faces;
      for (Index vtx : {rs.origin(c[0]).value, rs.origin(c[1]).value, rs.origin(c[2]).value})
        rs.for_each_dart_at(VertexId{vtx}, [&](Dart y) {
          const Index key = face_key(rs, y);
          if (std::find(seen_faces.begin(), seen_faces.end(), key) != seen_faces.end()) return;
          seen_faces.push_back(key);
          std::vector<Index> cycle;
          bool renamed = false;
          rs.for_each_dart_of_face(y, [&](Dart z) {
            cycle.push_back(corner_vertex(z));
            renamed = renamed || cycle.back() != rs.origin(z).value;
          });
          if (!renamed) return;
          p.replaced_faces.push_back(y);
          p.made_faces.push_back(vertex_cycle(cycle));
          p.made_faces.back().hole = hole(y);
        });
      const Index u = rs.origin(c[0]).value, v = rs.origin(c[1]).value, w = rs.origin(c[2]).value;
      p.made_faces.push_back(vertex_cycle({u, v, w}));
      p.made_faces.push_back(vertex_cycle({copy_of[v], copy_of[u], copy_of[w]}));
      // the sides stay joined (a handle is gone) unless the cut parts the component:
      // union-find on the state after, each vertex of the cycle split in two
      std::vector<Index> parent(rs.vertex_id_bound() + 3);
      for (Index i = 0; i < parent.size(); ++i) parent[i] = i;
      const auto root = [&](Index i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
      };
      const auto end_of = [&](Dart y) {  // the vertex y leaves, after the cut
        const Index o = rs.origin(y).value;
        return moved.count(y.value) ? copy_of[o] : o;
      };
      for (Index e = 0; e < rs.edge_id_bound(); ++e)
        if (rs.has_edge(EdgeId{e}))
          parent[root(end_of(Dart::plus(EdgeId{e})))] = root(end_of(Dart::minus(EdgeId{e})));
      for (std::size_t i = 0; i < 3; ++i)  // the copies of the cycle's edges
        parent[root(copy_of[rs.origin(c[i]).value])] = root(copy_of[rs.target(c[i]).value]);
      if (root(u) == root(copy_of[u]))
        p.dg = -1;
      else
        p.dc = 1;
      break;
    }
    case CompositeKind::cut: {
      // the ring walked again: its rungs go; the quadrilaterals give way to the two ends, one
      // through the darts after the rungs (in ring order), one through the darts before them
      // (in reverse ring order)
      std::vector<Dart> ring;
      Dart y = a.as_dart();
      do {
        ring.push_back(y);
        y = rs.phi(rs.phi(y)).rev();
      } while (y != a.as_dart());
      const long k = static_cast<long>(ring.size());
      p.de = -k;
      p.df = 2 - k;
      std::vector<char> gone(rs.edge_id_bound(), 0);
      std::vector<Index> one, two;
      for (Dart z : ring) {
        p.removed_edges.push_back(z.edge());
        p.replaced_faces.push_back(z);
        gone[z.edge().value] = 1;
        one.push_back(rs.origin(rs.phi(z)).value);
      }
      for (std::size_t i = ring.size(); i-- > 0;) two.push_back(rs.origin(rs.prev(ring[i])).value);
      p.made_faces = {vertex_cycle(one), vertex_cycle(two)};
      // the ends stay joined: a handle is gone; else the component falls in two
      if (connected_without(rs, gone, rs.origin(rs.phi(ring[0])), rs.origin(rs.prev(ring[0]))) &&
          !TOPOFUZZ_MUTANT(64))
        p.dg = -1;
      else
        p.dc = 1;
      break;
    }
    case CompositeKind::contract_face: {
      // every vertex of the face read as s = origin(d); the face and its edges go; each face
      // beyond one of its edges loses the darts on them (a point-sphere of s when none is left);
      // the edges at the merged vertices are made anew (the collapses move them)
      const std::vector<Dart> f = face_darts(rs, a.as_dart());
      const std::size_t n = f.size();
      const VertexId s = rs.origin(f[0]);
      p.dv = -static_cast<long>(n - 1);
      p.de = -static_cast<long>(n);
      p.df = -1;
      std::vector<EdgeId> face_edges;
      for (Dart z : f) face_edges.push_back(z.edge());
      for (std::size_t i = 1; i < n; ++i) {
        p.removed_vertices.push_back(rs.origin(f[i]));
        p.renamed.emplace_back(rs.origin(f[i]), s);
      }
      p.removed_edges = face_edges;
      p.new_edges = edges_at(rs, p.removed_vertices, face_edges, p.removed_edges);
      const auto merged = [&](VertexId v) {
        for (Dart z : f)
          if (rs.origin(z) == v) return s.value;
        return v.value;
      };
      std::vector<Index> keys{face_key(rs, f[0])};
      p.replaced_faces = {f[0]};
      for (Dart z : f) {
        const Dart beyond = z.rev();
        if (std::find(keys.begin(), keys.end(), face_key(rs, beyond)) != keys.end()) continue;
        keys.push_back(face_key(rs, beyond));
        p.replaced_faces.push_back(beyond);
        std::vector<Index> cycle;
        rs.for_each_dart_of_face(beyond, [&](Dart w) {
          if (TOPOFUZZ_MUTANT(65) ||
              std::find(face_edges.begin(), face_edges.end(), w.edge()) == face_edges.end())
            cycle.push_back(merged(rs.origin(w)));
        });
        p.made_faces.push_back(cycle.empty() ? VertexCycle{{s.value}, true} : vertex_cycle(cycle));
        p.made_faces.back().hole = hole(beyond) && !cycle.empty();
      }
      break;
    }
    case CompositeKind::make_hole:
    case CompositeKind::fill_hole: {
      const Dart d = a.as_dart();
      p.replaced_faces = {d};
      p.made_faces = {cycle_at(rs, d)};
      all_made(op.kind == CompositeKind::make_hole);
      break;
    }
    case CompositeKind::remove_face:
    case CompositeKind::remove_edge_and_faces:
    case CompositeKind::remove_vertex_and_faces: {
      // Traced on the state before, independently of the program: the edges with a hole on
      // both sides (the removed faces counting as holes) are masked out of every rotation, and
      // the faces they bounded are traced again with phi'(z) = next'(rev z). The removed
      // faces: d's; the sides of e that are no hole; the faces at v that are no hole.
      std::vector<Dart> removed_faces;
      std::vector<Index> keys;
      {
        std::vector<Dart> around;
        if (op.kind == CompositeKind::remove_face) around = {a.as_dart()};
        if (op.kind == CompositeKind::remove_edge_and_faces)
          around = {Dart::plus(a.as_edge()), Dart::minus(a.as_edge())};
        if (op.kind == CompositeKind::remove_vertex_and_faces)
          rs.for_each_dart_at(a.as_vertex(), [&](Dart y) { around.push_back(y); });
        for (Dart y : around)
          if (!hole(y) && std::find(keys.begin(), keys.end(), face_key(rs, y)) == keys.end()) {
            keys.push_back(face_key(rs, y));
            removed_faces.push_back(y);
          }
      }
      const auto removed_or_hole = [&](Dart y) {
        return hole(y) || std::find(keys.begin(), keys.end(), face_key(rs, y)) != keys.end();
      };
      std::vector<char> gone(rs.dart_id_bound(), 0);
      std::vector<Dart> f;  // the darts of the removed faces
      for (Dart r : removed_faces) {
        const std::vector<Dart> fr = face_darts(rs, r);
        f.insert(f.end(), fr.begin(), fr.end());
      }
      for (Dart y : f)
        if (removed_or_hole(y.rev())) gone[y.value] = gone[y.rev().value] = 1;
      for (Index e = 0; e < rs.edge_id_bound(); ++e)
        if (rs.has_edge(EdgeId{e}) && gone[Dart::plus(EdgeId{e}).value])
          p.removed_edges.push_back(EdgeId{e});
      for (Dart y : f) {
        const VertexId v = rs.origin(y);
        if (std::find(p.removed_vertices.begin(), p.removed_vertices.end(), v) !=
            p.removed_vertices.end())
          continue;
        bool alone = true;
        Dart z = y;
        do {
          alone = alone && gone[z.value];
          z = rs.next(z);
        } while (z != y);
        if (alone) p.removed_vertices.push_back(v);
      }
      p.replaced_faces = removed_faces;
      for (Dart y : f)
        if (gone[y.value] &&
            std::find(keys.begin(), keys.end(), face_key(rs, y.rev())) == keys.end()) {
          keys.push_back(face_key(rs, y.rev()));
          p.replaced_faces.push_back(y.rev());
        }
      const auto next_kept = [&](Dart y) {
        Dart z = rs.next(y);
        while (gone[z.value] && !TOPOFUZZ_MUTANT(52)) z = rs.next(z);
        return z;
      };
      std::vector<char> traced(rs.dart_id_bound(), 0);
      for (Dart r : p.replaced_faces)
        for (Dart y : face_darts(rs, r)) {
          if (gone[y.value] || traced[y.value]) continue;
          std::vector<Index> cycle;
          Dart z = y;
          do {
            traced[z.value] = 1;
            cycle.push_back(rs.origin(z).value);
            z = next_kept(z.rev());
          } while (z != y);
          p.made_faces.push_back(vertex_cycle(std::move(cycle)));
        }
      all_made(true);
      // components by union-find on what is left; the genus from Euler's formula
      std::vector<Index> parent(rs.vertex_id_bound());
      for (Index v = 0; v < rs.vertex_id_bound(); ++v) parent[v] = v;
      const auto root = [&](Index v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
      };
      for (Index e = 0; e < rs.edge_id_bound(); ++e)
        if (rs.has_edge(EdgeId{e}) && !gone[Dart::plus(EdgeId{e}).value])
          parent[root(rs.origin(Dart::plus(EdgeId{e})).value)] =
              root(rs.origin(Dart::minus(EdgeId{e})).value);
      long c_after = 0;
      for (Index v = 0; v < rs.vertex_id_bound(); ++v)
        if (rs.has_vertex(VertexId{v}) &&
            std::find(p.removed_vertices.begin(), p.removed_vertices.end(), VertexId{v}) ==
                p.removed_vertices.end() &&
            root(v) == v)
          ++c_after;
      p.dv = -static_cast<long>(p.removed_vertices.size());
      p.de = -static_cast<long>(p.removed_edges.size());
      p.df = static_cast<long>(p.made_faces.size()) - static_cast<long>(p.replaced_faces.size());
      p.dc = TOPOFUZZ_MUTANT(53) ? 0 : c_after - static_cast<long>(count_components(rs));
      const long v_after = static_cast<long>(rs.vertex_count()) + p.dv,
                 e_after = static_cast<long>(rs.edge_count()) + p.de,
                 f_after = static_cast<long>(count_faces(rs)) + p.df;
      p.dg = (2 * c_after - v_after + e_after - f_after) / 2 - static_cast<long>(genus(rs));
      break;
    }
    case CompositeKind::add_face_to_border:
    case CompositeKind::add_vertex_and_face_to_border: {
      // The hole cut at target(d1) and target(d2): the part phi(d1) .. d2 becomes a face, the
      // part phi(d2) .. d1 stays a hole; add_vertex_and_face_to_border passes the new vertex
      // x on both.
      const Dart d1 = a.as_dart(), d2 = b.as_dart();
      const bool vertex = op.kind == CompositeKind::add_vertex_and_face_to_border;
      p.dv = vertex ? 1 : 0;
      p.de = vertex ? 2 : 1;
      p.df = 1;
      p.new_vertices = vertex ? 1 : 0;
      p.new_edges = vertex ? 2 : 1;
      p.replaced_faces = {d1};
      std::vector<Index> face, rest;
      if (vertex) face.push_back(x);
      for (Dart y = rs.phi(d1);; y = rs.phi(y)) {
        face.push_back(rs.origin(y).value);
        if (y == d2) break;
      }
      if (!TOPOFUZZ_MUTANT(54)) face.push_back(rs.target(d2).value);
      for (Dart y = rs.phi(d2);; y = rs.phi(y)) {
        rest.push_back(rs.origin(y).value);
        if (y == d1) break;
      }
      rest.push_back(rs.target(d1).value);
      if (vertex) rest.push_back(x);
      p.made_faces = {vertex_cycle(face), vertex_cycle(rest)};
      p.made_faces[1].hole = true;
      break;
    }
  }
  std::sort(p.made_faces.begin(), p.made_faces.end());
  return p;
}

}  // namespace topofuzz
