// `topofuzz exhaust --max-edges N`: bounded-exhaustive verification (fuzz/exhaust.hpp,
// diff/exhaust.hpp, docs/exhaust.md, contracts §5).
#include "topofuzz/diff/exhaust.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "adapters.hpp"
#include "commands.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/formats/output.hpp"
#include "topofuzz/oracles/canonical.hpp"
#include "validators.hpp"

namespace topofuzz::cli {

namespace {

namespace fs = std::filesystem;

struct ExhaustCommand {
  int max_edges = 0;
  std::string json;
  std::string write_maps;
  std::vector<std::string> against;
  std::vector<std::string> policies = {"implicit", "linear", "balanced", "hybrid"};
  unsigned jobs = 0;  ///< 0: every core
  bool workarounds = false, no_isolate = false, no_verdicts = false;
  std::string baseline;
  std::string out = "build/reports/exhaust";
  unsigned timeout = 20;
  std::string command_line;
};

std::string plural(std::uint64_t n, const char* word) {
  return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

void write_maps(const exhaust::Enumeration& e, const std::string& dir) {
  for (int n = 1; n <= e.max_edges; ++n) {
    const std::string sub = (fs::path(dir) / std::to_string(n)).string();
    prepare_output_dir(sub);
    const auto& maps = e.by_edges[static_cast<std::size_t>(n)];
    for (std::size_t i = 0; i < maps.size(); ++i) {
      const exhaust::Map& m = maps[i];
      LinearMesh mesh;
      apply_script(mesh, m.build);
      std::string text = write_ops(m.build, expectation_of(mesh.rotations()));
      const auto eol = text.find('\n');
      text = text.substr(0, eol + 1) +
             fmt::format(
                 "# map {} of {} with {}: {}, {}, genus {}; {} (rooted maps: {}); "
                 "canonical {}\n",
                 i, maps.size(), plural(static_cast<std::uint64_t>(n), "edge"),
                 plural(static_cast<std::uint64_t>(m.vertices), "vertex"),
                 plural(static_cast<std::uint64_t>(m.faces), "face"), m.genus,
                 plural(m.automorphisms, "automorphism"), m.rooted(),
                 canonical_form(mesh.rotations()).digest()) +
             text.substr(eol + 1);
      write_file_atomically((fs::path(sub) / (std::to_string(i) + ".ops")).string(), text);
    }
  }
}

int run_exhaust(ExhaustCommand& c) {
  // With --json - the JSON is standard output, so the readable summary goes to stderr.
  std::FILE* const out = c.json == "-" ? stderr : stdout;
  if (c.max_edges < 1) {
    std::cerr << fmt::format("exhaust: --max-edges {}: a map has at least 1 edge (1 … {})\n",
                             c.max_edges, exhaust::kMaxEdges);
    return 2;
  }
  if (c.max_edges > exhaust::kMaxEdges) {
    std::cerr << fmt::format(
        "exhaust: --max-edges {} is outside 1 … {}: N = {} would take {} on a 2-core machine "
        "(N = 6: {}); choose a smaller N\n",
        c.max_edges, exhaust::kMaxEdges, c.max_edges, exhaust::expected_cost(c.max_edges),
        exhaust::expected_cost(6));
    return 2;
  }
  for (const std::string& p : c.policies)
    if (p != "implicit" && p != "linear" && p != "balanced" && p != "hybrid") {
      std::cerr << "exhaust: unknown face policy '" << p
                << "' (implicit, linear, balanced, hybrid)\n";
      return 2;
    }
  NamedAdapters chosen;
  if (!c.against.empty() &&
      !choose_adapters(adapter_registry(c.workarounds), c.against, "exhaust", chosen))
    return 2;
  if (!c.against.empty() && chosen.empty()) {
    std::cerr
        << "exhaust: this topofuzz was built without adapters (TOPOFUZZ_BUILD_ADAPTERS=OFF)\n";
    return 2;
  }
  std::set<std::string> baseline;
  try {
    if (!c.json.empty() && c.json != "-") check_output_file(c.json);
    if (!c.write_maps.empty()) check_output_dir(c.write_maps);
    if (!chosen.empty()) check_output_dir(c.out);
    if (!c.baseline.empty()) baseline = diff::read_baseline(c.baseline);
  } catch (const std::exception& e) {
    std::cerr << "exhaust: " << e.what() << "\n";
    return 2;
  }
  exhaust::CheckOptions co;
  co.policies = c.policies;
  co.jobs = c.jobs ? c.jobs : std::max(1u, std::thread::hardware_concurrency());
  const bool tty = isatty(STDERR_FILENO) != 0;

  // 1. The maps, against the literature.
  const exhaust::Enumeration e = exhaust::enumerate_maps(c.max_edges);
  const std::vector<exhaust::CountRow> rows = exhaust::count_rows(e);
  bool counts_agree = true;
  fmt::print(
      out,
      "exhaust: maps with 1 … {} edges, up to orientation-preserving isomorphism ({:.2f} s, {} "
      "grown maps coded)\n",
      c.max_edges, e.seconds, e.candidates);
  fmt::print(out, "  {:>5} {:>10} {:>12} {:>12}  {}\n", "edges", "maps", "rooted", "literature",
             "");
  for (int n = 1; n <= c.max_edges; ++n) {
    std::uint64_t u = 0, r = 0, x = 0;
    bool agree = true;
    for (const auto& row : rows)
      if (row.edges == n) {
        u += row.unrooted;
        r += row.rooted;
        x += row.expected;
        agree = agree && row.rooted == row.expected;
      }
    counts_agree = counts_agree && agree;
    fmt::print(out, "  {:>5} {:>10} {:>12} {:>12}  {}\n", n, u, r, x,
               agree ? "equal for every (faces, genus)" : "DIFFERENT");
  }
  for (const auto& row : rows)
    if (row.rooted != row.expected)
      fmt::print(out,
                 "exhaust: FAILED: {} edges, {} faces, genus {}: {} rooted maps enumerated, the "
                 "recurrence of Carrell and Chapuy counts {}\n",
                 row.edges, row.faces, row.genus, row.rooted, row.expected);

  // 2. Every instance under every policy.
  auto progress = [&](const char* what) {
    return [&, what](std::size_t done, std::size_t total) {
      if (tty) std::cerr << fmt::format("\r{}: {} of {} maps", what, done, total) << std::flush;
    };
  };
  const exhaust::CheckResult checked = exhaust::check_all(e, co, progress("exhaust"));
  if (tty) std::cerr << "\r\033[K";
  const exhaust::Instances& t = checked.instances;
  fmt::print(
      out,
      "exhaust: {} operator instances applied (V {}, X {}, E {}, D {}) and {} rejected, "
      "each under {} ({}) with every oracle: {} failure{} ({:.1f} s, {} job{})\n",
      t.applied(), t.create_vertex, t.delete_vertex, t.insert_edge, t.delete_edge, t.rejected,
      fmt::format("{} polic{}", co.policies.size(), co.policies.size() == 1 ? "y" : "ies"),
      fmt::join(co.policies, ", "), checked.failures.size(),
      checked.failures.size() == 1 ? "" : "s", checked.seconds, co.jobs, co.jobs == 1 ? "" : "s");
  for (const auto& f : checked.failures)
    fmt::print(out, "exhaust: FAILED under {}: {}\n{}", f.policy, f.message, write_ops(f.script));

  // 3. The libraries.
  diff::ExhaustDiffResult dr;
  std::size_t fresh = 0;
  if (!chosen.empty()) {
    diff::DiffOptions o;
    o.isolate = !c.no_isolate;
    o.library_verdicts = !c.no_verdicts;
    o.timeout_seconds = c.timeout;
    std::vector<diff::AdapterFactory> makers;
    for (const auto& a : chosen) makers.push_back(a.second);
    const auto cases = exhaust::valid_cases(e, co);
    dr = diff::run_exhaustive_diff(
        makers, cases, o, co.jobs, [&](std::size_t a, std::size_t done, std::size_t total) {
          if (tty)
            std::cerr << fmt::format("\rexhaust --against {}: {} of {} maps", chosen[a].first, done,
                                     total)
                      << std::flush;
        });
    if (tty) std::cerr << "\r\033[K";
    for (const auto& a : dr.adapters) {
      std::uint64_t unsupported = 0;
      for (const auto& [k, n] : a.unsupported) unsupported += n;
      fmt::print(out,
                 "exhaust: {} ({}): {} instances run ({} operators), {} outside its declared "
                 "capabilities, {} declined ({:.1f} s)\n",
                 a.name, a.version, a.sequences, a.operators, unsupported, a.declined_total(),
                 a.seconds);
    }
    diff::DiffResult as_diff;
    as_diff.adapters = dr.adapters;
    as_diff.findings = dr.findings;
    as_diff.seconds = dr.seconds;
    for (auto& f : as_diff.findings) {
      f.known = baseline.count(f.signature) > 0;
      fresh += !f.known;
    }
    try {
      diff::write_findings(c.out, as_diff, {}, c.command_line);
    } catch (const std::exception& ex) {
      std::cerr << "exhaust: cannot write the findings into " << c.out << ": " << ex.what() << "\n";
      return 2;
    }
    dr.findings = as_diff.findings;
    for (const auto& f : dr.findings)
      fmt::print(out, "exhaust: {} {} [{}] {}: {} ({} statements)\n  {}/{}\n",
                 f.known ? "known" : "NEW", f.id, f.classification, f.event.kind, f.event.check,
                 f.statements, c.out, f.reproducer);
    fmt::print(out, "exhaust: {} ({} new), report in {}/findings.md\n",
               plural(dr.findings.size(), "finding"), fresh, c.out);
  }

  try {
    if (!c.write_maps.empty()) {
      write_maps(e, c.write_maps);
      fmt::print(out, "exhaust: maps written under {}/<edges>/<index>.ops\n", c.write_maps);
    }
    if (!c.json.empty()) {
      nlohmann::json j;
      j["max_edges"] = c.max_edges;
      j["maps"] = nlohmann::json::array();
      for (const auto& row : rows)
        j["maps"].push_back({{"edges", row.edges},
                             {"faces", row.faces},
                             {"genus", row.genus},
                             {"unrooted", row.unrooted},
                             {"rooted", row.rooted},
                             {"literature", row.expected}});
      j["counts_agree"] = counts_agree;
      j["instances"] = {{"create_vertex", t.create_vertex},
                        {"delete_vertex", t.delete_vertex},
                        {"insert_edge", t.insert_edge},
                        {"delete_edge", t.delete_edge},
                        {"rejected", t.rejected}};
      j["policies"] = co.policies;
      j["failures"] = nlohmann::json::array();
      for (const auto& f : checked.failures)
        j["failures"].push_back(
            {{"policy", f.policy}, {"message", f.message}, {"script", write_ops(f.script)}});
      j["findings"] = nlohmann::json::array();
      for (const auto& f : dr.findings)
        j["findings"].push_back(
            {{"adapter", f.library},
             {"kind", f.event.kind},
             {"check", f.event.check},
             {"rule", f.event.rule},
             {"id", f.id},
             {"classification", f.classification},
             {"known", f.known},
             {"reproducer",
              f.reproducer.empty() ? "" : (fs::path(c.out) / f.reproducer).string()}});
      j["adapters"] = nlohmann::json::array();
      for (const auto& a : dr.adapters)
        j["adapters"].push_back({{"name", a.name},
                                 {"version", a.version},
                                 {"instances", a.sequences},
                                 {"operators", a.operators},
                                 {"unsupported", a.unsupported},
                                 {"declined", a.declined},
                                 {"seconds", a.seconds}});
      j["seconds"] = {
          {"enumeration", e.seconds}, {"instances", checked.seconds}, {"libraries", dr.seconds}};
      j["jobs"] = co.jobs;
      const std::string text = j.dump(1) + "\n";
      if (c.json == "-")
        std::cout << text;
      else
        write_file_atomically(c.json, text);
    }
  } catch (const std::exception& ex) {
    std::cerr << "exhaust: " << ex.what() << "\n";
    return 2;
  }
  const bool failed = !counts_agree || !checked.failures.empty() ||
                      (c.baseline.empty() ? !dr.findings.empty() : fresh > 0);
  return failed ? 1 : 0;
}

}  // namespace

void add_exhaust(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ExhaustCommand>();
  auto* cmd = app.add_subcommand(
      "exhaust",
      "Bounded-exhaustive verification: every map up to N edges, every operator instance on it "
      "under every face policy, and with --against every library on each");
  cmd->add_option("-N,--max-edges", o->max_edges,
                  "the largest number of edges (1 … 8; 6 takes a minute, 7 a quarter of an hour)")
      ->required();
  cmd->add_option("--json", o->json, "the summary as JSON (contracts §5); - for standard output");
  cmd->add_option("--write-maps", o->write_maps,
                  "write every map once as DIR/<edges>/<index>.ops (CREATEVERTEX and INSERTEDGE "
                  "from the empty mesh)");
  cmd->add_option("-a,--against", o->against, "adapters: cgal, openmesh or all (comma-separate)")
      ->delimiter(',');
  cmd->add_option("--policies", o->policies, "face policies (comma-separate)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("-j,--jobs", o->jobs, "forked workers for the instances (default: every core)")
      ->check(whole_number_in(1, 256));
  cmd->add_option("--baseline", o->baseline,
                  "a findings index.json: its signatures are known, and only a new one fails")
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", o->out, "findings folder of --against")->capture_default_str();
  cmd->add_option("--timeout", o->timeout, "seconds before an instance counts as hung")
      ->capture_default_str()
      ->check(whole_number_in(1, 86400));
  cmd->add_flag("--workarounds", o->workarounds, "avoid the library calls of known library bugs");
  cmd->add_flag("--no-isolate", o->no_isolate, "run the libraries in-process (debugging)");
  cmd->add_flag("--no-verdicts", o->no_verdicts, "skip the libraries' own validity checkers");
  cmd->footer(
      "Exit status: 0 the counts equal the literature, every check held and no new finding; 1 "
      "otherwise; 2 usage or input error.");
  cmd->callback([o, &exit_code] {
    o->command_line = "topofuzz exhaust --max-edges " + std::to_string(o->max_edges);
    exit_code = run_exhaust(*o);
  });
}

}  // namespace topofuzz::cli
