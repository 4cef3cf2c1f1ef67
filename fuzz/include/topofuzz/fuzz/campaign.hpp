// The in-process campaign (`topofuzz fuzz`): seeded random operator sequences run under every
// chosen face policy and the adjacency model with every oracle after every operator; a
// failure is shrunk to a minimal .ops reproducer. Works without clang.
//
// A sequence is a list of choice records, one per statement. A record is decoded against the
// current mesh (operator kind, then indices taken modulo what exists), so every list of
// records is a valid operator sequence: shrinking can drop any statement (delta debugging
// over statements) and lower any choice (towards simpler corners) and stay valid.
//
// Isolation: the campaign runs every sequence, and every shrinking trial, in a forked worker
// process (one worker serves batches of sequences and single trials until it dies: no fork
// per sequence), so that a crash (a fatal signal, a sanitizer report, an escaped exception)
// or a hang (a run beyond its time limit) of the code under test is a finding with a
// reproducer, not the end of the campaign.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "topofuzz/composite/composite.hpp"
#include "topofuzz/kernel/holes.hpp"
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

/// One decoded statement: a minimal operator, or a composite statement (`composite` set; `op`
/// unused then).
struct Statement {
  Op op;
  std::optional<CompositeOp> composite;
  bool compact = false;  ///< Mesh::compact() (`op` and `composite` unused then)
  bool operator==(const Statement&) const = default;
};
/// The .ops line: `E 0+ v1`, `split_edge 3`, `compact`.
[[nodiscard]] std::string to_string(const Statement& s);

/// Relative weights of the four operators and of composite statements (docs/composites.md):
/// a composite statement is one of the catalog's entries with operands drawn as the native
/// lockstep draws them (composite/draw.hpp); when the draw's precondition fails, or the result
/// would pass max_vertices or max_edges, the statement is a minimal operator instead.
struct OperatorMix {
  unsigned create_vertex = 2, delete_vertex = 1, insert_edge = 6, delete_edge = 3;
  unsigned composite = 3;
  /// `compact` statements (Mesh::compact(), then the ids it gives), drawn only when some id
  /// is dead (a compaction that moves nothing is a minimal operator instead).
  unsigned compact = 1;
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
  /// The whole-mesh oracles run after every K-th operator and at the end of each sequence;
  /// the incremental ones after every operator (oracles/lockstep.hpp). 1: every oracle after
  /// every operator.
  unsigned check_every = 8;
  /// No oracle and no model: only the decoding and the policies (the measure of what checking
  /// costs; nothing can fail but a crash or a hang).
  bool unchecked = false;
  /// The engine before the shared lockstep: every policy its own CheckedMesh with every
  /// whole-mesh oracle after every operator (check_every and unchecked ignored). An
  /// independent harness, and the baseline of the throughput report.
  bool per_policy_oracles = false;
  /// The campaign's time budget (0: none): nothing runs past it, shrinking included; a
  /// finding whose shrinking it cuts short keeps the smallest failing list found so far.
  double max_seconds = 0;
  bool stop_at_first_failure = true;

  /// Run sequences and shrinking trials in a forked worker (crash and hang isolation). Off,
  /// everything runs in this process, as a debugger wants it, and a crash or a hang of the
  /// code under test is the campaign's.
  bool isolate = true;
  /// A sequence that runs longer is a hang (seconds; with a time budget, at most half of it,
  /// so that a hang is found and reported within the budget).
  double timeout_seconds = 10;
  /// The limit of each shrinking trial (seconds; at most the sequence limit). Shrinking a hang
  /// gives each trial the sequence limit instead.
  double trial_timeout_seconds = 2;
  /// Shrinking one finding stops after this long (seconds, 0: no limit), keeping the smallest
  /// failing list found so far.
  double max_shrink_seconds = 60;
  /// Forked processes the campaign is split over (sequence i to process i mod jobs, each with
  /// its own worker and an equal share of the operator budget; the same time budget), merged
  /// into one result. Each stops at its own first failure. Needs `isolate`.
  unsigned jobs = 1;
  /// Set by the parallel campaign: this process runs the sequences i with i % shares == share.
  unsigned share = 0, shares = 1;
  /// The campaign's index of this process's sequence `local`.
  [[nodiscard]] std::uint64_t sequence_index(std::uint64_t local) const {
    return local * shares + share;
  }
  /// Test hook (planted faults): called after every statement of every run, in the worker
  /// when isolated, with the statement's index, its operator and the mesh after it. An
  /// OracleFailure it throws is a failure of that statement, as an oracle's would be.
  std::function<void(std::size_t statement, const Statement& s, const RotationSystem& rs)>
      after_operator;
};

