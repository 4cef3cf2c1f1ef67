// The exhaustive differential (`topofuzz exhaust --against`, docs/exhaust.md): every valid
// operator instance on every map up to N edges (fuzz/exhaust.hpp) applied by each library
// after it built the map through its own operators, compared with the reference as `topofuzz
// diff` compares, with the library's checkers; each map also loaded directly (Adapter::load)
// and compared. One forked worker per map (a crash costs that map's worker: the instance it
// died in is run again alone for its event, the others go on in a new worker).
#pragma once

#include <functional>
#include <vector>

#include "topofuzz/diff/campaign.hpp"
#include "topofuzz/fuzz/exhaust.hpp"

namespace topofuzz::diff {

struct ExhaustDiffResult {
  std::vector<AdapterStats> adapters;  ///< sequences: instances run; operators: applied
  std::vector<Finding> findings;       ///< one per signature, from the first (smallest) instance
  double seconds = 0;
};

/// Runs every case (exhaust::valid_cases) whose operators stay inside each adapter's declared
/// capabilities (and o.domain); the others are counted as unsupported by feature. A finding's
/// reproducer is its case up to the event, shrunk when o.shrink_operators.
/// With `jobs` > 1 (and o.isolate) the maps are split between that many forked processes; the
/// findings are the same as with one. `progress(adapter, maps done, maps)` is told the progress.
ExhaustDiffResult run_exhaustive_diff(
    const std::vector<AdapterFactory>& adapters, const std::vector<exhaust::Case>& cases,
    const DiffOptions& o, unsigned jobs = 1,
    const std::function<void(std::size_t, std::size_t, std::size_t)>& progress = {});

}  // namespace topofuzz::diff
