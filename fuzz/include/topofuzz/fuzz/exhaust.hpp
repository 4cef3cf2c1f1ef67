// Bounded-exhaustive verification (`topofuzz exhaust`, docs/exhaust.md): every connected map
// with 1 … N edges, once up to orientation-preserving isomorphism, generated through the four
// operators and checked against the literature's counts; then every operator instance on
// every map (and on a map beside a point-sphere, and joining two maps) under every face policy
// in CheckedMesh with every oracle, and every map dismantled back to the empty mesh.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "topofuzz/kernel/script.hpp"

namespace topofuzz::exhaust {

/// One map up to isomorphism.
struct Map {
  Script build;  ///< CREATEVERTEX and INSERTEDGE statements from the empty mesh that build it
  int edges = 0, vertices = 0, faces = 0, genus = 0;
  std::uint64_t automorphisms = 1;  ///< orientation-preserving automorphisms
  /// The rooted maps it stands for: 2n / |Aut| (the group acts freely on the 2n darts).
  [[nodiscard]] std::uint64_t rooted() const {
    return 2u * static_cast<unsigned>(edges) / automorphisms;
  }
};

struct Enumeration {
  int max_edges = 0;
  std::vector<std::vector<Map>> by_edges;  ///< by_edges[n]: the maps with n edges (n >= 1)
  std::uint64_t candidates = 0;            ///< grown maps coded (before deduplication)
  double seconds = 0;
};

/// Grows every map with n edges by one INSERTEDGE at every unordered pair of corners (the same
/// gap included) and by a pendant edge to a new point-sphere at every corner, starting from a
/// point-sphere, and keeps one map per canonical form. Every connected map with n + 1 edges
/// arises so (delete an edge that is not a bridge, or a leaf of a tree), which the counts
/// confirm. Throws std::invalid_argument for max_edges outside 1 … kMaxEdges.
Enumeration enumerate_maps(int max_edges);

/// The largest N accepted (N = 8 takes hours; 9 would take days and 30 GB).
inline constexpr int kMaxEdges = 8;
/// What `exhaust --max-edges n` is expected to cost: a sentence with time and memory.
std::string expected_cost(int n);

/// One row of the counts: maps with `edges` edges, `faces` faces, genus `genus`.
struct CountRow {
  int edges = 0, faces = 0, genus = 0;
  std::uint64_t unrooted = 0, rooted = 0;
  std::uint64_t expected = 0;  ///< rooted maps by the recurrence of Carrell and Chapuy
};
/// Every (n, f, g) with a map or a nonzero expected count, n = 1 … max_edges.
std::vector<CountRow> count_rows(const Enumeration& e);

/// Operator instances applied (accepted) and rejected, per operator.
struct Instances {
  std::uint64_t create_vertex = 0, delete_vertex = 0, insert_edge = 0, delete_edge = 0;
  std::uint64_t rejected = 0;  ///< invalid instances, rejected by kernel and model, nothing changed
  Instances& operator+=(const Instances& o);
  [[nodiscard]] std::uint64_t applied() const {
    return create_vertex + delete_vertex + insert_edge + delete_edge;
  }
};

/// A failed check: the policy, the script from the empty mesh that shows it (its last
/// statement is the instance), and the oracle's message.
struct Failure {
  std::string policy;
  Script script;
  std::string message;
};

struct CheckOptions {
  std::vector<std::string> policies = {"implicit", "linear", "balanced", "hybrid"};
  unsigned jobs = 1;          ///< forked workers, maps split between them
  bool point_spheres = true;  ///< also a map beside a point-sphere
  bool joins = true;          ///< also every pair of maps with at most N edges in all, joined
  bool dismantle = true;      ///< delete every map back to the empty mesh
  std::size_t max_failures = 20;
};

struct CheckResult {
  Instances instances;  ///< per instance once (each is checked under every policy)
  std::vector<Failure> failures;
  double seconds = 0;
};

/// Runs every instance on every map of `e` under every policy of `o`.
/// `progress(done, total)` is told the maps done (from the parent, with jobs > 1).
CheckResult check_all(const Enumeration& e, const CheckOptions& o,
                      const std::function<void(std::size_t, std::size_t)>& progress = {});

// ---- the instances, shared with the exhaustive differential (diff/exhaust.hpp) ------------

/// What one instance runs: a script from the empty mesh (the map's build, maybe a second map
/// or a point-sphere, then the instance's operator as its last statement).
struct Case {
  Script script;
  std::size_t map = 0;  ///< index of the map (in all maps, by edges then discovery)
};
/// The valid instances (no rejected ones) on every map, point-sphere state and join, grouped
/// by map in order: what `exhaust --against` gives each library.
std::vector<Case> valid_cases(const Enumeration& e, const CheckOptions& o);

/// All maps of `e` in order (by edges, then discovery).
std::vector<const Map*> all_maps(const Enumeration& e);

/// `script` with its vertex and edge ids shifted (a second map built beside a first).
Script shifted(const Script& script, Index vertices, Index edges);

}  // namespace topofuzz::exhaust
