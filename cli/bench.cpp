// `topofuzz bench` and `topofuzz report`: run the benchmark suites, write their Google
// Benchmark JSON and a record of the run (run.json), and turn the latest JSON files into
// index.html and summary.md (reports/tools/make_report.py).
//
// Both write under build/ by default, so that `topofuzz bench && topofuzz report` from the
// repository root changes nothing tracked; only an explicit `report --in reports --out
// reports` (`make report`) rewrites the committed report.
#include <fmt/core.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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

/// `s` as one POSIX shell word: in single quotes, each ' written as '\''.
std::string shell_quote(const std::string& s) {
  std::string quoted = "'";
  for (const char c : s) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// The command line this process was started with, as a shell would accept it.
std::string command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string line, arg;
  while (std::getline(in, arg, '\0')) {
    const bool plain = !arg.empty() && arg.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789_-+=./:,@%") == std::string::npos;
    line += (line.empty() ? "" : " ") + (plain ? arg : shell_quote(arg));
  }
  return line.empty() ? "topofuzz bench" : line;
}

/// The current time as ISO-8601 UTC, e.g. 2026-12-16T08:00:00Z.
std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

/// The CPU model from /proc/cpuinfo ("?" when it cannot be read).
std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "?";
}

/// Host name and operating system from uname(2).
std::pair<std::string, std::string> host_and_os() {
  struct utsname u {};
  if (::uname(&u) != 0) return {"?", "?"};
  return {u.nodename, fmt::format("{} {} {}", u.sysname, u.release, u.machine)};
}

int run_shell(const std::string& command) {
  std::cerr << "+ " << command << "\n";
  const int rc = std::system(command.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 2;
}

struct BenchOptions {
  bool full = false;
  std::string out = "build/reports/bench";
  std::string filter;
};

/// The executables `bench` runs.
struct BenchPrograms {
  fs::path faces, import, native, cli;
};

/// Checks the options and the programs before anything runs, then creates --out. Returns a
/// message naming the problem, or an empty string when all is well.
std::string check_options(const BenchOptions& o, const BenchPrograms& p) {
  if (o.out.empty()) return "--out is empty";
  std::error_code ec;
  if (fs::exists(o.out, ec) && !fs::is_directory(o.out, ec))
    return fmt::format("--out {} exists and is not a directory", o.out);
  if (!fs::exists(p.faces))
    return fmt::format("{} is missing (build with TOPOFUZZ_BUILD_ADAPTERS=ON)", p.faces.string());
  if (!fs::exists(p.cli)) return fmt::format("{} is missing", p.cli.string());
  fs::create_directories(o.out, ec);
  if (ec) return fmt::format("cannot create --out {}: {}", o.out, ec.message());
  if (::access(o.out.c_str(), W_OK) != 0) return fmt::format("--out {} is not writable", o.out);
  return "";
}

/// Writes <out>/run.json: how this run was made, so that the report can mark a quick run.
bool write_run_record(const BenchOptions& o, const nlohmann::json& record) {
  std::ofstream f(fs::path(o.out) / "run.json");
  f << record.dump(2) << "\n";
  return static_cast<bool>(f);
}

/// How to turn the results in `out` into a report: `report` reads <in>/bench/.
std::string report_hint(const std::string& out) {
  fs::path folder = fs::path(out).lexically_normal();
  if (!folder.has_filename()) folder = folder.parent_path();  // a trailing slash
  if (folder.filename() != "bench")
    return "`topofuzz report` reads <in>/bench/: bench into a folder named bench to report on it";
  const fs::path in = folder.parent_path();
  if (in == "build/reports") return "turn them into a report with `topofuzz report`";
  return fmt::format("turn them into a report with `topofuzz report --in {} --out {}`",
                     shell_quote(in.empty() ? "." : in.string()),
                     shell_quote(in.empty() ? "." : in.string()));
}

int run_bench(const BenchOptions& o) {
  const fs::path bench = self_dir().parent_path() / "bench";
  const BenchPrograms programs{bench / "topofuzz_bench_faces", bench / "topofuzz_bench_import",
                               bench / "topofuzz_bench_native", self_dir() / "topofuzz"};
  if (const std::string problem = check_options(o, programs); !problem.empty()) {
    std::cerr << "bench: " << problem << "\n";
    return 2;
  }
  const bool with_import = o.full && fs::exists(programs.import);
  const bool with_native = fs::exists(programs.native);
  std::vector<std::string> outputs = {"faces.json", "fuzz.json"};
  if (with_import) outputs.insert(outputs.begin() + 1, "import.json");
  if (with_native) outputs.insert(outputs.begin() + 1, "native.json");
  const auto [host, os] = host_and_os();
  nlohmann::json record = {
      {"mode", o.full ? "full" : "quick"},
      {"date", utc_now()},
      {"command", command_line()},
      {"filter", o.filter.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.filter)},
      {"cwd", fs::current_path().string()},
      {"out", o.out},
      {"outputs", outputs},
      {"host", host},
      {"cpu", cpu_model()},
      {"os", os},
      {"status", "running"},
  };
  if (!write_run_record(o, record)) {
    std::cerr << "bench: cannot write " << (fs::path(o.out) / "run.json").string() << "\n";
    return 2;
  }

  const std::string out = shell_quote(o.out);
  const std::string filter = o.filter.empty() ? "" : " --benchmark_filter=" + shell_quote(o.filter);
  int rc = run_shell(
      fmt::format("{} {}{} --benchmark_out={}/faces.json --benchmark_out_format=json",
                  shell_quote(programs.faces.string()), o.full ? "" : "--quick", filter, out));
  if (rc == 0 && with_native)
    rc = run_shell(fmt::format(
        "{} {}{} --benchmark_out={}/native.json --benchmark_out_format=json",
        shell_quote(programs.native.string()), o.full ? "" : "--quick", filter, out));
  if (rc == 0 && with_import)
    rc = run_shell(fmt::format(
        "{} --benchmark_repetitions=3 --benchmark_out={}/import.json --benchmark_out_format=json",
        shell_quote(programs.import.string()), out));
  if (rc == 0)
    rc = run_shell(
        fmt::format("{} fuzz --seconds {} --stats {}/fuzz.json --out {}/fuzz-findings > /dev/null",
                    shell_quote(programs.cli.string()), o.full ? 30 : 5, out, out));

  record["status"] = rc == 0 ? "done" : "failed";
  record["finished"] = utc_now();
  write_run_record(o, record);
  if (rc == 0)
    std::cerr << "bench: " << record["mode"].get<std::string>() << " run, results in " << o.out
              << "/ (" << report_hint(o.out) << ")\n";
  return rc == 0 ? 0 : 1;
}

