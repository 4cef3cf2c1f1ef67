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

std::optional<CompositeOp> draw_applicable(Rng& rng, const RotationSystem& rs,
                                           const HoleFlags& holes, CompositeKind kind,
                                           Index max_vertices, Index max_edges, Expansion* program,
                                           CompositePrediction* prediction) {
  const std::optional<CompositeOp> op = draw_composite(rng, rs, LiveElements(rs, holes), kind);
  if (!op) return std::nullopt;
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
