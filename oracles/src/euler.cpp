#include "topofuzz/oracles/euler.hpp"

#include <numeric>

#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz {

std::string to_string(const Counts& c) {
  return "V=" + std::to_string(c.V) + " E=" + std::to_string(c.E) + " F=" + std::to_string(c.F) +
         " C=" + std::to_string(c.C) + " G=" + std::to_string(c.G);
}

EulerSummary euler_summary(const RotationSystem& rs) {
  std::vector<Index> parent(rs.vertex_id_bound());
  std::iota(parent.begin(), parent.end(), Index{0});
  auto find = [&](Index v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (Index i = 0; i < rs.edge_id_bound(); ++i) {
    const EdgeId e{i};
    if (!rs.has_edge(e)) continue;
    parent[find(rs.origin(Dart::plus(e)).value)] = find(rs.origin(Dart::minus(e)).value);
  }
  std::vector<long long> slot(rs.vertex_id_bound(), -1);
  EulerSummary s;
  auto comp = [&](Index v) -> ComponentSummary& {
    const Index r = find(v);
    if (slot[r] < 0) {
      slot[r] = static_cast<long long>(s.components.size());
      s.components.emplace_back();
    }
    return s.components[static_cast<std::size_t>(slot[r])];
  };
  for (Index i = 0; i < rs.vertex_id_bound(); ++i) {
    if (!rs.has_vertex(VertexId{i})) continue;
    auto& c = comp(i);
    ++c.vertices;
    if (rs.is_isolated(VertexId{i})) ++c.faces;  // its point-sphere
  }
  std::vector<bool> traced(rs.dart_id_bound(), false);
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    const Dart d{i};
    if (!rs.has_dart(d)) continue;
    auto& c = comp(rs.origin(d).value);
    if (d.is_plus()) ++c.edges;
    if (traced[i]) continue;
    ++c.faces;
    Dart x = d;
    std::size_t guard = 0;
    do {
      traced[x.value] = true;
      x = rs.phi(x);
    } while (x != d && ++guard <= rs.dart_count());
  }
  for (auto& c : s.components) {
    c.chi = c.vertices - c.edges + c.faces;
    c.genus = (2 - c.chi) / 2;
    s.totals.V += c.vertices;
    s.totals.E += c.edges;
    s.totals.F += c.faces;
    s.totals.G += c.genus;
  }
  s.totals.C = static_cast<long long>(s.components.size());
  return s;
}

Verdict check_euler(const EulerSummary& s) {
  for (std::size_t i = 0; i < s.components.size(); ++i) {
    const auto& c = s.components[i];
    if (c.chi > 2 || (2 - c.chi) % 2 != 0)
      return violated("euler", "genus_is_natural",
                      "component " + std::to_string(i) + " has V=" + std::to_string(c.vertices) +
                          " E=" + std::to_string(c.edges) + " F=" + std::to_string(c.faces) +
                          ", chi=" + std::to_string(c.chi) +
                          ": (2 - chi)/2 is not a non-negative integer");
  }
  const Counts& t = s.totals;
  if (t.chi() != 2 * t.C - 2 * t.G)
    return violated("euler", "totals", to_string(t) + ": V - E + F != 2C - 2G");
  return std::nullopt;
}

}  // namespace topofuzz
