// The in-process campaign (`topofuzz fuzz`): seeded random operator sequences run under every
// chosen face policy and the adjacency model with every oracle after every operator; a
// failure is shrunk to a minimal .ops reproducer. Works without clang.
//
// A sequence is a list of choice records, one per statement. A record is decoded against the
// current mesh (operator kind, then indices taken modulo what exists), so every list of
// records is a valid operator sequence: shrinking can drop any statement (delta debugging
// over statements) and lower any choice (towards simpler corners) and stay valid.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "topofuzz/kernel/kernel.hpp"

namespace topofuzz::gen {

/// One statement's choices.
struct Choice {
  std::uint8_t kind = 0;     ///< which operator (weighted by the mix)
  std::uint16_t first = 0;   ///< the vertex, edge or first corner, modulo what exists
  std::uint8_t how = 0;      ///< second corner: 0 the same gap, 1 on the same face, 2+ any
  std::uint8_t steps = 0;    ///< for "same face": steps along the boundary
  std::uint16_t second = 0;  ///< the second corner, modulo what exists
  std::uint8_t invalid = 0;  ///< 1 in 16: an operator that must be rejected (see decode)
  bool operator==(const Choice&) const = default;
};

/// Relative weights of the four operators.
struct OperatorMix {
  unsigned create_vertex = 2, delete_vertex = 1, insert_edge = 6, delete_edge = 3;
};

/// Relative weights of the ways the second corner of an INSERTEDGE is drawn: the same gap as
/// the first, another corner on the first corner's face (a split), or any corner. The
/// default {1, 1, 2} is the historical draw, so seeds keep their sequences.
struct CornerMix {
  unsigned same_gap = 1, same_face = 1, any = 2;
};

struct CampaignOptions {
  std::uint64_t seed = 1;
  std::vector<std::string> policies = {"implicit", "linear", "balanced", "hybrid"};
  OperatorMix mix;
  CornerMix corners;
  Index max_vertices = 12;
  Index max_edges = 32;
  unsigned sequence_length = 200;   ///< statements per sequence
  std::uint64_t max_operators = 0;  ///< stop after this many operators (0: no limit)
  double max_seconds = 0;           ///< stop after this long (0: no limit)
  bool stop_at_first_failure = true;
};

/// The operator a choice makes on `rs`. When `c.invalid % 16 == 15` it is one that must be
/// rejected (DELETEVERTEX on a vertex with darts, a vertex corner on a vertex with darts, a
/// deleted or never-created edge), and `*must_reject` is set.
Op decode(const Choice& c, const RotationSystem& rs, const CampaignOptions& o,
          bool* must_reject = nullptr);

/// Runs a choice list under every chosen policy; the first failure as "oracle: message" with
/// the index of the failing statement, or nullopt.
struct Failure {
  std::size_t statement = 0;
  std::string oracle;  ///< e.g. "postcondition/counts", "lockstep/same_policies"
  std::string message;
};
std::optional<Failure> run_choices(const std::vector<Choice>& choices, const CampaignOptions& o);

/// The seed of sequence `seq` in a campaign seeded `seed`.
std::uint64_t sequence_seed(std::uint64_t seed, std::uint64_t seq);
/// The random choice list of a sequence; without `allow_invalid` no choice asks for an
/// operator that must be rejected.
std::vector<Choice> random_choices(std::uint64_t sequence_seed, unsigned length,
                                   bool allow_invalid = true);

/// The operators a choice list makes (decoded on a plain mesh).
Script decode_all(const std::vector<Choice>& choices, const CampaignOptions& o);

/// Delta debugging over statements, then over choice values, keeping `fails` true.
std::vector<Choice> shrink(std::vector<Choice> choices,
                           const std::function<bool(const std::vector<Choice>&)>& fails);

struct CampaignResult {
  std::uint64_t operators = 0, sequences = 0, failures = 0;
  double seconds = 0;
  /// For each failure: the shrunk reproducer (.ops text with comments) and what failed.
  struct Finding {
    std::uint64_t sequence_seed = 0;
    Failure failure;
    std::string ops;
    std::size_t statements = 0;  ///< statements in the shrunk reproducer
  };
  std::vector<Finding> findings;
};

/// Progress callback: called about every 0.2 s and at the end.
using Progress = std::function<void(const CampaignResult&, bool final)>;

/// The whole campaign. Deterministic for a given seed and options (time limits aside).
CampaignResult run_campaign(const CampaignOptions& o, const Progress& progress = {});

}  // namespace topofuzz::gen
