// The differential engine: the same operator sequences through the reference kernel and an
// adapter, compared after every step, with every disagreement, crash or validator verdict
// that contradicts the reference turned into an event.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "topofuzz/diff/adapter.hpp"
#include "topofuzz/fuzz/campaign.hpp"
#include "topofuzz/kernel/kernel.hpp"

namespace topofuzz::diff {

/// What an operator would do to the reference mesh, in the terms of Capabilities.
struct Features {
  bool self_loop = false, multi_edge = false, one_gon = false, two_gon = false;
  bool merge_faces = false, same_face_delete = false, delete_vertex = false;
};
/// Applies `op` to a copy of `m` and looks at the result. `op` must be valid on `m`.
Features classify(const LinearMesh& m, const Op& op);
/// The first feature of `f` that `c` does not declare ("self_loop", …), or "" when none.
std::string unsupported_feature(const Capabilities& c, const Features& f);

struct DiffOptions {
  std::uint64_t seed = 1;
  unsigned sequence_length = 60;  ///< statements per sequence
  Index max_vertices = 8;
  Index max_edges = 16;
  std::uint64_t max_operators = 0;     ///< stop after this many operators per adapter (0: none)
  double max_seconds = 0;              ///< stop after this long in all (0: none)
  bool isolate = true;                 ///< run each sequence in a forked worker
  unsigned timeout_seconds = 20;       ///< a worker that takes longer is a "hang" finding
  bool library_verdicts = true;        ///< run the library's own checkers on every state
  bool stop_at_first_finding = false;  ///< end the campaign after the first (shrunk) finding
  /// The generator options these translate to (no rejected operators: libraries do not
  /// validate their arguments, the reference kernel's rejections are tested elsewhere).
  [[nodiscard]] gen::CampaignOptions generator() const;
};

/// One thing that went wrong.
struct Event {
  std::string kind;  ///< disagreement | crash | hang | exception | validator_rejects_valid |
                     ///< validator_accepts_invalid
  std::string
      check;  ///< the comparison ("rotation", "faces", …), the library checker, or the signal
  std::size_t statement = 0;  ///< index of the operator after which it happened
  std::string op;             ///< that operator as an .ops statement
  std::string route;          ///< how the adapter did that operator
  std::string expected, actual;
  /// library | kind | check | message with the numbers blanked: equal signatures are one
  /// finding.
  [[nodiscard]] std::string signature(const std::string& library) const;
  [[nodiscard]] bool fatal() const { return kind != "validator_rejects_valid"; }
};

struct LockstepStats {
  std::uint64_t operators = 0;                       ///< applied to both sides
  std::map<std::string, std::uint64_t> unsupported;  ///< skipped, by feature
  std::map<std::string, std::uint64_t> routes;       ///< how the adapter did them
};

struct LockstepResult {
  std::vector<Event> events;  ///< non-fatal ones first, at most one fatal event, last
  LockstepStats stats;
  Script script;  ///< the operators actually applied (the reproducer body)
};

/// The operators a choice list makes for an adapter with capabilities `caps`: an operator
/// with an undeclared feature is skipped (and counted), so the list stays in the domain.
/// `choice_of_op`, when given, receives for each operator the index of its choice.
Script decode_for(const Capabilities& caps, const std::vector<gen::Choice>& choices,
                  const DiffOptions& o, LockstepStats* stats = nullptr,
                  std::vector<std::size_t>* choice_of_op = nullptr);

/// Runs `script` on the reference and on `adapter` (cleared first), comparing after every
/// operator. Stops at the first fatal event. `at_statement` is told the index before each
/// operator (the forked worker keeps it in shared memory, so a crash names its operator).
LockstepResult run_lockstep(Adapter& adapter, const Script& script, const DiffOptions& o,
                            const std::function<void(std::size_t)>& at_statement = {});

/// The same in a forked worker: a signal, an abort or a timeout becomes a "crash" or "hang"
/// event at the operator it happened in. With o.isolate false, runs in-process.
LockstepResult run_lockstep_isolated(const AdapterFactory& make, const Script& script,
                                     const DiffOptions& o);

/// Shapes of the final reference state worth naming in a finding ("self-loop", "2-gon",
/// "point-sphere", "vertex of degree 1", "edge with one face on both sides", "genus 1", …).
std::vector<std::string> shapes_of(const RotationSystem& rs);

}  // namespace topofuzz::diff
