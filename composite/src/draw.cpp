#include "topofuzz/composite/draw.hpp"

#include <map>
#include <set>

#include "topofuzz/kernel/error.hpp"

namespace topofuzz {

namespace {

using Rng = std::mt19937_64;

Index pick(Rng& rng, std::size_t n) {
  return static_cast<Index>(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng));
}

/// A face's vertices, and its vertices with their neighbours.
struct FaceReach {
  std::size_t degree = 0;
  std::set<Index> at, near;
};

FaceReach reach_of(const RotationSystem& rs, Dart face) {
  FaceReach r;
  rs.for_each_dart_of_face(face, [&](Dart x) {
    ++r.degree;
    r.at.insert(rs.origin(x).value);
    r.near.insert(rs.origin(x).value);
    rs.for_each_dart_at(rs.origin(x), [&](Dart y) { r.near.insert(rs.target(y).value); });
  });
  return r;
}

bool meets(const std::set<Index>& a, const std::set<Index>& b) {
  for (Index v : a)
    if (b.count(v)) return true;
  return false;
}

/// join_loop: d1, then d2 on another face of the same degree that shares no vertex with d1's
/// (the catalog's precondition; most pairs on a small mesh share one), preferably at distance
/// 3 or more (no vertex of one face or a neighbour of it is a vertex or a neighbour of the
/// other), where the glue makes neither a self-loop nor parallel edges (CGAL's domain). Each
/// face is read once.
std::optional<Dart> far_face(Rng& rng, const RotationSystem& rs, const std::vector<Dart>& darts,
                             Dart d1) {
  std::vector<Index> face_of(rs.dart_id_bound(), kNoIndex);
  std::vector<FaceReach> faces;
  for (Dart x : darts) {
    if (face_of[x.value] != kNoIndex) continue;
    const Index f = static_cast<Index>(faces.size());
    rs.for_each_dart_of_face(x, [&](Dart y) { face_of[y.value] = f; });
    faces.push_back(reach_of(rs, x));
  }
  const FaceReach& one = faces[face_of[d1.value]];
  std::vector<Dart> apart, far;
  for (Dart x : darts) {
    const FaceReach& other = faces[face_of[x.value]];
    if (other.degree != one.degree || meets(other.at, one.at)) continue;
    apart.push_back(x);
    if (!meets(other.near, one.near)) far.push_back(x);
  }
  const std::vector<Dart>& from = far.empty() ? apart : far;
  if (from.empty()) return std::nullopt;
  return from[pick(rng, from.size())];
}

}  // namespace

LiveElements::LiveElements(const RotationSystem& rs, const HoleFlags& holes) {
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d})) {
      darts.push_back(Dart{d});
      if (holes.is_hole(Dart{d})) hole_darts.push_back(Dart{d});
    }
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.has_vertex(VertexId{v})) vertices.push_back(VertexId{v});
}

std::vector<std::array<Dart, 3>> three_cycles_from(const RotationSystem& rs, Dart d1) {
  std::vector<std::array<Dart, 3>> out;
  rs.for_each_dart_at(rs.target(d1), [&](Dart d2) {
    if (rs.is_isolated(rs.target(d2))) return;
    rs.for_each_dart_at(rs.target(d2), [&](Dart d3) {
      if (rs.target(d3) == rs.origin(d1)) out.push_back({d1, d2, d3});
    });
  });
  return out;
}

