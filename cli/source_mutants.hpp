// Source-level mutation testing (`topofuzz mutants --source`): mutants generated from the
// real code by textual operators (relational and arithmetic operator replacement, constant
// off-by-one, &&/||, a negated condition, next/prev, phi/phi_inverse and plus/minus
// exchange, swapped arguments, a deleted assignment, a deleted early exit), each built in a
// scratch copy of the tree (only the objects that change) and run against the test suite and
// a campaign. A mutant is killed, survives, did not compile, or compiles to the same object
// code as the original (equivalent by construction).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace topofuzz::cli {

struct SourceMutant {
  std::string id;        ///< stable: a hash of the file, the line's text, the column and the change
  std::string file;      ///< relative to the tree's root, '/'-separated
  int line = 0;          ///< 1-based
  int column = 0;        ///< 1-based, of the changed text
  std::string op;        ///< the mutation operator: ror, aor, lcr, neg, const, swap-call, swap-args, del-assign, del-exit
  std::string before;    ///< the line as it is
  std::string after;     ///< the line as the mutant has it
};

/// Every mutant of one file's text (`file` names it in the mutants). Comments, string and
/// character literals, preprocessor lines, static_assert and template parameter lists are
/// never mutated.
std::vector<SourceMutant> mutants_of_text(const std::string& file, const std::string& text);

/// Every mutant of the .cpp files (and with `headers` the .hpp files) below `folders` of
/// `root`, in file and line order.
std::vector<SourceMutant> generate_source_mutants(const std::filesystem::path& root,
                                                  const std::vector<std::string>& folders,
                                                  bool headers);

/// `n` of `all` chosen by `seed` (the same seed and list give the same choice), in file and
/// line order; all of them when n is 0 or at least their number.
std::vector<SourceMutant> sample_mutants(const std::vector<SourceMutant>& all, std::size_t n,
                                         std::uint64_t seed);

}  // namespace topofuzz::cli

namespace topofuzz::cli {

struct SourceRunOptions {
  std::string root = ".";  ///< the tree to mutate (its copies are built, never the tree itself)
  std::vector<std::string> folders{"kernel", "oracles", "formats", "diff"};
  bool headers = false;          ///< also mutate .hpp files (each rebuilds most of the tree)
  std::size_t sample = 0;        ///< run this many, chosen by seed (0: all)
  std::uint64_t seed = 1;
  unsigned jobs = 1;             ///< scratch copies built and run side by side
  std::string work = "build/source-mutants";  ///< the scratch copies and their builds
  std::string out = "build/reports";          ///< source-mutants.md and .json go here
  /// gtest filter of the suite run on each mutant: all but the slowest tests of the engines'
  /// own machinery (the campaign's worker isolation, every planted bug at once, 100k-operator
  /// runs), which take 55 of the suite's 105 s and test fuzz/ rather than the folders mutated.
  std::string tests_filter =
      "-CampaignIsolation.*:ThirdParty.EveryPlantedBugAtOnceGivesDistinctFindings:"
      "RandomSequences.*100kOperators";
  double test_timeout = 0;                    ///< 0: four times the unmutated suite's time, at least 60 s
  double campaign_seconds = 3;                ///< the campaign's budget on a mutant the tests miss
  /// ctest regex of the checks outside topofuzz_tests (command line, plugins, corpus
  /// replays), run last on a mutant the tests and the campaign miss; empty: none
  std::string ctest_regex =
      "^(rule_mutants|real_data_cgal_check_json|cli_contract|cli_robustness|adapter_plugins|"
      ".*_replay_corpus|.*_still_reproduces)$";
  std::string equivalent;        ///< JSON: id -> why the mutant is equivalent (set aside)
  double min_score = 0.95;       ///< exit 1 below this kill rate
  std::vector<std::string> only;  ///< only these mutant ids
  bool list = false;             ///< print the mutants, run nothing
  bool fresh = false;            ///< forget earlier results instead of resuming
  bool rerun_survivors = false;  ///< run again the mutants that survived earlier (after new tests)
  bool report_only = false;      ///< write the report from the journal, run nothing
};

/// Runs the source-level mutants; returns the exit status (0 score reached, 1 below it,
/// 2 setup error).
int run_source_mutants(const SourceRunOptions& o);

}  // namespace topofuzz::cli
