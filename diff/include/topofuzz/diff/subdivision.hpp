// The schemes' differential comparison (docs/schemes.md, "The libraries"): a library's
// subdivision method, run in a forked worker on a closed polygon mesh, against the topofuzz
// scheme it must match, up to orientation-preserving isomorphism (canonical.hpp), with the
// scheme's count formula and the library's own checkers on its result.
#pragma once

#include <string>
#include <vector>

#include "topofuzz/diff/adapter.hpp"
#include "topofuzz/diff/campaign.hpp"
#include "topofuzz/oracles/euler.hpp"

namespace topofuzz::diff {

struct SubdivisionOptions {
  unsigned levels = 1;
  unsigned timeout_seconds = 120;
};

/// One comparison. `outcome`:
/// - "agrees": the library's result is valid, its checkers accept it, and it is isomorphic
///   to the scheme's;
/// - "differs": valid but another surface or another map (`detail` says how: counts, or
///   isomorphic only to the mirror image, or not at all);
/// - "invalid": what the library holds is no valid half-edge structure, or its own checkers
///   reject it;
/// - "crash", "hang": the worker died (`detail`: signal, frames);
/// - "refused": the library did not build the input (an add_face returned null) or the method
///   reported failure, so there was nothing to compare.
/// `outside` is set when the input is outside the method's documented domain
/// (`outside_why` quotes it): there the outcome is an observation, not a finding.
struct SubdivisionOutcome {
  std::string input, adapter, version, method, scheme;
  unsigned levels = 1;
  std::string outcome, detail;
  bool outside = false;
  std::string outside_why;
  Counts expected, got;
  std::string log;  ///< the worker's stderr when it died
};

/// Runs `method` of the adapter `make` makes on `soup` (a closed polygon mesh whose strict
/// reading is `input`) and compares with the scheme. The scheme must hold `input` in its domain
/// (require_scheme_domain). A hang or crash of the library ends only the worker.
SubdivisionOutcome compare_subdivision(const AdapterFactory& make, const SubdivisionMethod& method,
                                       const std::string& input_name, const RotationSystem& input,
                                       const PolygonSoup& soup,
                                       const SubdivisionOptions& options = {});

}  // namespace topofuzz::diff
