// `topofuzz diff`: differential testing against CGAL and OpenMesh (diff/, adapters/).
#include <fmt/core.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <iostream>

#include "commands.hpp"
#include "topofuzz/diff/campaign.hpp"
#include "topofuzz/formats/ops.hpp"
#ifdef TOPOFUZZ_HAVE_ADAPTERS
#include "cgal_adapter.hpp"
#include "openmesh_adapter.hpp"
#endif

namespace topofuzz::cli {

namespace {

struct DiffCommand {
  diff::DiffOptions options;
  std::vector<std::string> against = {"all"};
  std::string out = "reports/findings";
  std::string baseline;
  std::vector<std::string> replay;
  bool workarounds = false;
  bool no_isolate = false, no_verdicts = false, no_validators = false, fail_on_any = false;
  std::string command_line;
  unsigned judge_timeout = 2;
};

std::vector<std::pair<std::string, diff::AdapterFactory>> registry(bool workarounds) {
  std::vector<std::pair<std::string, diff::AdapterFactory>> r;
#ifdef TOPOFUZZ_HAVE_ADAPTERS
  r.emplace_back("cgal", [workarounds] { return cgal::make_adapter(workarounds); });
  r.emplace_back("openmesh", [workarounds] { return openmesh::make_adapter(workarounds); });
#else
  (void)workarounds;
#endif
  return r;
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
      if (r.events.empty())
        fmt::print("{}: {}: {} operators, agrees with the reference\n", file, name,
                   r.stats.operators);
      for (const auto& e : r.events) {
        code = 1;
        fmt::print("{}: {}: {} ({}) after operator {} `{}`{}\n  expected: {}\n  actual:   {}\n",
                   file, name, e.kind, e.check, e.statement, e.op,
                   e.route.empty() ? "" : " done by " + e.route, e.expected, e.actual);
      }
    }
  }
  return code;
}

int run_diff(DiffCommand& c) {
  const auto all = registry(c.workarounds);
  if (all.empty()) {
    std::cerr << "diff: this topofuzz was built without adapters (TOPOFUZZ_BUILD_ADAPTERS=OFF)\n";
    return 2;
  }
  std::vector<std::pair<std::string, diff::AdapterFactory>> chosen;
  for (const std::string& want : c.against) {
    bool found = false;
    for (const auto& a : all)
      if (want == "all" || want == a.first) {
        found = true;
        if (std::none_of(chosen.begin(), chosen.end(),
                         [&](const auto& x) { return x.first == a.first; }))
          chosen.push_back(a);
      }
    if (!found) {
      std::vector<std::string> names;
      for (const auto& a : all) names.push_back(a.first);
      std::cerr << fmt::format("diff: unknown adapter '{}' (all, {})\n", want,
                               fmt::join(names, ", "));
      return 2;
    }
  }
  c.options.isolate = !c.no_isolate;
  c.options.library_verdicts = !c.no_verdicts;
  if (!c.replay.empty()) return run_replay(c, chosen);
  if (c.options.max_seconds <= 0 && c.options.max_operators == 0) c.options.max_seconds = 10;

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
  std::size_t fresh = 0;
  for (auto& f : r.findings) {
    f.known = baseline.count(f.signature) > 0;
    fresh += !f.known;
  }
  diff::write_findings(c.out, r, judged, c.command_line);
  for (const auto& f : r.findings)
    fmt::print("diff: {} {} [{}] {}: {}\n  {}/{}\n", f.known ? "known" : "NEW", f.id,
               f.classification, f.event.kind, f.event.check, c.out, f.reproducer);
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
  cmd->add_option("-s,--seed", o->options.seed, "seed (the campaign is deterministic for a seed)")
      ->capture_default_str();
  cmd->add_option("-t,--seconds", o->options.max_seconds,
                  "time budget in seconds (default 10 when no budget is given)");
  cmd->add_option("-n,--operators", o->options.max_operators, "operator budget per adapter");
  cmd->add_option("--length", o->options.sequence_length, "statements per sequence")
      ->capture_default_str();
  cmd->add_option("--max-vertices", o->options.max_vertices, "vertex limit")->capture_default_str();
  cmd->add_option("--max-edges", o->options.max_edges, "edge limit")->capture_default_str();
  cmd->add_option("--timeout", o->options.timeout_seconds, "seconds before a worker counts as hung")
      ->capture_default_str();
  cmd->add_option("--judge-timeout", o->judge_timeout,
                  "seconds a library checker may take on a corrupted structure")
      ->capture_default_str();
  cmd->add_option("-o,--out", o->out, "findings folder (index.json, findings.md, reproducers)")
      ->capture_default_str();
  cmd->add_option("--baseline", o->baseline,
                  "a findings index.json: findings with its signatures are known, not new");
  cmd->add_flag("--fail-on-any", o->fail_on_any, "exit 1 on any finding, known or not");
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
  cmd->add_flag("--no-validators", o->no_validators,
                "skip the corrupted-structure survey of the validators");
  cmd->footer(
      "Exit status: 0 no new finding, 1 a new finding (or any, with --fail-on-any), 2 usage or "
      "input error.");
  cmd->callback([o, cmd, &exit_code] {
    o->command_line = "topofuzz diff";
    for (const auto& a : cmd->parse_order()) (void)a;
    o->command_line +=
        fmt::format(" --against {} --seed {}", fmt::join(o->against, ","), o->options.seed);
    if (o->options.max_seconds > 0)
      o->command_line += fmt::format(" --seconds {}", o->options.max_seconds);
    if (o->options.max_operators > 0)
      o->command_line += fmt::format(" --operators {}", o->options.max_operators);
    if (o->workarounds) o->command_line += " --workarounds";
    exit_code = run_diff(*o);
  });
}

}  // namespace topofuzz::cli