std::optional<CompositeOp> draw_composite(Rng& rng, const RotationSystem& rs,
                                          const LiveElements& live, CompositeKind kind) {
  const std::vector<Dart>& darts = live.darts;
  const std::vector<VertexId>& vertices = live.vertices;
  CompositeOp op;
  op.kind = kind;
  const CompositeSpec& spec = spec_of(kind);
  if (kind == CompositeKind::fill_hole || kind == CompositeKind::add_face_to_border ||
      kind == CompositeKind::add_vertex_and_face_to_border) {
    // on a hole: d1 there, d2 a few steps further along it
    if (live.hole_darts.empty()) return std::nullopt;
    const Dart d1 = live.hole_darts[pick(rng, live.hole_darts.size())];
    Dart d2 = d1;
    for (Index k = 1 + pick(rng, 5); k > 0; --k) d2 = rs.phi(d2);
    op.args[0] = Operand::dart(d1);
    op.args[1] = Operand::dart(d2);
    return op;
  }
  if (kind == CompositeKind::split_vertex || kind == CompositeKind::vertex_split) {
    // two darts into one vertex: d1, then d2 among the other darts into target(d1)
    if (darts.empty()) return std::nullopt;
    const Dart d1 = darts[pick(rng, darts.size())];
    std::vector<Dart> into;
    rs.for_each_dart_at(rs.target(d1), [&](Dart x) {
      if (x.rev() != d1) into.push_back(x.rev());
    });
    if (into.empty()) return std::nullopt;
    op.args[0] = Operand::dart(d1);
    op.args[1] = Operand::dart(into[pick(rng, into.size())]);
    return op;
  }
  if (kind == CompositeKind::split_loop) {
    if (darts.empty()) return std::nullopt;
    const std::vector<std::array<Dart, 3>> cycles =
        three_cycles_from(rs, darts[pick(rng, darts.size())]);
    if (cycles.empty()) return std::nullopt;
    const std::array<Dart, 3>& c = cycles[pick(rng, cycles.size())];
    op.args = {Operand::dart(c[0]), Operand::dart(c[1]), Operand::dart(c[2])};
    return op;
  }
  if (kind == CompositeKind::join_loop) {
    if (darts.empty()) return std::nullopt;
    const Dart d1 = darts[pick(rng, darts.size())];
    const std::optional<Dart> d2 = far_face(rng, rs, darts, d1);
    if (!d2) return std::nullopt;
    op.args[0] = Operand::dart(d1);
    op.args[1] = Operand::dart(*d2);
    return op;
  }
  if (kind == CompositeKind::split_face) {
    if (darts.empty()) return std::nullopt;
    // The corner after x lies on the face of rev(x): two corners on the face of f.
    const Dart f = darts[pick(rng, darts.size())];
    Dart g = f;
    for (Index k = 1 + pick(rng, 6); k > 0; --k) g = rs.phi(g);
    op.args[0] = Operand::corner(Corner::after(f.rev()));
    op.args[1] = Operand::corner(Corner::after(g.rev()));
    return op;
  }
  for (std::size_t i = 0; i < spec.arity(); ++i) {
    switch (spec.operand(i)) {
      case OperandKind::edge:
        if (darts.empty()) return std::nullopt;
        op.args[i] = Operand::edge(darts[pick(rng, darts.size())].edge());
        break;
      case OperandKind::dart:
      case OperandKind::corner:
        if (darts.empty()) return std::nullopt;
        op.args[i] = Operand::dart(darts[pick(rng, darts.size())]);
        break;
      case OperandKind::vertex:
        if (vertices.empty()) return std::nullopt;
        op.args[i] = Operand::vertex(vertices[pick(rng, vertices.size())]);
        break;
    }
  }
  return op;
}

namespace {

/// True when `b` lies on the face of `a` (a walk of that face).
bool on_face_of(const RotationSystem& rs, Dart a, Dart b) {
  bool found = false;
  rs.for_each_dart_of_face(a, [&](Dart x) { found = found || x == b; });
  return found;
}

std::size_t degree_of(const RotationSystem& rs, Dart d) {
  std::size_t n = 0;
  rs.for_each_dart_of_face(d, [&](Dart) { ++n; });
  return n;
}

bool operands_live(const RotationSystem& rs, const CompositeOp& op) {
  const CompositeSpec& spec = spec_of(op.kind);
  for (std::size_t i = 0; i < spec.arity(); ++i) {
    const Operand& a = op.args[i];
    if (a.kind != spec.operand(i)) return false;
    switch (a.kind) {
      case OperandKind::edge:
        if (!rs.has_edge(a.as_edge())) return false;
        break;
      case OperandKind::dart:
        if (!rs.has_dart(a.as_dart())) return false;
        break;
      case OperandKind::vertex:
        if (!rs.has_vertex(a.as_vertex())) return false;
        break;
      case OperandKind::corner: return false;  // split_face: left to expand()
    }
  }
  return true;
}

}  // namespace

