// The differential campaign (`topofuzz diff`, the diff_fuzzer target, third-party gates):
// seeded sequences through every chosen adapter, each finding shrunk to a minimal .ops
// reproducer and deduplicated by signature; the corrupted-structure survey of validators;
// the findings report (reports/findings/: index.json, findings.md, reproducers).
#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "topofuzz/diff/engine.hpp"

namespace topofuzz::diff {

struct Finding {
  std::string id;         ///< library-kind-<8 hex of the signature>: stable across runs
  std::string signature;  ///< Event::signature
  std::string library, version;
  Event event;                      ///< in the shrunk reproducer
  std::vector<std::string> shapes;  ///< of the reference state where it happens
  std::string ops;                  ///< the reproducer, .ops text with a comment header
  std::size_t statements = 0;       ///< operators in the reproducer
  std::size_t original_statements = 0;
  std::uint64_t sequence = 0;           ///< which sequence of the campaign found it
  double seconds_to_find = 0;           ///< campaign time when it was first seen
  std::uint64_t sequences_to_find = 0;  ///< sequences run on its adapter until then
  double seconds_to_shrink = 0;
  std::string replay;          ///< the command that replays the reproducer
  std::string classification;  ///< bug | limitation | convention | unclassified
  std::string explanation;
  std::string reproducer;  ///< path relative to the findings folder, once written
  std::string standalone;  ///< a standalone program reproducing it, if there is one
  bool known = false;      ///< its signature is in the baseline
};

struct AdapterStats {
  std::string name, version;
  std::uint64_t operators = 0, sequences = 0;
  double seconds = 0;  ///< wall time spent on this adapter (workers included)
  std::map<std::string, std::uint64_t> unsupported, declined, routes;
  [[nodiscard]] std::uint64_t declined_total() const;
  /// True when the adapter declined more than a quarter of the instances drawn for it.
  [[nodiscard]] bool declines_dominate() const;
};

struct DiffResult {
  std::vector<AdapterStats> adapters;
  std::vector<Finding> findings;
  double seconds = 0;
  std::uint64_t seed = 0;
};

using DiffProgress = std::function<void(const DiffResult&, bool final)>;

/// Runs sequences seeded from o.seed through every adapter until the operator or time budget
/// is spent. A new signature is shrunk (delta debugging over the choice list, then over the
/// operators: statements, unrelated components, ids and corners; each trial in a worker) and
/// classified with o.policy, then the built-in table.
DiffResult run_diff_campaign(const std::vector<AdapterFactory>& adapters, const DiffOptions& o,
                             const DiffProgress& progress = {});

/// Fills a finding from the event and the reproducer body that shows it (which must be valid on
/// the reference): signature, id, shapes, replay line, classification and the .ops text.
void complete_finding(Finding& f, const Event& event, const Script& body, const AdapterStats& st,
                      const DiffOptions& o);

/// Re-runs a reproducer (or any valid script) on one adapter; the events it gives.
LockstepResult replay(const AdapterFactory& make, const Script& script, const DiffOptions& o);

/// Fills classification and explanation from the first matching rule of `policy`, then of
/// the built-in table; unknown signatures stay "unclassified".
void classify_finding(Finding& f, const std::vector<FindingRule>& policy = {});

/// The built-in classification table (what is known about CGAL and OpenMesh).
const std::vector<FindingRule>& builtin_rules();
/// Reads a findings policy file (JSON: {"rules": [{"library": …, "kind": …, …}]}); throws
/// std::runtime_error naming the file and what is wrong.
std::vector<FindingRule> read_policy(const std::string& path);
/// A policy file's text for `rules` (e.g. the built-in table, to start one from).
std::string policy_json(const std::vector<FindingRule>& rules);

/// Shrinks a failing script: delta debugging over statements (a removed statement takes
/// the statements that name what it made with it; ids are renumbered), then removal of the
/// components the failure does not touch, then lower ids and simpler corners. `fails` must
/// hold for `script`; it is only called on scripts valid on the reference kernel.
Script shrink_script(Script script, const std::function<bool(const Script&)>& fails);

// ---- validators on corrupted structures -----------------------------------------------

struct JudgeRow {
  std::string mesh;        ///< e.g. "cube"
  std::string corruption;  ///< to_string(Corruption)
  std::string topofuzz;    ///< topofuzz's half-edge validator: "rejects: <rule>" (or "accepts")
  /// Per library checker: "rejects", "accepts", "not representable", "crash: …", "hang".
  std::vector<std::pair<std::string, std::string>> libraries;
};

/// Every corruption of every given mesh, judged by topofuzz's validator and by each adapter's
/// checkers (in a worker each). A checker that accepts a corrupt structure is a finding.
std::vector<JudgeRow> judge_corruptions(
    const std::vector<AdapterFactory>& adapters,
    const std::vector<std::pair<std::string, RotationSystem>>& meshes, unsigned timeout_seconds,
    std::vector<Finding>* findings);

/// The meshes judge_corruptions uses by default: the platonic meshes, a torus, and small
/// exotic ones (a self-loop, a 2-gon, a point-sphere beside a triangle).
std::vector<std::pair<std::string, RotationSystem>> corruption_meshes();

// ---- the report -------------------------------------------------------------------------

/// Signatures listed in a findings index.json (the baseline); empty if the file is missing.
std::set<std::string> read_baseline(const std::string& index_json);

/// Writes `dir`/index.json, `dir`/findings.md and one reproducer per finding under
/// `dir`/<library>/; removes reproducers of earlier runs that are gone. `standalone_dir`
/// lists hand-written standalone programs (findings.md links those that exist).
void write_findings(const std::string& dir, DiffResult& result, const std::vector<JudgeRow>& judged,
                    const std::string& command_line);

}  // namespace topofuzz::diff
