// `topofuzz mutants`: runs every named mutant of the kernel (kernel/.../mutation.hpp) against
// (a) the RapidCheck stateful properties and (b) the in-process campaign with a time budget,
// each mutant in a forked child so that a crash or a hang is a kill, not the end of the run.
// Writes mutants.json and mutants.md into --out (build/reports unless asked). Needs a build with TOPOFUZZ_MUTATION
// (the `mutants` preset).
#include <fmt/core.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "source_mutants.hpp"
#include "topofuzz/formats/output.hpp"
#include "topofuzz/fuzz/campaign.hpp"
#include "topofuzz/fuzz/composite_checks.hpp"
#include "topofuzz/fuzz/properties.hpp"
#include "topofuzz/kernel/mutation.hpp"
#include "validators.hpp"

namespace topofuzz::cli {

namespace {

struct MutantsOptions {
  double seconds = 5;       ///< campaign budget per mutant
  int properties = 100;     ///< RapidCheck successes required to survive
  double child_limit = 60;  ///< a child running longer is a hang (killed)
  std::string out = "build/reports";
  bool quick = false;
  std::vector<int> only;
};

using Clock = std::chrono::steady_clock;

/// The K of the detection-latency table (whole-mesh oracles every K operators).
constexpr unsigned kLatencyK[] = {1, 8, 32};

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Runs inside the child: both engines on the active mutant; returns the result as JSON.
nlohmann::json evaluate(const MutantsOptions& o) {
  nlohmann::json j;
  // (a) the RapidCheck stateful properties, output captured
  {
    std::ostringstream captured;
    auto* out = std::cout.rdbuf(captured.rdbuf());
    auto* err = std::cerr.rdbuf(captured.rdbuf());
    const auto t = Clock::now();
    const bool implicit_ok = rc::check("implicit", [] { properties::stateful<ImplicitFaces>(); });
    const bool linear_ok = implicit_ok && rc::check("linear", [] { properties::stateful<LinearFaces>(); });
    const bool tree_ok = linear_ok && rc::check("balanced", [] { properties::stateful<BalancedFaces>(); }) &&
                         rc::check("hybrid", [] { properties::stateful<HybridFaces4>(); });
    std::cout.rdbuf(out);
    std::cerr.rdbuf(err);
    j["properties"] = {{"killed", !tree_ok}, {"seconds", since(t)}};
    if (!tree_ok) {
      // the shrunk command sequence: the .ops-looking lines RapidCheck printed
      std::istringstream lines(captured.str());
      std::string line, ops;
      int statements = 0;
      while (std::getline(lines, line)) {
        if (line == "V" || line.rfind("E ", 0) == 0 || line.rfind("D ", 0) == 0 || line.rfind("X v", 0) == 0) {
          ops += line + "\n";
          ++statements;
        }
      }
      j["properties"]["statements"] = statements;
      j["properties"]["reproducer"] = ops;
      const auto assertion = captured.str().find("RC_ASSERT");
      if (assertion != std::string::npos)
        j["properties"]["oracle"] = captured.str().substr(assertion, captured.str().find('\n', assertion) - assertion);
    }
  }
  // (a') the composite operators (composite/): every instance on the fixtures, then random
  // instances on random meshes; run only when the stateful properties did not kill the mutant
  // (they never draw composites)
  if (!j["properties"].value("killed", false)) {
    const auto t = Clock::now();
    composite_checks::Tally tally;
    std::string problem = composite_checks::sweep<LinearFaces>(tally, 200, 60);
    if (problem.empty()) {
      std::ostringstream captured;
      auto* out = std::cout.rdbuf(captured.rdbuf());
      auto* err = std::cerr.rdbuf(captured.rdbuf());
      const bool ok = rc::check("composites", [](std::uint64_t seed, std::uint8_t length,
                                                 std::vector<std::uint16_t> picks) {
        composite_checks::random_instances<HybridFaces4>(seed, length, picks);
      });
      std::cout.rdbuf(out);
      std::cerr.rdbuf(err);
      if (!ok) {
        // RapidCheck prints the RC_FAIL line, then its message on the next line
        const std::string text = captured.str();
        problem = "the random composite property failed";
        if (const auto at = text.find("RC_FAIL"); at != std::string::npos) {
          const auto from = text.find('\n', at);
          const auto to = from == std::string::npos ? from : text.find('\n', from + 2);
          if (from != std::string::npos && to != std::string::npos)
            problem = text.substr(from + 1, to - from - 1);
        }
      }
    }
    j["composites"] = {{"killed", !problem.empty()}, {"seconds", since(t)}, {"message", problem}};
  }
  // (b) the in-process campaign, at the campaign's default K (whole-mesh oracles every K
  // operators), then at every K of the latency table: the statements run until the failing
  // one, and how many more than with K = 1 (the detection latency)
  {
    gen::CampaignOptions c;
    c.seed = 1;
    c.max_seconds = o.seconds;
    const auto t = Clock::now();
    const auto r = gen::run_campaign(c);
    j["campaign"] = {{"killed", !r.findings.empty()},
                     {"seconds", since(t)},
                     {"operators", r.operators},
                     {"check_every", c.check_every}};
    if (!r.findings.empty()) {
      j["campaign"]["oracle"] = r.findings[0].failure.oracle;
      j["campaign"]["message"] = r.findings[0].failure.message;
      j["campaign"]["statements"] = r.findings[0].statements;
      j["campaign"]["reproducer"] = r.findings[0].ops;
    }
    for (unsigned k : kLatencyK) {
      gen::CampaignOptions ck = c;
      ck.check_every = k;
      ck.max_shrink_seconds = 1;  // only the detection point matters here
      const auto tk = Clock::now();
      const auto rk = k == c.check_every ? r : gen::run_campaign(ck);
      nlohmann::json e = {{"k", k}, {"killed", !rk.findings.empty()}, {"seconds", since(tk)}};
      if (!rk.findings.empty()) {
        e["statements_to_detect"] = rk.operators;  // the failing statement included
        e["oracle"] = rk.findings[0].failure.oracle;
      }
      j["latency"].push_back(e);
    }
  }
  return j;
}

/// Forks a child for mutant `id`; a signal or a time-out is a kill by "crash" or "hang".
nlohmann::json run_child(int id, const MutantsOptions& o) {
  int fds[2];
  if (pipe(fds) != 0) return {{"error", "pipe failed"}};
  const auto t = Clock::now();
  std::fflush(nullptr);  // or the child (and the campaign's worker it forks) repeats our output
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    mutation::active = id;
    std::string text;
    try {
      text = evaluate(o).dump();
    } catch (const std::exception& e) {
      text = nlohmann::json{{"exception", e.what()}}.dump();
    }
    ssize_t written = 0;
    while (written < static_cast<ssize_t>(text.size())) {
      const ssize_t n = write(fds[1], text.data() + written, text.size() - static_cast<std::size_t>(written));
      if (n <= 0) break;
      written += n;
    }
    _exit(0);
  }
  close(fds[1]);
  std::string text;
  int status = 0;
  bool hung = false;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (since(t) > o.child_limit) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      hung = true;
      break;
    }
    usleep(2000);
  }
  char buffer[4096];
  ssize_t n;
  while ((n = read(fds[0], buffer, sizeof buffer)) > 0) text.append(buffer, static_cast<std::size_t>(n));
  close(fds[0]);
  nlohmann::json j;
  if (hung) {
    j["crash"] = {{"killed", true}, {"how", "hang"}, {"seconds", since(t)}};
  } else if (WIFSIGNALED(status)) {
    j["crash"] = {{"killed", true}, {"how", std::string("signal ") + std::to_string(WTERMSIG(status))},
                  {"seconds", since(t)}};
  } else if (!text.empty()) {
    j = nlohmann::json::parse(text, nullptr, false);
  }
  return j;
}

