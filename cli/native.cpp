// `topofuzz native`: the libraries' own composite operators against the catalog's programs
// (diff/native.hpp, docs/native-operators.md).
#include "topofuzz/diff/native.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "adapters.hpp"
#include "commands.hpp"
#include "finding_folder.hpp"
#include "topofuzz/formats/format_error.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/formats/output.hpp"
#include "topofuzz/oracles/composite_check.hpp"
#include "validators.hpp"

namespace topofuzz::cli {

namespace {

namespace fs = std::filesystem;

struct NativeCommand {
  diff::NativeOptions options;
  std::vector<std::string> against = {"all"};
  std::vector<std::string> plugins;                ///< --adapter PATH[:OPTIONS]
  std::map<std::string, std::string> replay_args;  ///< per adapter: how a replay names it
  std::uint64_t sequences = 0;
  double seconds = 0;
  std::string out = "build/reports/native";
  std::vector<std::string> replay;
  std::string baseline;  ///< a previous run's index.json: its findings are expected
  bool no_isolate = false, no_verdicts = false;
  bool shrink = false;  ///< --replay --shrink: write each failing program shrunk into `out`
  bool workarounds = false;  ///< avoid the library calls of the bugs already reported
};

void print_event(const std::string& where, const diff::Event& e) {
  std::cout << fmt::format(
      "{}: {} {} {} at step {} `{}` (route {})\n  expected: {}\n  actual:   {}\n", where, e.kind,
      e.check, e.rule, e.statement + 1, e.op, e.route, e.expected, e.actual);
}

/// --shrink: shrinks the replayed program while the same finding comes out on `name` and
/// writes it to c.out/<the file's name> (never over the input). False on a write error.
bool shrink_replayed(const NativeCommand& c, const std::string& file, const std::string& name,
                     const diff::AdapterFactory& make, const diff::Event& fatal,
                     diff::NativeProgram program) {
  const std::string sig = fatal.signature(name);
  diff::Event event = fatal;
  const std::size_t before = program.statements();
  program.steps.resize(std::min(program.steps.size(), fatal.statement + 1));
  program = diff::shrink_native_program(
      std::move(program),
      [&](const diff::NativeProgram& p) -> std::optional<diff::Event> {
        const diff::NativeRun x =
            diff::replay_native_isolated(make, p.start, p.start_holes, p.steps, c.options);
        if (const diff::Event* e = x.fatal(); e && e->signature(name) == sig) return *e;
        return std::nullopt;
      },
      event);
  const std::string out = (fs::path(c.out) / fs::path(file).filename()).string();
  try {
    prepare_output_dir(c.out);
    check_output_file(out, {file});
    // the input's first comment line (a finding's id and kind) stays first
    std::string first;
    if (std::ifstream in(file); std::getline(in, first) && first.rfind("# ", 0) != 0) first.clear();
    write_file_atomically(
        out, (first.empty() ? "" : first + "\n") +
                 fmt::format("# shrunk on {} from {} to {} statements ({} {} {}; topofuzz native "
                             "--replay --shrink), then {} native steps\n",
                             name, before, program.statements(), event.kind, event.check,
                             event.rule, program.steps.size()) +
                 diff::native_ops(program.start, program.start_holes, program.steps));
  } catch (const std::exception& e) {
    std::cerr << "native: " << e.what() << "\n";
    return false;
  }
  std::cout << fmt::format("{} on {}: shrunk from {} to {} statements: {}\n", file, name, before,
                           program.statements(), out);
  return true;
}

int replay_files(const NativeCommand& c, const NamedAdapters& chosen) {
  int status = 0;
  for (const std::string& file : c.replay) {
    Script start;
    std::vector<Dart> start_holes;
    std::vector<CompositeOp> steps;
    try {
      const OpsProgram program = read_ops_file(file);
      diff::split_native_program(program, file, start, start_holes, steps);
      // The program must run on the reference: an operator it rejects or a composite whose
      // precondition fails is an input error naming its line, never a finding.
      std::vector<int> lines;
      for (const OpsStatement& s : program.statements)
        if (s.is_op() || s.is_composite) lines.push_back(s.line);
      LinearMesh ref;
      HoleFlags holes;
      std::size_t at = 0;
      try {
        for (; at < start.size(); ++at) apply_op(ref, start[at]);
        for (const OpsStatement& s : program.statements)
          if (s.hole == HoleStatement::mark) {
            if (!ref.rotations().has_edge(s.hole_dart.edge()))
              throw FormatError(file, s.line,
                                "H " + to_string(s.hole_dart) + ": edge " +
                                    std::to_string(s.hole_dart.edge().value) + " does not exist");
            holes.set_face(ref.rotations(), s.hole_dart, true);
          }
        for (const CompositeOp& op : steps) {
          apply_composite(ref, op, holes);
          ++at;
        }
      } catch (const TopologyError& e) {
        throw FormatError(file, at < lines.size() ? lines[at] : 0, e.what());
      }
    } catch (const FormatError& e) {
      std::cerr << "native: " << e.what() << "\n";
      return 2;
    }
    for (const auto& [name, make] : chosen) {
      const diff::NativeRun r =
          diff::replay_native_isolated(make, start, start_holes, steps, c.options);
      const std::string where = file + " on " + name;
      for (const diff::Event& e : r.events) print_event(where, e);
      if (const diff::Event* fatal = r.fatal()) {
        status = 1;
        if (c.shrink && !shrink_replayed(c, file, name, make, *fatal,
                                         diff::NativeProgram{start, start_holes, steps}))
          return 2;
      } else if (!r.stopped.empty()) {  // outside the library's documented domain
        std::cerr << fmt::format("native: {}: not replayed on {} past {}\n", file, name, r.stopped);
        return 2;
      } else {
        std::cout << fmt::format("{}: {} native steps applied, every state agrees\n", where,
                                 r.steps.size());
      }
    }
  }
  return status;
}

int run_native(NativeCommand& c) {
  const NamedAdapters all = native_adapter_registry(c.workarounds);
  if (all.empty() && !c.against.empty()) {
    std::cerr << "native: this topofuzz was built without adapters (TOPOFUZZ_BUILD_ADAPTERS=OFF)\n";
    return 2;
  }
  NamedAdapters chosen;
  if (!choose_adapters(all, c.against, "native", chosen)) return 2;
  for (const auto& a : chosen)
    c.replay_args[a.first] = "--against " + a.first + (c.workarounds ? " --workarounds" : "");
  // a plugin's native operators (Adapter::native_operators) are driven like the built-in ones
  if (!add_adapter_plugins(c.plugins, "native", chosen, c.replay_args)) return 2;
  c.options.isolate = !c.no_isolate;
  c.options.library_verdicts = !c.no_verdicts;
  if (!c.replay.empty()) return replay_files(c, chosen);
  if (c.sequences == 0 && c.seconds == 0) c.seconds = 10;
  try {
    check_output_dir(c.out);  // a file, or a folder that cannot be made, is refused now
  } catch (const std::exception& e) {
    std::cerr << "native: " << e.what() << "\n";
    return 2;
  }
  std::set<std::string> baseline;
  try {
    if (!c.baseline.empty()) baseline = diff::read_baseline(c.baseline);
  } catch (const std::exception& e) {
    std::cerr << "native: " << e.what() << "\n";
    return 2;
  }
  std::vector<diff::NativeCampaign> runs;
  for (const auto& [name, make] : chosen) {
    runs.push_back(diff::run_native_campaign(make, c.options, c.sequences, c.seconds));
    const diff::NativeCampaign& r = runs.back();
    std::uint64_t applied = 0;
    for (const auto& [op, s] : r.stats) applied += s.applied;
    std::cout << fmt::format(
        "{}: {} sequences, {} native operators applied in {:.1f} s, {} findings\n", name,
        r.sequences, applied, r.seconds, r.findings.size());
    for (const auto& [op, s] : r.stats) {
      std::cout << fmt::format("  {:22} {:>7} applied {:>7} outside the library's domain  ({})\n",
                               op, s.applied, s.outside_library, s.route);
      for (const auto& [call, n] : s.calls)
        if (call != s.route) std::cout << fmt::format("  {:22} {:>7} times {}\n", "", n, call);
    }
  }
  std::vector<diff::Finding*> all_findings;
  for (diff::NativeCampaign& r : runs)
    for (diff::Finding& f : r.findings) all_findings.push_back(&f);
  const std::size_t findings = all_findings.size();
  std::size_t fresh = 0;
  try {
    fresh = write_finding_folder(c.out, all_findings, ".ops", baseline, "native.md",
                                 [&] { return diff::native_report_md(runs, c.options); });
  } catch (const std::exception& e) {
    std::cerr << "native: " << e.what() << "\n";
    return 2;
  }
  std::cout << fmt::format("wrote {}/native.md and {} reproducers\n", c.out, findings);
  for (const diff::NativeCampaign& r : runs)
    for (const diff::Finding& f : r.findings)
      std::cout << fmt::format(
          "  {} ({}): {} {} at `{}`\n    replay: topofuzz native {}{} --replay {}/{}\n", f.id,
          f.classification, f.event.kind, f.event.check, f.event.op,
          c.replay_args.count(f.library) ? c.replay_args.at(f.library) : "--against " + f.library,
          c.options.robustness ? " --robustness" : "", c.out, f.reproducer);
  return finding_status("native", findings, fresh, c.baseline);
}

}  // namespace

void add_native(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<NativeCommand>();
  auto* cmd = app.add_subcommand(
      "native",
      "The libraries' own composite operators (CGAL::Euler, Polyhedron_3, the combinatorial map, "
      "OpenMesh's "
      "PolyConnectivity and TriConnectivity) "
      "against the catalog's minimal-operator programs, inside each library's documented domain");
  add_campaign_options(*cmd, o->against, o->options.seed, o->seconds,
                       "adapters: cgal, openmesh, cgal-polyhedron, cgal-polyhedron-euler, "
                       "openmesh-tri, cgal-lcc or all");
  cmd->add_option("-n,--sequences", o->sequences, "sequences per adapter")
      ->check(whole_number_in(1, 1ull << 40));
  cmd->add_option("--steps", o->options.steps, "composite operators per sequence")
      ->capture_default_str()
      ->check(whole_number_in(1, 1 << 16));
  cmd->add_option("--timeout", o->options.timeout_seconds, "seconds before a worker counts as hung")
      ->capture_default_str()
      ->check(whole_number_in(1, 86400));
  cmd->add_option("-o,--out", o->out, "folder for native.md and the reproducers")
      ->capture_default_str();
  cmd->add_option("--adapter", o->plugins,
                  "a topofuzz adapter plugin (.so) built against this topofuzz, as "
                  "PATH[:OPTIONS] (repeatable): its native operators are driven like the "
                  "built-in ones; with --adapter and no --against, only the plugins run");
  cmd->add_option("--replay", o->replay,
                  "replay .ops v2 programs (a start of minimal operators, then composite "
                  "statements) natively instead of a campaign")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--shrink", o->shrink,
                "with --replay: shrink each program that fails (its steps and its start mesh) "
                "while the same finding comes out, and write it into --out under its file name");
  cmd->add_option("--baseline", o->baseline,
                  "a previous run's index.json: exit 0 when every finding's signature is in it "
                  "(a known library bug), 1 only for a new one");
  cmd->add_flag("--robustness", o->options.robustness,
                "draw instances outside each library's documented domain and give them to it: a "
                "crash or a broken structure there is an outside_domain finding, reported apart");
  cmd->add_flag("--workarounds", o->workarounds,
                "avoid the library calls of the bugs already reported in reports/native (as the "
                "tests do): a campaign then measures the steady state");
  cmd->add_flag("--no-isolate", o->no_isolate, "run in-process instead of in forked workers");
  cmd->add_flag("--no-verdicts", o->no_verdicts, "skip the libraries' own validity checkers");
  cmd->footer(
      "Exit status: 0 no finding (a replay: every state agrees), 1 a finding, 2 usage "
      "or input error.");
  cmd->callback([o, cmd, &exit_code] {
    if (!o->plugins.empty() && cmd->count("--against") == 0) o->against.clear();
    exit_code = run_native(*o);
  });
}

}  // namespace topofuzz::cli
