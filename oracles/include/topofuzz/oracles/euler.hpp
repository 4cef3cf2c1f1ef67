// Euler–Poincaré per component: V - E + F = 2 - 2g with g a non-negative integer.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "topofuzz/oracles/violation.hpp"

namespace topofuzz {

class RotationSystem;

struct ComponentSummary {
  long long vertices = 0, edges = 0, faces = 0;
  long long chi = 0;    ///< vertices - edges + faces
  long long genus = 0;  ///< (2 - chi) / 2
};

/// V, E, F, C, G of a whole mesh.
struct Counts {
  long long V = 0, E = 0, F = 0, C = 0, G = 0;
  bool operator==(const Counts&) const = default;
  [[nodiscard]] long long chi() const { return V - E + F; }
};
std::string to_string(const Counts& c);

struct EulerSummary {
  std::vector<ComponentSummary> components;  ///< in order of their smallest vertex id
  Counts totals;
};

/// Components by its own union-find, faces by tracing, so it does not trust the kernel's
/// queries.
EulerSummary euler_summary(const RotationSystem& rs);

/// Every component's chi is even and at most 2 (so its genus is a non-negative integer), and
/// the totals add up: V - E + F = 2C - 2G.
Verdict check_euler(const EulerSummary& s);

}  // namespace topofuzz
