// The differential engine: the same operator sequences through the reference kernel and an
// adapter, compared after every step, with every disagreement, crash or validator verdict
// that contradicts the reference turned into an event.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "topofuzz/diff/adapter.hpp"
#include "topofuzz/fuzz/campaign.hpp"
#include "topofuzz/kernel/kernel.hpp"

namespace topofuzz::diff {

/// What an operator instance would do to the reference mesh: one flag per field of
/// Capabilities, under the same name (feature_names()).
struct Features {
  bool self_loops = false, multi_edges = false, one_gons = false, two_gons = false;
  bool same_corner = false, point_sphere_corner = false, merge_faces = false, handles = false,
       join_components = false;
  bool same_face_delete = false, delete_bridge = false, delete_handle = false,
       delete_self_loop = false, delete_to_point_sphere = false;
  bool delete_vertex = false;
};
/// One feature: its name (the field's), the two fields, and what it means.
struct FeatureInfo {
  const char* name;
  bool Features::*feature;
  bool Capabilities::*capability;
  const char* meaning;
};
/// Every feature, in a fixed order.
const std::vector<FeatureInfo>& feature_table();
/// Applies `op` to a copy of `m` and looks at the result. `op` must be valid on `m`.
Features classify(const LinearMesh& m, const Op& op);
/// The first feature of `f` that `c` does not declare ("self_loops", …), or "" when none.
std::string unsupported_feature(const Capabilities& c, const Features& f);
/// Both: what `a` and `b` declare.
Capabilities intersect(const Capabilities& a, const Capabilities& b);

/// A user's rule for classifying findings (a findings policy file, docs/findings-policy.md),
/// or a row of the built-in table. Empty fields match anything; the first matching rule wins.
struct FindingRule {
  std::string id;              ///< exactly this finding id
  std::string library;         ///< adapter name
  std::string kind;            ///< event kind
  std::string check;           ///< prefix of the check
  std::string rule;            ///< the violated rule, exactly
  std::string contains;        ///< substring of the actual result
  std::string route;           ///< substring of the route (or of the operator or corruption)
  std::string classification;  ///< bug | limitation | convention | expected | outside_domain
  std::string explanation;
};

struct DiffOptions {
  std::uint64_t seed = 1;
  /// Operators applied per sequence. Choices that are not drawn (an undeclared feature) or
  /// that the adapter declines do not count: a campaign draws up to kDrawsPerOperator times
  /// as many, so a declining adapter still gets sequences of this length.
  unsigned sequence_length = 60;
  static constexpr unsigned kDrawsPerOperator = 4;
  gen::OperatorMix mix;    ///< relative weights of V, X, E, D
  gen::CornerMix corners;  ///< how the second corner of an INSERTEDGE is drawn
  Capabilities domain;     ///< further restricts every adapter's capabilities
  Index max_vertices = 8;
  Index max_edges = 16;
  std::uint64_t max_operators = 0;     ///< stop after this many operators per adapter (0: none)
  double max_seconds = 0;              ///< stop after this long in all (0: none)
  bool isolate = true;                 ///< run each sequence in a forked worker
  unsigned timeout_seconds = 20;       ///< a worker that takes longer is a "hang" finding
  bool library_verdicts = true;        ///< run the library's own checkers on every state
  bool stop_at_first_finding = false;  ///< end the campaign after the first (shrunk) finding
  /// Per adapter name: the `topofuzz diff` arguments that select it, for the replay line of
  /// every reproducer (default "--against NAME"; a plugin: "--adapter /abs/path.so").
  std::map<std::string, std::string> replay_args;
  /// Classification rules tried before the built-in table (a findings policy file).
  std::vector<FindingRule> policy;
  bool shrink_operators = true;  ///< after shrinking choices, shrink the operator script
  /// Forked processes the campaign's sequences are split over (sequence i to process i mod
  /// jobs, each with an equal share of the operator budget and the same time budget), merged
  /// into one result: a signature found by several keeps the earliest sequence's finding.
  /// Needs `isolate`.
  unsigned jobs = 1;
  /// Set by the parallel campaign: this process runs the sequences i with i % shares == share.
  unsigned share = 0, shares = 1;
  /// In a sanitizer build, run LeakSanitizer in every worker once its sequence is done (a
  /// leak becomes a finding). It scans the whole heap: about 0.1 s a sequence.
  bool leak_check = false;
  /// The generator options these translate to (no rejected operators: libraries do not
  /// validate their arguments, the reference kernel's rejections are tested elsewhere).
  [[nodiscard]] gen::CampaignOptions generator() const;
};

/// One thing that went wrong.
struct Event {
  std::string kind;  ///< disagreement | crash | hang | leak | exception |
                     ///< validator_rejects_valid | validator_accepts_invalid
  /// The comparison ("rotation", "faces", …), the library checker, the signal or the
  /// sanitizer's report kind.
  std::string check;
  /// The violated rule of that check (the validator's rule, the count that differs, …), or
  /// for a crash the place: the top frames of the stack or the sanitizer's location.
  std::string rule;
  std::size_t statement = 0;  ///< index of the operator after which it happened
  std::string op;             ///< that operator as an .ops statement
  std::string route;          ///< how the adapter did that operator
  std::string expected, actual;
  std::string log;  ///< what the worker printed on stderr (a sanitizer's report), if anything
  /// library | kind | check | rule | operator word | route (numbers blanked in verdicts):
  /// equal signatures are one finding.
  [[nodiscard]] std::string signature(const std::string& library) const;
  [[nodiscard]] bool fatal() const { return kind != "validator_rejects_valid"; }
};

struct LockstepStats {
  std::uint64_t operators = 0;                       ///< applied to both sides
  std::map<std::string, std::uint64_t> unsupported;  ///< not drawn: undeclared, by feature
  std::map<std::string, std::uint64_t> declined;     ///< declined by the adapter, by reason
  std::map<std::string, std::uint64_t> routes;       ///< how the adapter did them
};

struct LockstepResult {
  std::vector<Event> events;  ///< non-fatal ones first, at most one fatal event, last
  LockstepStats stats;
  Script script;  ///< the operators actually applied (the reproducer body)
  /// Per applied operator: the index of the choice (or script statement) it came from.
  std::vector<std::size_t> source;
  /// A script (not a choice list) stops at an operator the adapter declines: its index and
  /// the adapter's reason.
  std::optional<std::size_t> declined_at;
  std::string declined_reason;
};

/// The operators a choice list makes for an adapter with capabilities `caps` that declines
/// nothing: an operator with an undeclared feature is skipped (and counted), so the list
/// stays in the domain. `choice_of_op`, when given, receives for each operator the index of
/// its choice.
Script decode_for(const Capabilities& caps, const std::vector<gen::Choice>& choices,
                  const DiffOptions& o, LockstepStats* stats = nullptr,
                  std::vector<std::size_t>* choice_of_op = nullptr);

/// Runs `script` on the reference and on `adapter` (cleared first), comparing after every
/// operator. Stops at the first fatal event, or at an operator the adapter declines (the
/// statements after it may name what it would have made). `at_statement` is told the index
/// before each operator.
LockstepResult run_lockstep(Adapter& adapter, const Script& script, const DiffOptions& o,
                            const std::function<void(std::size_t)>& at_statement = {});

/// Decodes `choices` one at a time against the reference as it is (the adapter's declared
/// capabilities and o.domain decide what is drawn) and runs each operator on both sides. An
/// operator the adapter declines is skipped by the reference too, and the sequence goes on.
LockstepResult run_lockstep_choices(Adapter& adapter, const std::vector<gen::Choice>& choices,
                                    const DiffOptions& o);

/// The same in a forked worker: a signal, an abort, a sanitizer report, a leak or a timeout
/// becomes a "crash", "leak" or "hang" event at the operator it happened in, with the stack's
/// top frames and the worker's stderr. With o.isolate false, runs in-process.
LockstepResult run_lockstep_isolated(const AdapterFactory& make, const Script& script,
                                     const DiffOptions& o);
LockstepResult run_lockstep_choices_isolated(const AdapterFactory& make,
                                             const std::vector<gen::Choice>& choices,
                                             const DiffOptions& o);

/// After an operator: compares `adapter` with the reference `rs` and runs the library's own
/// checkers (with `library_verdicts`). The events of that state, each a copy of `base` (the
/// operator, its statement and route) with its kind and details: validator_rejects_valid ones,
/// or validator_accepts_invalid ones followed by the fatal disagreement (or exception) last.
std::vector<Event> check_state(const RotationSystem& rs, const Adapter& adapter,
                               const Event& base, bool library_verdicts,
                               const HoleFlags& holes = HoleFlags{});

/// Shapes of the final reference state worth naming in a finding ("self-loop", "2-gon",
/// "point-sphere", "vertex of degree 1", "edge with one face on both sides", "genus 1", …).
std::vector<std::string> shapes_of(const RotationSystem& rs);

}  // namespace topofuzz::diff