/// The operator a choice makes on `rs`. When `c.invalid % 16 == 15` it is one that must be
/// rejected (DELETEVERTEX on a vertex with darts, a vertex corner on a vertex with darts, a
/// deleted or never-created edge), and `*must_reject` is set.
Op decode(const Choice& c, const RotationSystem& rs, const CampaignOptions& o,
          bool* must_reject = nullptr);

/// The statement a choice makes on `rs` with hole flags `holes`: with weight
/// `o.mix.composite` among the operators' weights a composite statement (its kind
/// `c.second % kCompositeKinds`, its operands drawn from a generator seeded by the other
/// fields) whose preconditions hold, else decode()'s minimal operator.
Statement decode_statement(const Choice& c, const RotationSystem& rs, const HoleFlags& holes,
                           const CampaignOptions& o, bool* must_reject = nullptr);

/// What failed: an oracle or lockstep check, or (isolated runs only) a crash or a hang of the
/// code under test.
enum class FailureKind { oracle, crash, hang };

/// Runs a choice list under every chosen policy, in this process; the first failure as
/// "oracle: message" with the index of the failing statement, or nullopt.
struct Failure {
  std::size_t statement = 0;  ///< the failing statement (a crash's or a hang's: the one running)
  /// e.g. "postcondition/counts", "lockstep/same_policies", "crash/SIGSEGV", "hang/timeout"
  std::string oracle;
  std::string message;
  FailureKind kind = FailureKind::oracle;
};
std::optional<Failure> run_choices(const std::vector<Choice>& choices, const CampaignOptions& o);

/// The seed of sequence `seq` in a campaign seeded `seed`.
std::uint64_t sequence_seed(std::uint64_t seed, std::uint64_t seq);
/// The random choice list of a sequence; without `allow_invalid` no choice asks for an
/// operator that must be rejected.
std::vector<Choice> random_choices(std::uint64_t sequence_seed, unsigned length,
                                   bool allow_invalid = true);

/// The statements a choice list makes (decoded on a plain mesh with hole flags).
std::vector<Statement> decode_all(const std::vector<Choice>& choices, const CampaignOptions& o);

/// Delta debugging over statements, then over choice values, keeping `fails` true.
std::vector<Choice> shrink(std::vector<Choice> choices,
                           const std::function<bool(const std::vector<Choice>&)>& fails);

struct CampaignResult {
  std::uint64_t operators = 0, sequences = 0, failures = 0;
  std::uint64_t crashes = 0, hangs = 0;  ///< of the failures (findings while shrinking included)
  double seconds = 0;
  /// For each failure: the shrunk reproducer (.ops text with comments) and what failed.
  struct Finding {
    std::uint64_t sequence = 0;  ///< the campaign's index of the sequence that failed
    std::uint64_t sequence_seed = 0;
    std::vector<Choice> choices;  ///< the reproducer's choice list (run_choices replays it)
    Failure failure;
    std::string ops;
    std::size_t statements = 0;  ///< statements in the shrunk reproducer
    bool shrunk = true;          ///< false when a time limit cut shrinking short
    std::string log;  ///< a crashing worker's stderr (a sanitizer's report): at most 64 KiB
  };
  std::vector<Finding> findings;
};

/// Progress callback: called about every 0.2 s and at the end.
using Progress = std::function<void(const CampaignResult&, bool final)>;

/// The whole campaign. Deterministic for a given seed and options (time limits aside: a
/// hang is a time-out, and a time budget can cut shrinking short).
CampaignResult run_campaign(const CampaignOptions& o, const Progress& progress = {});

}  // namespace topofuzz::gen
