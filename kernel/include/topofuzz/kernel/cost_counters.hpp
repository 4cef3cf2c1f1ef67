// Deterministic cost counters: the complexity gates and benchmarks fit these, never time.
#pragma once

#include <cstdint>

namespace topofuzz {

struct CostCounters {
  /// Darts stepped over while tracing or relabelling faces.
  std::uint64_t darts_visited = 0;
  /// Darts whose face id was rewritten.
  std::uint64_t darts_relabelled = 0;
  /// Tree nodes stepped over by the balanced face trees (split, join, root and position).
  std::uint64_t tree_nodes_visited = 0;

  bool operator==(const CostCounters&) const = default;
};

}  // namespace topofuzz
