#include "topofuzz/kernel/builders.hpp"

#include <map>
#include <string>
#include <utility>

namespace topofuzz {

RotationTarget rotations_from_polygons(Index vertex_count,
                                       const std::vector<std::vector<Index>>& faces) {
  std::map<std::pair<Index, Index>, Dart> dart_of;  // directed pair -> dart
  RotationTarget t;
  for (const auto& face : faces)
    for (std::size_t i = 0; i < face.size(); ++i) {
      const Index a = face[i], b = face[(i + 1) % face.size()];
      if (a >= vertex_count || b >= vertex_count)
        throw BuildError("vertex index out of range in a face");
      if (a == b) throw BuildError("a face repeats a vertex consecutively");
      if (dart_of.count({a, b})) throw BuildError("a directed edge is used twice");
      auto rev = dart_of.find({b, a});
      if (rev != dart_of.end()) {
        dart_of[{a, b}] = rev->second.rev();
      } else {
        dart_of[{a, b}] = Dart::plus(EdgeId{t.edge_count});
        ++t.edge_count;
      }
    }
  for (const auto& [ab, d] : dart_of)
    if (!dart_of.count({ab.second, ab.first})) throw BuildError("the mesh has a boundary edge");
  // next(b->a) = b->c for every corner a->b->c.
  std::map<Dart, Dart> next;
  for (const auto& face : faces)
    for (std::size_t i = 0; i < face.size(); ++i) {
      const Index a = face[i], b = face[(i + 1) % face.size()], c = face[(i + 2) % face.size()];
      next[dart_of.at({b, a})] = dart_of.at({b, c});
    }
  t.rotation.assign(vertex_count, {});
  std::map<Dart, bool> placed;
  for (const auto& [ab, d] : dart_of) {
    if (placed[d]) continue;
    std::vector<Dart> cycle;
    for (Dart x = d; !placed[x]; x = next.at(x)) {
      placed[x] = true;
      cycle.push_back(x);
    }
    if (!t.rotation[ab.first].empty())
      throw BuildError("vertex " + std::to_string(ab.first) +
                       " has more than one fan (not a manifold vertex)");
    t.rotation[ab.first] = std::move(cycle);
  }
  return t;
}

Script script_from_rotations(const RotationTarget& target, std::vector<Index>* reversed) {
  const auto n = static_cast<Index>(target.rotation.size());
  // position of every dart in its vertex's target rotation
  std::vector<std::pair<Index, std::size_t>> where(2 * std::size_t{target.edge_count},
                                                   {kNoIndex, 0});
  for (Index v = 0; v < n; ++v)
    for (std::size_t i = 0; i < target.rotation[v].size(); ++i) {
      const Dart d = target.rotation[v][i];
      if (d.value >= where.size() || where[d.value].first != kNoIndex)
        throw BuildError("dart " + to_string(d) + " is missing from the edge range or repeated");
      where[d.value] = {v, i};
    }
  for (const auto& w : where)
    if (w.first == kNoIndex) throw BuildError("a dart appears in no rotation");

  std::vector<bool> inserted(where.size(), false), flipped(target.edge_count, false);
  // The corner for dart d: right after its nearest inserted predecessor in the target.
  auto corner_for = [&](Dart d) {
    const auto [v, i] = where[d.value];
    const auto& rot = target.rotation[v];
    for (std::size_t k = 1; k < rot.size(); ++k) {
      const Dart p = rot[(i + rot.size() - k) % rot.size()];
      if (inserted[p.value]) return Corner::after(p);
    }
    return Corner::at_vertex(VertexId{v});
  };
  // How the script names a target dart: swapped on reversed edges.
  auto named = [&](Corner c) {
    if (c.is_vertex() || !flipped[c.dart().edge().value]) return c;
    return Corner::after(c.dart().rev());
  };
  Script s(n, Op::create_vertex());
  for (Index k = 0; k < target.edge_count; ++k) {
    const Dart plus = Dart::plus(EdgeId{k}), minus = Dart::minus(EdgeId{k});
    const Corner c1 = corner_for(plus);
    inserted[plus.value] = true;
    Corner c2 = corner_for(minus);
    if (c2 == Corner::after(plus)) {
      c2 = c1;  // the same gap: the rotation reads c1's dart, k+, k-
    } else if (where[plus.value].first == where[minus.value].first && c1 == c2 && !c1.is_vertex()) {
      // the target wants c1's dart, k-, k+: insert the loop reversed
      if (!reversed)
        throw BuildError("self-loop " + std::to_string(k) +
                         " must sit as k-, k+ in one gap; INSERTEDGE in id order cannot do that");
      flipped[k] = true;
      reversed->push_back(k);
    }
    inserted[minus.value] = true;
    s.push_back(Op::insert_edge(named(c1), named(c2)));
  }
  return s;
}

}  // namespace topofuzz
