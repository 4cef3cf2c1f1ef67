// Shrinking a failing operator script (campaign.hpp, shrink_script): delta debugging over
// statements with their dependants, removal of unrelated components, lower ids and corners.
#include <algorithm>
#include <numeric>

#include "topofuzz/diff/campaign.hpp"

namespace topofuzz::diff {

namespace {

/// What each statement makes and names, in creation-order ids.
struct Deps {
  std::vector<long> vertex_made, edge_made;  ///< per statement: the id it creates, or -1
  std::vector<std::vector<Index>> vertices_named, edges_named;
};

Deps dependencies(const Script& s) {
  Deps d;
  Index vertices = 0, edges = 0;
  for (const Op& op : s) {
    d.vertex_made.push_back(-1);
    d.edge_made.push_back(-1);
    d.vertices_named.emplace_back();
    d.edges_named.emplace_back();
    auto corner = [&](Corner c) {
      if (c.is_vertex())
        d.vertices_named.back().push_back(c.vertex().value);
      else
        d.edges_named.back().push_back(c.dart().edge().value);
    };
    switch (op.kind) {
      case OpKind::create_vertex: d.vertex_made.back() = vertices++; break;
      case OpKind::delete_vertex: d.vertices_named.back().push_back(op.vertex.value); break;
      case OpKind::insert_edge:
        corner(op.c1);
        corner(op.c2);
        d.edge_made.back() = edges++;
        break;
      case OpKind::delete_edge: d.edges_named.back().push_back(op.edge.value); break;
    }
  }
  return d;
}

/// `s` without the statements in `drop` and every statement that names what they made,
/// ids renumbered in creation order. Empty when nothing is left.
Script without(const Script& s, std::vector<char> drop) {
  const Deps d = dependencies(s);
  std::vector<char> gone_vertex, gone_edge;
  for (std::size_t i = 0; i < s.size(); ++i) {
    bool named_gone = false;
    for (Index v : d.vertices_named[i]) named_gone |= v < gone_vertex.size() && gone_vertex[v];
    for (Index e : d.edges_named[i]) named_gone |= e < gone_edge.size() && gone_edge[e];
    if (named_gone) drop[i] = 1;
    if (d.vertex_made[i] >= 0) gone_vertex.push_back(drop[i]);
    if (d.edge_made[i] >= 0) gone_edge.push_back(drop[i]);
  }
  std::vector<Index> vertex_id(gone_vertex.size()), edge_id(gone_edge.size());
  Index nv = 0, ne = 0;
  for (std::size_t v = 0; v < gone_vertex.size(); ++v)
    vertex_id[v] = gone_vertex[v] ? kNoIndex : nv++;
  for (std::size_t e = 0; e < gone_edge.size(); ++e) edge_id[e] = gone_edge[e] ? kNoIndex : ne++;
  auto corner = [&](Corner c) {
    if (c.is_vertex()) return Corner::at_vertex(VertexId{vertex_id[c.vertex().value]});
    const Dart x = c.dart();
    const EdgeId k{edge_id[x.edge().value]};
    return Corner::after(x.is_plus() ? Dart::plus(k) : Dart::minus(k));
  };
  Script out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (drop[i]) continue;
    Op op = s[i];
    switch (op.kind) {
      case OpKind::create_vertex: break;
      case OpKind::delete_vertex: op.vertex = VertexId{vertex_id[op.vertex.value]}; break;
      case OpKind::insert_edge:
        op.c1 = corner(op.c1);
        op.c2 = corner(op.c2);
        break;
      case OpKind::delete_edge: op.edge = EdgeId{edge_id[op.edge.value]}; break;
    }
    out.push_back(op);
  }
  return out;
}

bool valid(const Script& s) {
  try {
    LinearMesh m;
    apply_script(m, s);
    return true;
  } catch (const TopologyError&) {
    return false;
  }
}

/// The vertices the last statement touches, and the classes of vertices ever joined by an
/// edge: the statements outside the last one's class touch another component throughout.
std::vector<char> unrelated(const Script& s) {
  std::vector<Index> parent;
  std::vector<Index> edge_end_a, edge_end_b;
  auto find = [&](Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  LinearMesh m;
  std::vector<std::vector<Index>> touched(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Op& op = s[i];
    const RotationSystem& rs = m.rotations();
    switch (op.kind) {
      case OpKind::create_vertex:
        touched[i].push_back(rs.vertex_id_bound());
        parent.push_back(rs.vertex_id_bound());
        break;
      case OpKind::delete_vertex: touched[i].push_back(op.vertex.value); break;
      case OpKind::insert_edge: {
        const Index a = rs.corner_vertex(op.c1).value, b = rs.corner_vertex(op.c2).value;
        touched[i] = {a, b};
        parent[find(a)] = find(b);
        break;
      }
      case OpKind::delete_edge:
        touched[i] = {rs.origin(Dart::plus(op.edge)).value, rs.origin(Dart::minus(op.edge)).value};
        break;
    }
    apply_op(m, op);
  }
  std::vector<char> drop(s.size(), 0);
  if (s.empty()) return drop;
  const Index keep = find(touched.back().front());
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    drop[i] =
        std::all_of(touched[i].begin(), touched[i].end(), [&](Index v) { return find(v) != keep; });
  return drop;
}

/// Simpler variants of statement i: lower ids, earlier corners at the same vertex or any.
std::vector<Op> simpler(const Script& s, std::size_t i) {
  LinearMesh m;
  for (std::size_t j = 0; j < i; ++j) apply_op(m, s[j]);
  const RotationSystem& rs = m.rotations();
  const Op& op = s[i];
  std::vector<Op> out;
  auto rank = [](Corner c) {
    return c.is_vertex() ? 2ull * c.vertex().value : 2ull * c.dart().value + 1;
  };
  std::vector<Corner> corners;
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.is_isolated(VertexId{v})) corners.push_back(Corner::at_vertex(VertexId{v}));
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d})) corners.push_back(Corner::after(Dart{d}));
  std::sort(corners.begin(), corners.end(), [&](Corner a, Corner b) { return rank(a) < rank(b); });
  switch (op.kind) {
    case OpKind::create_vertex: break;
    case OpKind::delete_vertex:
      for (Index v = 0; v < op.vertex.value && out.size() < 8; ++v)
        if (rs.is_isolated(VertexId{v})) out.push_back(Op::delete_vertex(VertexId{v}));
      break;
    case OpKind::insert_edge:
      for (int which = 0; which < 2; ++which)
        for (Corner c : corners) {
          const Corner mine = which == 0 ? op.c1 : op.c2;
          if (rank(c) >= rank(mine) || out.size() >= 16) break;
          out.push_back(which == 0 ? Op::insert_edge(c, op.c2) : Op::insert_edge(op.c1, c));
        }
      if (!(op.c1 == op.c2)) out.push_back(Op::insert_edge(op.c1, op.c1));
      break;
    case OpKind::delete_edge:
      for (Index e = 0; e < op.edge.value && out.size() < 8; ++e)
        if (rs.has_edge(EdgeId{e})) out.push_back(Op::delete_edge(EdgeId{e}));
      break;
  }
  return out;
}

}  // namespace

