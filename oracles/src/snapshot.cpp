#include "topofuzz/oracles/snapshot.hpp"

#include <algorithm>

#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz {

namespace {
std::vector<Index> canonical_cycle(std::vector<Index> r) {
  if (!r.empty()) std::rotate(r.begin(), std::min_element(r.begin(), r.end()), r.end());
  return r;
}
}  // namespace

RotationSnapshot snapshot(const RotationSystem& rs) {
  RotationSnapshot s;
  s.rotations.resize(rs.vertex_id_bound());
  for (Index i = 0; i < rs.vertex_id_bound(); ++i) {
    if (!rs.has_vertex(VertexId{i})) continue;
    std::vector<Index> r;
    rs.for_each_dart_at(VertexId{i}, [&](Dart d) { r.push_back(d.value); });
    s.rotations[i] = canonical_cycle(std::move(r));
  }
  return s;
}

RotationSnapshot snapshot(const model::AdjacencyModel& m) {
  RotationSnapshot s;
  s.rotations.resize(static_cast<std::size_t>(m.vertex_bound()));
  for (int v = 0; v < m.vertex_bound(); ++v) {
    if (!m.has_vertex(v)) continue;
    std::vector<Index> r;
    for (const auto& d : m.rotation(v)) r.push_back(static_cast<Index>(2 * d.edge + (d.plus ? 0 : 1)));
    s.rotations[static_cast<std::size_t>(v)] = canonical_cycle(std::move(r));
  }
  return s;
}

RotationSnapshot rename_edge(const RotationSnapshot& s, Index from, Index to, bool flip) {
  RotationSnapshot out = s;
  for (auto& r : out.rotations) {
    if (!r) continue;
    for (Index& d : *r)
      if ((d >> 1) == from) d = 2 * to + ((d & 1u) ^ (flip ? 1u : 0u));
    *r = canonical_cycle(std::move(*r));
  }
  return out;
}

std::string describe_rotation(const std::optional<std::vector<Index>>& r) {
  if (!r) return "deleted";
  std::string s = "(";
  for (std::size_t i = 0; i < r->size(); ++i) {
    if (i) s += ' ';
    s += to_string(Dart{(*r)[i]});
  }
  return s + ")";
}

Verdict compare_rotations(const RotationSnapshot& expected, const RotationSnapshot& actual,
                          const std::string& oracle, const std::string& expected_name,
                          const std::string& actual_name) {
  const std::size_t n = std::max(expected.rotations.size(), actual.rotations.size());
  for (std::size_t v = 0; v < n; ++v) {
    const auto a = v < expected.rotations.size() ? expected.rotations[v] : std::nullopt;
    const auto b = v < actual.rotations.size() ? actual.rotations[v] : std::nullopt;
    if (a != b)
      return violated(oracle, "same_rotations",
                      "rotation at v" + std::to_string(v) + ": " + expected_name + " has " +
                          describe_rotation(a) + ", " + actual_name + " has " +
                          describe_rotation(b));
  }
  return std::nullopt;
}

}  // namespace topofuzz