int run_mutants(MutantsOptions& o) {
  if (!mutation::kEnabled) {
    std::cerr << "mutants: this topofuzz has no mutation points. Build the mutants preset:\n"
                 "  cmake --preset mutants && cmake --build --preset mutants && build/mutants/cli/topofuzz mutants\n";
    return 2;
  }
  for (int id : o.only)
    if (std::none_of(std::begin(mutation::kMutants), std::end(mutation::kMutants),
                     [&](const mutation::Mutant& m) { return m.id == id; })) {
      std::cerr << fmt::format("mutants: --only {}: no such mutant (ids are 1 to {})\n", id,
                               std::size(mutation::kMutants));
      return 2;
    }
  try {
    check_output_dir(o.out);  // before the mutants run, not after
  } catch (const OutputError& e) {
    std::cerr << "mutants: " << e.what() << "\n";
    return 2;
  }
  if (o.quick) {
    o.seconds = std::min(o.seconds, 1.0);
    o.child_limit = std::min(o.child_limit, 30.0);
  }
  setenv("RC_PARAMS", fmt::format("seed=1 max_success={} verbose_progress=0", o.properties).c_str(), 1);
  nlohmann::json all = nlohmann::json::array();
  std::vector<double> kill_times;
  std::size_t killed = 0, longest = 0, total = 0;
  std::string table =
      "| # | mutant | killed | by | oracle (campaign) | time to kill (campaign) | reproducer | properties |\n"
      "|---|---|---|---|---|---|---|---|\n";
  std::string latency_table = "| # | mutant |";
  for (unsigned k : kLatencyK) latency_table += fmt::format(" K = {} |", k);
  latency_table += " oracle (default K) |\n|---|---|";
  for (std::size_t i = 0; i < std::size(kLatencyK); ++i) latency_table += "---|";
  latency_table += "---|\n";
  std::map<unsigned, long long> worst_latency;
  std::map<unsigned, int> late_mutants;
  int latency_survivors = 0;
  for (const auto& m : mutation::kMutants) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), m.id) == o.only.end()) continue;
    ++total;
    nlohmann::json j = run_child(m.id, o);
    j["id"] = m.id;
    j["name"] = std::string(m.name);
    j["what"] = std::string(m.what);
    const bool by_campaign = j.contains("campaign") && j["campaign"].value("killed", false);
    const bool by_properties = j.contains("properties") && j["properties"].value("killed", false);
    const bool by_crash = j.contains("crash");
    const bool by_composites = j.contains("composites") && j["composites"].value("killed", false);
    const bool is_killed = by_campaign || by_properties || by_crash || by_composites;
    j["killed"] = is_killed;
    std::string by;
    if (by_properties) by += "properties";
    if (by_composites) by += std::string(by.empty() ? "" : " + ") + "composite checks";
    if (by_campaign) by += std::string(by.empty() ? "" : " + ") + "campaign";
    if (by_crash) by += std::string(by.empty() ? "" : " + ") + "crash (" + j["crash"].value("how", "") + ")";
    if (is_killed) ++killed;
    std::string oracle = "-", time = "-", length = "-";
    if (by_campaign) {
      oracle = j["campaign"].value("oracle", "");
      const double s = j["campaign"].value("seconds", 0.0);
      time = fmt::format("{:.3f} s", s);
      kill_times.push_back(s);
      const std::size_t len = j["campaign"].value("statements", 0u);
      longest = std::max(longest, len);
      length = fmt::format("{} statements", len);
    }
    const std::string props = by_properties
        ? fmt::format("killed in {:.2f} s ({} statements)", j["properties"].value("seconds", 0.0),
                      j["properties"].value("statements", 0))
        : (j.contains("properties") ? std::string("survived") : std::string("-"));
    table += fmt::format("| {} | `{}` | {} | {} | {} | {} | {} | {} |\n", m.id, m.name, is_killed ? "yes" : "**no**",
                         by.empty() ? "-" : by, oracle, time, length, props);
    if (j.contains("latency")) {
      // statements until detection per K, and the latency against K = 1
      std::string row = fmt::format("| {} | `{}` |", m.id, m.name);
      long long base = -1;
      for (const auto& e : j["latency"]) {
        if (!e.value("killed", false)) {
          row += " survived |";
          ++latency_survivors;
          continue;
        }
        const long long at = e.value("statements_to_detect", 0LL);
        if (e.value("k", 0u) == 1) base = at;
        const long long late = base >= 0 ? at - base : 0;
        if (e.value("k", 0u) != 1) {
          worst_latency[e.value("k", 0u)] = std::max(worst_latency[e.value("k", 0u)], late);
          if (late > 0) ++late_mutants[e.value("k", 0u)];
        }
        row += base >= 0 && e.value("k", 0u) != 1 ? fmt::format(" {} (+{}) |", at, late)
                                                  : fmt::format(" {} |", at);
      }
      latency_table += row + " " + j["campaign"].value("oracle", std::string("-")) + " |\n";
    }
    fmt::print("mutant {:2} {:<28} {}\n", m.id, m.name, is_killed ? "killed by " + by : std::string("SURVIVED"));
    all.push_back(j);
  }
  std::sort(kill_times.begin(), kill_times.end());
  const double median = kill_times.empty() ? 0 : kill_times[kill_times.size() / 2];
  std::ostringstream md;
  md << "# Mutation testing\n\n"
     << "Each named mutant of the kernel (`kernel/include/topofuzz/kernel/mutation.hpp`) run "
        "against the "
        "RapidCheck stateful properties ("
     << o.properties
     << " successes to survive), then (when they do "
        "not kill it) the composite checks (every composite instance on the fixtures of "
        "`fuzz/composite_checks.hpp`, then random instances), and the in-process "
        "campaign (`topofuzz fuzz`, seed 1, "
     << o.seconds << " s budget), each in a forked child.\n\n"
     << fmt::format(
            "**{} of {} killed**; median campaign time to kill {:.3f} s; longest shrunk reproducer "
            "{} statements.\n\n",
            killed, total, median, longest)
     << table;
  md << "\n## Detection latency against K\n\n"
        "The campaign runs the incremental oracles after every operator and the whole-mesh oracles "
        "after every K-th operator and at the end of each sequence (`topofuzz fuzz --check-every "
        "K`, "
        "oracles/lockstep.hpp); its default is K = "
     << gen::CampaignOptions{}.check_every
     << ". Each cell: the statements the campaign (seed 1) ran up to and including the one that "
        "failed, "
        "and in brackets how many more than with K = 1 (the detection latency). The same seed "
        "gives "
        "the same sequences at every K, so the difference is the delay alone.\n\n";
  for (unsigned k : kLatencyK)
    if (k != 1)
      md << fmt::format(
          "- K = {}: {} mutants detected later than with K = 1, the latest {} statements "
          "later.\n",
          k, late_mutants[k], worst_latency[k]);
  md << fmt::format(
            "- Campaign runs (a mutant at one K) that did not kill within the budget: {} (a mutant "
            "the composite checks kill and no campaign reaches, or a campaign at K = 1 too slow to "
            "reach a deep finding in the budget).\n\n",
            latency_survivors)
     << latency_table
     << "\nRegenerate: `cmake --preset mutants && cmake --build --preset mutants && "
        "build/mutants/cli/topofuzz mutants --out reports`.\n";
  try {
    prepare_output_dir(o.out);
    write_file_atomically((std::filesystem::path(o.out) / "mutants.json").string(), all.dump(2) + "\n");
    write_file_atomically((std::filesystem::path(o.out) / "mutants.md").string(), md.str());
  } catch (const OutputError& e) {
    std::cerr << "mutants: " << e.what() << "\n";
    return 2;
  }
  fmt::print("\n{} of {} mutants killed; median campaign time to kill {:.3f} s; longest reproducer {} statements\n"
             "wrote {}/mutants.md and {}/mutants.json\n",
             killed, total, median, longest, o.out, o.out);
  return killed == total ? 0 : 1;
}

}  // namespace