struct ReportOptions {
  std::string in = "build/reports", out = "build/reports";
};

int run_report(const ReportOptions& o) {
  std::error_code ec;
  if (!fs::is_directory(o.in, ec)) {
    std::cerr << "report: --in " << o.in << " does not exist or is not a directory"
              << " (`topofuzz bench` writes build/reports/bench/; the committed data is under"
              << " reports/: --in reports)\n";
    return 2;
  }
  if (fs::exists(o.out, ec) && !fs::is_directory(o.out, ec)) {
    std::cerr << "report: --out " << o.out << " exists and is not a directory\n";
    return 2;
  }
  const fs::path script = fs::path(TOPOFUZZ_SOURCE_DIR) / "reports" / "tools" / "make_report.py";
  if (!fs::exists(script)) {
    std::cerr << "report: " << script.string() << " is missing\n";
    return 2;
  }
  // Debian's interpreter, which has python3-matplotlib, before whatever python3 is on PATH
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  return run_shell(fmt::format("{} {} --in {} --out {}", python, shell_quote(script.string()),
                               shell_quote(o.in), shell_quote(o.out))) == 0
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
  cmd->add_option("-o,--out", o->out,
                  "folder for run.json, faces.json, import.json, fuzz.json (relative to the "
                  "current directory)")
      ->capture_default_str();
  cmd->add_option("--filter", o->filter, "a Google Benchmark filter regex");
  cmd->footer(
      "run.json records the mode (quick or full), the date, the command and the filter; the\n"
      "report marks a quick run and judges no goal on it.\n"
      "Exit status: 0 done, 1 a suite failed, 2 usage error.");
  cmd->callback([o, &exit_code] { exit_code = run_bench(*o); });

  auto r = std::make_shared<ReportOptions>();
  auto* rep = app.add_subcommand("report",
                                 "Turn the latest benchmark, mutant, findings and fuzzing JSON "
                                 "into index.html and summary.md");
  rep->add_option("--in", r->in, "folder with bench/, mutants.json and findings/")
      ->capture_default_str();
  rep->add_option("-o,--out", r->out, "folder for index.html, summary.md and plots/")
      ->capture_default_str();
  rep->footer(
      "The committed report is rewritten only by `--in reports --out reports` (make report).\n"
      "Exit status: 0 written, 2 usage or input error (--in missing, no input file in it).");
  rep->callback([r, &exit_code] { exit_code = run_report(*r); });
}

}  // namespace topofuzz::cli
