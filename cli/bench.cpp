// `topofuzz bench` and `topofuzz report`: run the benchmark suites, write their Google
// Benchmark JSON, and turn the latest JSON files into reports/index.html (reports/tools).
#include <fmt/core.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "commands.hpp"

namespace topofuzz::cli {

namespace fs = std::filesystem;

namespace {

/// The folder of the running executable (build/<preset>/cli).
fs::path self_dir() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return fs::current_path();
  buf[n] = '\0';
  return fs::path(buf).parent_path();
}

int run(const std::string& command) {
  std::cerr << "+ " << command << "\n";
  const int rc = std::system(command.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 2;
}

struct BenchOptions {
  bool full = false;
  std::string out = "reports/bench";
  std::string filter;
};

int run_bench(const BenchOptions& o) {
  const fs::path bench = self_dir().parent_path() / "bench";
  const fs::path faces = bench / "topofuzz_bench_faces", import = bench / "topofuzz_bench_import";
  if (!fs::exists(faces)) {
    std::cerr << "bench: " << faces.string()
              << " is missing (build with TOPOFUZZ_BUILD_ADAPTERS=ON)\n";
    return 2;
  }
  fs::create_directories(o.out);
  const std::string filter = o.filter.empty() ? "" : " --benchmark_filter='" + o.filter + "'";
  int rc = run(fmt::format("'{}' {}{} --benchmark_out='{}/faces.json' --benchmark_out_format=json",
                           faces.string(), o.full ? "" : "--quick", filter, o.out));
  if (rc == 0 && o.full && fs::exists(import))
    rc =
        run(fmt::format("'{}' --benchmark_repetitions=3 --benchmark_out='{}/import.json' "
                        "--benchmark_out_format=json",
                        import.string(), o.out));
  if (rc == 0) {
    const fs::path cli = self_dir() / "topofuzz";
    rc = run(fmt::format(
        "'{}' fuzz --seconds {} --stats '{}/fuzz.json' --out '{}/fuzz-findings' > /dev/null",
        cli.string(), o.full ? 30 : 5, o.out, o.out));
  }
  if (rc == 0)
    std::cerr << "bench: results in " << o.out
              << "/ (turn them into a report with `topofuzz report`)\n";
  return rc == 0 ? 0 : 1;
}

struct ReportOptions {
  std::string in = "reports", out = "reports";
};

int run_report(const ReportOptions& o) {
  const fs::path script = fs::path(TOPOFUZZ_SOURCE_DIR) / "reports" / "tools" / "make_report.py";
  if (!fs::exists(script)) {
    std::cerr << "report: " << script.string() << " is missing\n";
    return 2;
  }
  // Debian's interpreter, which has python3-matplotlib, before whatever python3 is on PATH
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  return run(fmt::format("{} '{}' --in '{}' --out '{}'", python, script.string(), o.in, o.out)) == 0
             ? 0
             : 2;
}

}  // namespace

void add_bench(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  auto* cmd =
      app.add_subcommand("bench", "Run the benchmark suites (Google Benchmark JSON into --out)");
  cmd->add_flag(
      "--full", o->full,
      "the full sweep (s up to 2^20, up to 10^6 faces, the import benchmark); default quick");
  cmd->add_option("-o,--out", o->out, "folder for faces.json, import.json, fuzz.json")
      ->capture_default_str();
  cmd->add_option("--filter", o->filter, "a Google Benchmark filter regex");
  cmd->footer("Exit status: 0 done, 1 a suite failed, 2 usage error.");
  cmd->callback([o, &exit_code] { exit_code = run_bench(*o); });

  auto r = std::make_shared<ReportOptions>();
  auto* rep = app.add_subcommand("report",
                                 "Turn the latest benchmark, mutant, findings and fuzzing JSON "
                                 "into index.html and summary.md");
  rep->add_option("--in", r->in, "folder with bench/, mutants.json and findings/")
      ->capture_default_str();
  rep->add_option("-o,--out", r->out, "folder for index.html, summary.md and plots/")
      ->capture_default_str();
  rep->callback([r, &exit_code] { exit_code = run_report(*r); });
}

}  // namespace topofuzz::cli