void add_mutants(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<MutantsOptions>();
  auto* cmd = app.add_subcommand("mutants", "Measure the engines on the kernel's named mutants (mutants build)");
  cmd->add_option("-t,--seconds", o->seconds, "campaign budget per mutant")
      ->capture_default_str()
      ->check(positive());
  cmd->add_option("--properties", o->properties, "RapidCheck successes a mutant must survive")
      ->capture_default_str()
      ->check(whole_number_in(1, 1000000));
  cmd->add_option("-o,--out", o->out, "folder for mutants.md and mutants.json")->capture_default_str();
  cmd->add_option("--only", o->only, "only these mutant ids");
  cmd->add_flag("--quick", o->quick, "1 s campaigns (CI)");
  // source-level mutants (source_mutants.hpp): any build, the tree's own code mutated
  auto s = std::make_shared<SourceRunOptions>();
  auto source = std::make_shared<bool>(false);
  const char* group = "Source-level mutants (--source)";
  cmd->add_flag("--source", *source,
                "mutate the source of --folders instead: build each mutant in a scratch copy and run "
                "the tests and a campaign on it")
      ->group(group);
  cmd->add_option("--root", s->root, "the tree to mutate")->capture_default_str()->group(group);
  cmd->add_option("--folders", s->folders, "folders of the tree whose code is mutated")
      ->capture_default_str()
      ->delimiter(',')
      ->group(group);
  cmd->add_flag("--headers", s->headers, "mutate .hpp files too (each rebuilds most of the tree)")->group(group);
  cmd->add_option("--sample", s->sample, "run this many mutants, chosen by --seed (0: all)")
      ->capture_default_str()
      ->check(whole_number())
      ->group(group);
  cmd->add_option("--seed", s->seed, "the sample's seed")->capture_default_str()->group(group);
  cmd->add_option("-j,--jobs", s->jobs, "scratch copies built and run side by side")
      ->capture_default_str()
      ->check(whole_number_in(1, 64))
      ->group(group);
  cmd->add_option("--work", s->work, "folder of the scratch copies and their builds")
      ->capture_default_str()
      ->group(group);
  cmd->add_option("--tests-filter", s->tests_filter, "gtest filter of the suite run on each mutant")
      ->capture_default_str()
      ->group(group);
  cmd->add_option("--test-timeout", s->test_timeout,
                  "seconds the suite may take on a mutant (0: four times the unmutated time, at least 60)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber)
      ->group(group);
  cmd->add_option("--campaign-seconds", s->campaign_seconds, "campaign budget on a mutant the tests miss")
      ->capture_default_str()
      ->check(positive())
      ->group(group);
  cmd->add_option("--ctest", s->ctest_regex,
                  "ctest regex of the checks outside topofuzz_tests run last on a mutant the suite "
                  "and the campaign miss (empty: none)")
      ->capture_default_str()
      ->group(group);
  cmd->add_option("--equivalent", s->equivalent, "JSON object: mutant id -> why it is equivalent (set aside)")
      ->check(CLI::ExistingFile)
      ->group(group);
  cmd->add_option("--min-score", s->min_score, "exit 1 when fewer than this share of mutants are killed")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0))
      ->group(group);
  cmd->add_option("--id", s->only, "only these mutant ids (see --list)")->group(group);
  cmd->add_flag("--list", s->list, "print the mutants and run nothing")->group(group);
  cmd->add_flag("--fresh", s->fresh, "forget the results of earlier runs instead of resuming")->group(group);
  cmd->add_flag("--report-only", s->report_only,
                "write the report from the results of earlier runs (the journal), run nothing")
      ->group(group);
  cmd->add_flag("--rerun-survivors", s->rerun_survivors,
                "run the mutants that survived earlier runs again (after adding tests)")
      ->group(group);
  cmd->footer(
      "Exit status: 0 every mutant killed (--source: the score reached --min-score), 1 a mutant "
      "survived (below it), 2 not a mutants build (--source: a setup error).");
  cmd->callback([o, s, source, cmd, &exit_code] {
    if (*source) {
      s->out = o->out;
      s->campaign_seconds = cmd->count("--seconds") ? o->seconds : s->campaign_seconds;
      exit_code = run_source_mutants(*s);
    } else {
      exit_code = run_mutants(*o);
    }
  });
}

}  // namespace topofuzz::cli
