// Canonical rotations: every vertex's cyclic dart order, rotated to start at its smallest
// dart id. Two meshes are the same rotation system exactly when their snapshots are equal.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "topofuzz/kernel/handles.hpp"
#include "topofuzz/oracles/adjacency_model.hpp"
#include "topofuzz/oracles/violation.hpp"

namespace topofuzz {

class RotationSystem;

struct RotationSnapshot {
  /// Per vertex id: its canonical rotation, nullopt when the vertex is deleted.
  std::vector<std::optional<std::vector<Index>>> rotations;
  bool operator==(const RotationSnapshot&) const = default;
};

RotationSnapshot snapshot(const RotationSystem& rs);
RotationSnapshot snapshot(const model::AdjacencyModel& m);

/// The snapshot with edge `from` renamed to `to` (its darts swapped when `flip`).
RotationSnapshot rename_edge(const RotationSnapshot& s, Index from, Index to, bool flip);

/// Names the first vertex whose rotation differs.
Verdict compare_rotations(const RotationSnapshot& expected, const RotationSnapshot& actual,
                          const std::string& oracle, const std::string& expected_name,
                          const std::string& actual_name);

std::string describe_rotation(const std::optional<std::vector<Index>>& r);

}  // namespace topofuzz
