// `topofuzz diff`: differential testing against CGAL and OpenMesh (diff/, adapters/).
#include <fmt/core.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <iostream>

#include "adapters.hpp"
#include "commands.hpp"
#include "topofuzz/diff/campaign.hpp"
#include "topofuzz/diff/plugin.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/formats/output.hpp"
#include "validators.hpp"
#include "weights.hpp"

namespace topofuzz::cli {

namespace {

struct DiffCommand {
  diff::DiffOptions options;
  std::vector<std::string> against = {"all"};
  std::vector<std::string> plugins;  ///< --adapter PATH[:OPTIONS]
  std::string mix = "V:2,X:1,E:6,D:3", corners = "same-gap:1,same-face:1,any:2";
  std::vector<std::string> without;  ///< capabilities taken out of every adapter's domain
  std::string policy;                ///< a findings policy file
  bool print_policy = false;
  std::string out = "build/reports/findings";
  std::string baseline;
  std::vector<std::string> replay;
  bool workarounds = false;
  bool no_isolate = false, no_verdicts = false, no_validators = false, fail_on_any = false;
  std::string command_line;
  unsigned judge_timeout = 2;
};

/// The line of the `index`-th statement of an .ops file (for FILE:LINE messages).
std::size_t line_of(const std::string& file, std::size_t index) {
  try {
    std::vector<int> lines;  // a composite statement's operators all name its line
    (void)read_ops_file(file).script(&lines);
    if (index < lines.size()) return static_cast<std::size_t>(lines[index]);
  } catch (const std::exception&) {
  }
  return 0;
}

int run_replay(const DiffCommand& c,
               const std::vector<std::pair<std::string, diff::AdapterFactory>>& chosen) {
  int code = 0;
  for (const std::string& file : c.replay) {
    Script script;
    try {
      script = read_ops_file(file).script();
    } catch (const std::exception& e) {
      std::cerr << e.what() << "\n";
      return 2;
    }
    for (const auto& [name, make] : chosen) {
      diff::LockstepResult r;
      try {
        r = diff::replay(make, script, c.options);
      } catch (const std::exception& e) {
        std::cerr << file << ":0: the script does not run on the reference kernel: " << e.what()
                  << "\n";
        return 2;
      }
      if (r.declined_at) {
        // not a verdict: the adapter cannot run this reproducer past that statement
        std::cerr << fmt::format(
            "{}:{}: the {} adapter declined statement {} `{}` ({}); the {} statements after it "
            "were not run\n",
            file, line_of(file, *r.declined_at), name, *r.declined_at,
            to_string(script[*r.declined_at]), r.declined_reason,
            script.size() - *r.declined_at - 1);
        if (code == 0) code = 2;
        for (const auto& e : r.events)
          fmt::print("{}: {}: {} ({}) after operator {} `{}`\n", file, name, e.kind, e.check,
                     e.statement, e.op);
        continue;
      }
      if (r.events.empty())
        fmt::print("{}: {}: {} operators, agrees with the reference\n", file, name,
                   r.stats.operators);
      for (const auto& e : r.events) {
        code = 1;
        fmt::print("{}: {}: {} ({}{}) after operator {} `{}`{}\n  expected: {}\n  actual:   {}\n",
                   file, name, e.kind, e.check, e.rule.empty() ? "" : ": " + e.rule, e.statement,
                   e.op, e.route.empty() ? "" : " done by " + e.route, e.expected, e.actual);
        if (!e.log.empty()) fmt::print("  the worker printed:\n{}\n", e.log);
      }
    }
  }
  return code;
}

/// Adds the --adapter plugins to `chosen`, with their replay arguments; false (after a
/// message) when one does not load or its name is taken.
bool add_plugins(DiffCommand& c, NamedAdapters& chosen) {
  return add_adapter_plugins(c.plugins, "diff", chosen, c.options.replay_args);
}

int run_diff(DiffCommand& c) {
  const NamedAdapters all = adapter_registry(c.workarounds);
  if (all.empty() && !c.against.empty()) {
    std::cerr << "diff: this topofuzz was built without adapters (TOPOFUZZ_BUILD_ADAPTERS=OFF)\n";
    return 2;
  }
  NamedAdapters chosen;
  if (!choose_adapters(all, c.against, "diff", chosen)) return 2;
  for (const auto& a : chosen)
    c.options.replay_args[a.first] =
        "--against " + a.first + (c.workarounds ? " --workarounds" : "");
  if (!add_plugins(c, chosen)) return 2;
  if (!parse_mix(c.mix, c.options.mix)) {
    std::cerr << "diff: --mix takes weights like V:2,X:1,E:6,D:3\n";
    return 2;
  }
  if (c.options.mix.compact > 0) {
    std::cerr << "diff: --mix K: compact statements are topofuzz fuzz's (the libraries renumber "
                 "by their own rules)\n";
    return 2;
  }
  if (c.options.mix.composite > 0) {
    std::cerr
        << "diff: --mix C: the libraries' composite operators are driven by topofuzz native\n";
    return 2;
  }
  if (!parse_corners(c.corners, c.options.corners)) {
    std::cerr << "diff: --corners takes weights like same-gap:1,same-face:1,any:2\n";
    return 2;
  }
  for (const std::string& name : c.without) {
    const auto& table = diff::feature_table();
    const auto it = std::find_if(table.begin(), table.end(),
                                 [&](const diff::FeatureInfo& f) { return name == f.name; });
    if (it == table.end()) {
      std::vector<std::string> names;
      for (const auto& f : table) names.push_back(f.name);
      std::cerr << fmt::format("diff: --without: unknown feature '{}' ({})\n", name,
                               fmt::join(names, ", "));
      return 2;
    }
    c.options.domain.*(it->capability) = false;
  }
  if (!c.policy.empty()) try {
      c.options.policy = diff::read_policy(c.policy);
    } catch (const std::exception& e) {
      std::cerr << e.what() << "\n";
      return 2;
    }
  c.options.isolate = !c.no_isolate;
  if (c.options.jobs > 1 && c.no_isolate) {
    std::cerr << "diff: --jobs needs forked processes: it cannot be combined with --no-isolate\n";
    return 2;
  }
  c.options.library_verdicts = !c.no_verdicts;
  if (!c.replay.empty()) return run_replay(c, chosen);
  if (c.options.max_seconds <= 0 && c.options.max_operators == 0) c.options.max_seconds = 10;
  try {
    check_output_dir(c.out);  // before the campaign, not after it
  } catch (const OutputError& e) {
    std::cerr << "diff: " << e.what() << "\n";
    return 2;
  }

  std::set<std::string> baseline;
  try {
    if (!c.baseline.empty()) baseline = diff::read_baseline(c.baseline);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  std::vector<diff::AdapterFactory> makers;
  for (const auto& a : chosen) makers.push_back(a.second);
  const bool tty = isatty(STDERR_FILENO) != 0;
  auto progress = [&](const diff::DiffResult& r, bool final) {
    if (!tty && !final) return;
    std::string line = fmt::format("{:6.1f} s ", r.seconds);
    for (const auto& a : r.adapters)
      line += fmt::format(" {}: {} ops ({:.0f}/s)", a.name, a.operators,
                          a.seconds > 0 ? a.operators / a.seconds : 0.0);
    line += fmt::format("  {} finding{}", r.findings.size(), r.findings.size() == 1 ? "" : "s");
    std::cerr << (tty ? "\r" : "") << line << (final ? "\n" : "") << std::flush;
  };
  diff::DiffResult r = diff::run_diff_campaign(makers, c.options, progress);
  std::vector<diff::JudgeRow> judged;
  if (!c.no_validators)
    judged =
        diff::judge_corruptions(makers, diff::corruption_meshes(), c.judge_timeout, &r.findings);
  for (auto& f : r.findings)
    if (f.original_statements == 0) diff::classify_finding(f, c.options.policy);  // validators
  for (const auto& a : r.adapters)
    if (a.declines_dominate())
      std::cerr << fmt::format(
          "diff: warning: {} declined {} of {} operator instances; declare its Capabilities so "
          "the generator stays in its domain\n",
          a.name, a.declined_total(), a.declined_total() + a.operators);
  std::size_t fresh = 0;
  for (auto& f : r.findings) {
    f.known = baseline.count(f.signature) > 0;
    fresh += !f.known;
  }
  try {
    diff::write_findings(c.out, r, judged, c.command_line);
  } catch (const std::exception& e) {
    std::cerr << "diff: cannot write the findings into " << c.out << ": " << e.what() << "\n";
    return 2;
  }
  for (const auto& f : r.findings)
    fmt::print("diff: {} {} [{}] {}: {}\n  {}/{}\n", f.known ? "known" : "NEW", f.id,
               f.classification, f.event.kind, f.event.check, c.out, f.reproducer);
  if (!c.baseline.empty() && fresh == 0 && !r.findings.empty())
    fmt::print(
        "diff: {} finding{}, all known from the baseline (expected), 0 new; report in "
        "{}/findings.md\n",
        r.findings.size(), r.findings.size() == 1 ? "" : "s", c.out);
  else
    fmt::print("diff: {} finding{} ({} new), report in {}/findings.md\n", r.findings.size(),
               r.findings.size() == 1 ? "" : "s", fresh, c.out);
  if (c.fail_on_any) return r.findings.empty() ? 0 : 1;
  return fresh == 0 ? 0 : 1;
}

}  // namespace

void add_diff(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DiffCommand>();
  auto* cmd = app.add_subcommand("diff",
                                 "Differential testing: the same operator sequences through the "
                                 "reference kernel and CGAL / OpenMesh");
  cmd->add_option("-a,--against", o->against,
                  "adapters: cgal, openmesh or all (repeat or comma-separate)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--adapter", o->plugins,
                  "a topofuzz adapter plugin (.so) built against this topofuzz, as "
                  "PATH[:OPTIONS] (repeatable); with --adapter and no --against, only the "
                  "plugins run");
  cmd->add_option("-s,--seed", o->options.seed, "seed (the campaign is deterministic for a seed)")
      ->capture_default_str()
      ->check(whole_number());
  cmd->add_option("-t,--seconds", o->options.max_seconds,
                  "time budget in seconds (default 10 when no budget is given)")
      ->check(positive());
  cmd->add_option("-n,--operators", o->options.max_operators, "operator budget per adapter")
      ->check(whole_number_in(1, 1ull << 62));
  cmd->add_option("--length", o->options.sequence_length,
                  "operators applied per sequence (declined or undrawn choices do not count)")
      ->capture_default_str()
      ->check(whole_number_in(1, 1 << 20));
  cmd->add_option("--max-vertices", o->options.max_vertices, "vertex limit")
      ->capture_default_str()
      ->check(whole_number_in(1, 1 << 20));
  cmd->add_option("--max-edges", o->options.max_edges, "edge limit")
      ->capture_default_str()
      ->check(whole_number_in(1, 1 << 20));
  cmd->add_option("--timeout", o->options.timeout_seconds, "seconds before a worker counts as hung")
      ->capture_default_str()
      ->check(whole_number_in(1, 86400));
  cmd->add_option("--judge-timeout", o->judge_timeout,
                  "seconds a library checker may take on a corrupted structure")
      ->capture_default_str()
      ->check(whole_number_in(1, 86400));
  cmd->add_option("-o,--out", o->out,
                  "findings folder (index.json, findings.md, reproducers); `make findings` writes "
                  "the committed reports/findings")
      ->capture_default_str();
  cmd->add_option("--baseline", o->baseline,
                  "a findings index.json: findings with its signatures are known, not new")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--fail-on-any", o->fail_on_any, "exit 1 on any finding, known or not");
  cmd->add_option("-j,--jobs", o->options.jobs,
                  "processes to split the sequences over (sequence i to process i mod J, the "
                  "operator budget shared, one merged report)")
      ->capture_default_str()
      ->check(whole_number_in(1, 256));
  cmd->add_option("--mix", o->mix, "operator weights, V X E D")->capture_default_str();
  cmd->add_option("--corners", o->corners,
                  "how INSERTEDGE draws its second corner: the same gap, on the same face, any")
      ->capture_default_str();
  cmd->add_option("--without", o->without,
                  "features no adapter is given (repeat or comma-separate): self_loops, "
                  "same_corner, handles, delete_bridge, … (docs/adapter-contract.md)")
      ->delimiter(',');
  cmd->add_option("--policy", o->policy,
                  "a findings policy file (JSON rules that classify findings, tried before the "
                  "built-in table; docs/findings-policy.md)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--print-policy", o->print_policy,
                "print the built-in classification table as a policy file and exit");
  cmd->add_flag(
      "--no-shrink-operators", [o](std::int64_t) { o->options.shrink_operators = false; },
      "shrink reproducers over choices only");
  cmd->add_flag("--stop-at-first", o->options.stop_at_first_finding,
                "end the campaign at the first finding");
  cmd->add_option("--replay", o->replay,
                  "replay .ops reproducers on the adapters instead of a campaign")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--workarounds", o->workarounds,
                "avoid the library calls of known library bugs (the adapters then cover their "
                "domain without them)");
  cmd->add_flag("--no-isolate", o->no_isolate,
                "run in-process instead of in forked workers (debugging)");
  cmd->add_flag("--no-verdicts", o->no_verdicts, "skip the libraries' own validity checkers");
  cmd->add_flag("--leak-check", o->options.leak_check,
                "in a sanitizer build (the debug preset), run LeakSanitizer in every worker "
                "once its sequence is done: a leak is a finding (about 0.1 s a sequence)");
  cmd->add_flag("--no-validators", o->no_validators,
                "skip the corrupted-structure survey of the validators");
  cmd->footer(
      "Exit status: 0 no new finding, 1 a new finding (or any, with --fail-on-any), 2 usage or "
      "input error.");
  cmd->callback([o, cmd, &exit_code] {
    if (o->print_policy) {
      fmt::print("{}", diff::policy_json(diff::builtin_rules()));
      exit_code = 0;
      return;
    }
    if (!o->plugins.empty() && cmd->count("--against") == 0) o->against.clear();
    o->command_line = "topofuzz diff";
    for (const auto& a : cmd->parse_order()) (void)a;
    if (!o->against.empty())
      o->command_line += fmt::format(" --against {}", fmt::join(o->against, ","));
    for (const auto& p : o->plugins) o->command_line += " --adapter " + shell_word(p);
    o->command_line += fmt::format(" --seed {}", o->options.seed);
    if (o->options.max_seconds > 0)
      o->command_line += fmt::format(" --seconds {}", o->options.max_seconds);
    if (o->options.max_operators > 0)
      o->command_line += fmt::format(" --operators {}", o->options.max_operators);
    if (o->workarounds) o->command_line += " --workarounds";
    exit_code = run_diff(*o);
  });
}

}  // namespace topofuzz::cli
