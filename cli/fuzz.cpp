// `topofuzz fuzz`: the in-process campaign (fuzz/include/topofuzz/fuzz/campaign.hpp).
#include <fmt/core.h>
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "topofuzz/formats/output.hpp"
#include "topofuzz/fuzz/campaign.hpp"
#include "topofuzz/kernel/mutation.hpp"
#include "validators.hpp"
#include "weights.hpp"

namespace topofuzz::cli {

namespace {

struct FuzzOptions {
  gen::CampaignOptions campaign;
  std::string mix = "V:2,X:1,E:6,D:3,C:3,K:1";
  std::string out = "build/fuzz-findings";
  std::string stats;
  bool keep_going = false;
  bool in_process = false;
  int mutant = 0;  ///< the active mutant (mutation builds only)
};

int run_fuzz(FuzzOptions& o) {
  if (!parse_mix(o.mix, o.campaign.mix)) {
    std::cerr << "fuzz: --mix takes weights like V:2,X:1,E:6,D:3,C:3,K:1\n";
    return 2;
  }
  for (const auto& p : o.campaign.policies)
    if (p != "implicit" && p != "linear" && p != "balanced" && p != "hybrid") {
      std::cerr << "fuzz: unknown policy '" << p << "' (implicit, linear, balanced, hybrid)\n";
      return 2;
    }
  if (o.mutant != 0) {
    if (!mutation::kEnabled) {
      std::cerr << "fuzz: --mutant needs a build with mutation points (cmake --preset mutants)\n";
      return 2;
    }
    if (o.mutant < 1 || o.mutant > static_cast<int>(std::size(mutation::kMutants))) {
      std::cerr << fmt::format("fuzz: --mutant {}: no such mutant (ids are 1 to {})\n", o.mutant,
                               std::size(mutation::kMutants));
      return 2;
    }
    mutation::active = o.mutant;
  }
  o.campaign.isolate = !o.in_process;
  if (o.campaign.jobs > 1 && o.in_process) {
    std::cerr << "fuzz: --jobs needs forked processes: it cannot be combined with --in-process\n";
    return 2;
  }
  // outputs are checked before the campaign runs
  try {
    check_output_dir(o.out);
    if (!o.stats.empty()) check_output_file(o.stats);
  } catch (const OutputError& e) {
    std::cerr << "fuzz: " << e.what() << "\n";
    return 2;
  }
  if (o.campaign.max_seconds <= 0 && o.campaign.max_operators == 0) o.campaign.max_seconds = 10;
  o.campaign.stop_at_first_failure = !o.keep_going;
  const bool tty = isatty(STDERR_FILENO) != 0;
  auto progress = [&](const gen::CampaignResult& r, bool final) {
    if (!tty && !final) return;
    const std::string line = fmt::format(
        "{:7.1f} s  {:>10} statements  {:>8.0f} {} statements/s  {:>7} sequences  {} failure{}",
        r.seconds, r.operators, static_cast<double>(r.operators) / std::max(r.seconds, 1e-9),
        o.campaign.unchecked ? "unchecked" : "checked", r.sequences, r.failures,
        r.failures == 1 ? "" : "s");
    std::cerr << (tty ? "\r" : "") << line << (final ? "\n" : "") << std::flush;
  };
  const auto r = gen::run_campaign(o.campaign, progress);
  try {
    if (!o.stats.empty())
      write_file_atomically(
          o.stats,
          nlohmann::json{{"seed", o.campaign.seed},
                         {"policies", o.campaign.policies},
                         {"operators", r.operators},
                         {"sequences", r.sequences},
                         {"seconds", r.seconds},
                         {"operators_per_second", r.operators / std::max(r.seconds, 1e-9)},
                         {"statements", r.operators},
                         {"statements_per_second", r.operators / std::max(r.seconds, 1e-9)},
                         {"check_every", o.campaign.check_every},
                         {"unchecked", o.campaign.unchecked},
                         {"per_policy_oracles", o.campaign.per_policy_oracles},
                         {"failures", r.failures},
                         {"crashes", r.crashes},
                         {"hangs", r.hangs},
                         {"jobs", o.campaign.jobs}}
                  .dump(2) +
              "\n");
  } catch (const OutputError& e) {
    std::cerr << "fuzz: " << e.what() << "\n";
    return 2;
  }
  if (r.findings.empty()) {
    fmt::print(
        "fuzz: seed {}, policies {}: {} operators in {} sequences{}, every oracle held\n",
        o.campaign.seed, fmt::format("{}", fmt::join(o.campaign.policies, ",")), r.operators,
        r.sequences,
        o.campaign.jobs > 1 ? fmt::format(" ({} processes)", o.campaign.jobs) : std::string());
    return 0;
  }
  bool folder_ok = true;
  try {
    prepare_output_dir(o.out);
  } catch (const OutputError& e) {
    std::cerr << "fuzz: " << e.what() << " (the reproducers are printed below)\n";
    folder_ok = false;
  }
  for (std::size_t i = 0; i < r.findings.size(); ++i) {
    const auto& f = r.findings[i];
    const std::string base =
        (std::filesystem::path(o.out) / fmt::format("seed-{}-{}", o.campaign.seed, i)).string();
    const std::string path = base + ".ops", log = base + ".log";
    try {
      if (folder_ok) write_file_atomically(path, f.ops);
      // a crashing worker's stderr (a sanitizer's report, an abort's message)
      if (folder_ok && !f.log.empty()) write_file_atomically(log, f.log);
    } catch (const OutputError& e) {
      std::cerr << "fuzz: " << e.what() << "\n";  // the reproducer is still printed below
    }
    fmt::print(
        "fuzz: FINDING {} ({} statements): {}: {}\n  reproducer: {}\n{}  replay: topofuzz replay "
        "{}\n",
        i, f.statements, f.failure.oracle, f.failure.message, path,
        f.log.empty() ? std::string() : fmt::format("  worker's stderr: {}\n", log), path);
    std::cout << f.ops;
  }
  return 1;
}

}  // namespace

void add_fuzz(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<FuzzOptions>();
  auto* cmd = app.add_subcommand(
      "fuzz", "Seeded in-process fuzzing campaign; failures are shrunk to .ops reproducers");
  cmd->add_option("-s,--seed", o->campaign.seed, "seed (the campaign is deterministic for a seed)")
      ->capture_default_str()
      ->check(whole_number());
  cmd->add_option("-t,--seconds", o->campaign.max_seconds,
                  "time budget in seconds (default 10 when no budget is given)")
      ->check(positive());
  cmd->add_option("-n,--operators", o->campaign.max_operators, "operator budget")
      ->check(whole_number_in(1, 1ull << 62));
  cmd->add_option("-p,--policy", o->campaign.policies,
                  "face policies to run in lockstep (implicit, linear, balanced, hybrid)")
      ->capture_default_str();
  cmd->add_option("--mix", o->mix,
                  "statement weights: V X E D (the four operators), C (composite statements), K "
                  "(compact, when an id is dead)")
      ->capture_default_str();
  cmd->add_option("--max-vertices", o->campaign.max_vertices, "vertex limit")
      ->capture_default_str()
      ->check(whole_number_in(1, 1 << 20));
  cmd->add_option("--max-edges", o->campaign.max_edges, "edge limit")
      ->capture_default_str()
      ->check(whole_number_in(1, 1 << 20));
  cmd->add_option("--length", o->campaign.sequence_length, "statements per sequence")
      ->capture_default_str()
      ->check(whole_number_in(1, 1 << 20));
  cmd->add_option("-o,--out", o->out, "folder for reproducers")->capture_default_str();
  cmd->add_option("--stats", o->stats, "write the campaign's statistics as JSON to this file");
  cmd->add_flag("--keep-going", o->keep_going, "do not stop at the first failure");
  cmd->add_option("-K,--check-every", o->campaign.check_every,
                  "run the whole-mesh oracles after every K-th operator and at the end of each "
                  "sequence (0: only at the end); the incremental oracles run after every operator")
      ->capture_default_str()
      ->check(whole_number_in(0, 1 << 20));
  cmd->add_flag("--per-policy-oracles", o->campaign.per_policy_oracles,
                "the engine before the shared lockstep: every policy its own checked mesh with "
                "every whole-mesh oracle after every operator (a baseline and an independent "
                "harness)");
  cmd->add_flag("--unchecked", o->campaign.unchecked,
                "no oracle and no model: only the decoding and the policies (what checking "
                "costs; only a crash or a hang can be found)");
  cmd->add_option("-j,--jobs", o->campaign.jobs,
                  "processes to split the sequences over (sequence i to process i mod J, the "
                  "operator budget shared, one merged result; each stops at its own first failure)")
      ->capture_default_str()
      ->check(whole_number_in(1, 256));
  cmd->add_option("--timeout", o->campaign.timeout_seconds,
                  "seconds after which a sequence is a hang (at most half the time budget)")
      ->capture_default_str()
      ->check(positive());
  cmd->add_option("--shrink-seconds", o->campaign.max_shrink_seconds,
                  "time limit for shrinking one finding (within the time budget)")
      ->capture_default_str()
      ->check(positive());
  cmd->add_flag("--in-process", o->in_process,
                "run everything in this process (no crash or hang isolation; for a debugger)");
  cmd->add_option("--mutant", o->mutant, "activate this kernel mutant (mutants build only)")
      ->check(whole_number_in(1, 1000));
  cmd->footer(
      "Sequences and shrinking trials run in a forked worker: a crash (signal, sanitizer report) "
      "or a hang (--timeout) of the code under test is a finding with a reproducer.\n"
      "Exit status: 0 no finding, 1 a finding (its reproducer is written and printed), 2 usage "
      "error.");
  cmd->callback([o, &exit_code] { exit_code = run_fuzz(*o); });
}

}  // namespace topofuzz::cli