Script shrink_script(Script s, const std::function<bool(const Script&)>& fails) {
  auto try_candidate = [&](const Script& candidate) {
    return !candidate.empty() && candidate.size() <= s.size() && valid(candidate) &&
           fails(candidate);
  };
  for (int round = 0; round < 3; ++round) {
    const Script before = s;
    // 1. delta debugging over statements, each with what depends on it
    for (std::size_t chunk = std::max<std::size_t>(s.size() / 2, 1);;
         chunk = std::max<std::size_t>(chunk / 2, 1)) {
      bool reduced = true;
      while (reduced) {
        reduced = false;
        for (std::size_t start = 0; start < s.size(); start += chunk) {
          std::vector<char> drop(s.size(), 0);
          for (std::size_t i = start; i < std::min(s.size(), start + chunk); ++i) drop[i] = 1;
          const Script candidate = without(s, drop);
          if (candidate.size() < s.size() && try_candidate(candidate)) {
            s = candidate;
            reduced = true;
            break;
          }
        }
      }
      if (chunk == 1) break;
    }
    // 2. the components the failing statement never touches
    if (const Script candidate = without(s, unrelated(s));
        candidate.size() < s.size() && try_candidate(candidate))
      s = candidate;
    // 3. lower ids and simpler corners, one statement at a time
    for (std::size_t i = 0; i < s.size(); ++i)
      for (const Op& op : simpler(s, i)) {
        Script candidate = s;
        candidate[i] = op;
        if (try_candidate(candidate)) {
          s = std::move(candidate);
          break;
        }
      }
    if (s == before) break;
  }
  return s;
}

}  // namespace topofuzz::diff