bool fails_cheap_precondition(const RotationSystem& rs, const HoleFlags& holes,
                              const CompositeOp& op) {
  if (!operands_live(rs, op)) return false;
  const Operand& a = op.args[0];
  const Operand& b = op.args[1];
  const auto loop = [&](Dart d) { return rs.origin(d) == rs.target(d); };
  const auto two_sided = [&](Dart d) { return on_face_of(rs, d, d.rev()); };
  switch (op.kind) {
    case CompositeKind::collapse_edge: return loop(a.as_dart());
    case CompositeKind::contract_edge: return loop(a.as_dart()) || two_sided(a.as_dart());
    case CompositeKind::join_face:
    case CompositeKind::split_edge_and_faces: return two_sided(Dart::plus(a.as_edge()));
    case CompositeKind::flip_edge: {
      const Dart plus = Dart::plus(a.as_edge()), minus = Dart::minus(a.as_edge());
      return two_sided(plus) || rs.phi(plus) == plus || rs.phi(minus) == minus;
    }
    case CompositeKind::contract_face: {
      bool bad = false;
      rs.for_each_dart_of_face(a.as_dart(),
                               [&](Dart x) { bad = bad || on_face_of(rs, a.as_dart(), x.rev()); });
      return bad;
    }
    case CompositeKind::remove_center_vertex: {
      bool bad = false;
      rs.for_each_dart_at(a.as_vertex(),
                          [&](Dart x) { bad = bad || rs.target(x) == a.as_vertex(); });
      return bad;
    }
    case CompositeKind::create_pipe:
      return on_face_of(rs, a.as_dart(), b.as_dart()) ||
             degree_of(rs, a.as_dart()) != degree_of(rs, b.as_dart());
    case CompositeKind::vertex_split: {
      const Dart d1 = a.as_dart(), d2 = b.as_dart();
      return rs.target(d1) != rs.target(d2) || d1 == d2 || loop(d1) || loop(d2) ||
             holes.is_hole(d1) || holes.is_hole(d2) || on_face_of(rs, d1, d2);
    }
    case CompositeKind::split_loop: {
      const Dart d1 = a.as_dart(), d2 = b.as_dart(), d3 = op.args[2].as_dart();
      if (rs.target(d1) != rs.origin(d2) || rs.target(d2) != rs.origin(d3) ||
          rs.target(d3) != rs.origin(d1))
        return true;
      const VertexId u = rs.origin(d1), v = rs.origin(d2), w = rs.origin(d3);
      return u == v || v == w || w == u;
    }
    case CompositeKind::make_hole:
    case CompositeKind::remove_face: return holes.is_hole(a.as_dart());
    case CompositeKind::fill_hole: return !holes.is_hole(a.as_dart());
    case CompositeKind::remove_edge_and_faces:
      return holes.is_hole(Dart::plus(a.as_edge())) && holes.is_hole(Dart::minus(a.as_edge()));
    case CompositeKind::remove_vertex_and_faces: {
      if (rs.is_isolated(a.as_vertex())) return true;
      bool all_holes = true;
      rs.for_each_dart_at(a.as_vertex(),
                          [&](Dart x) { all_holes = all_holes && holes.is_hole(x); });
      return all_holes;
    }
    default: return false;
  }
}

std::optional<CompositeOp> draw_applicable(Rng& rng, const RotationSystem& rs,
                                           const HoleFlags& holes, CompositeKind kind,
                                           Index max_vertices, Index max_edges, Expansion* program,
                                           CompositePrediction* prediction) {
  const std::optional<CompositeOp> op = draw_composite(rng, rs, LiveElements(rs, holes), kind);
  if (!op || fails_cheap_precondition(rs, holes, *op)) return std::nullopt;
  Expansion expanded;
  try {
    expanded = expand(rs, *op, holes);
  } catch (const TopologyError&) {
    return std::nullopt;  // outside the catalog's preconditions
  }
  CompositePrediction p = predict(rs, *op, holes);
  if (static_cast<long>(rs.vertex_count()) + p.dv > static_cast<long>(max_vertices) ||
      static_cast<long>(rs.edge_count()) + p.de > static_cast<long>(max_edges))
    return std::nullopt;
  if (program) *program = std::move(expanded);
  if (prediction) *prediction = std::move(p);
  return op;
}

}  // namespace topofuzz
