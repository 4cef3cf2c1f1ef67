// The runner of `topofuzz mutants --source` (source_mutants.hpp). Each job owns a scratch
// copy of the tree with its own build (Release at -O1, asserts and walk guards on). For each
// mutated file it builds the mutant (ninja rebuilds that object and relinks), compares the
// object code with the original's (identical: equivalent by construction), runs the test
// suite with --gtest_fail_fast, then a campaign if the tests miss it, and puts the file back
// after its last mutant. Results are appended to results.jsonl as they come, so a run that
// stops resumes where it was.
#include <fmt/core.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "source_mutants.hpp"
#include "topofuzz/formats/output.hpp"

namespace topofuzz::cli {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error(p.string() + ": cannot write");
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs a shell command; returns its exit status (124: the time limit, as timeout(1) says).
int shell(const std::string& command) {
  std::fflush(nullptr);
  const int status = std::system(command.c_str());
  if (status == -1) return 127;
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WEXITSTATUS(status);
}

std::uint64_t file_hash(const fs::path& p) {
  const std::string s = read_text(p);
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h ^ s.size();
}

/// At most `n` bytes of `s`, never cutting a UTF-8 sequence (compiler messages quote with ‘’).
std::string clip(const std::string& s, std::size_t n) {
  if (s.size() <= n) return s;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return s.substr(0, n);
}

/// The first line of `log` containing `what`, trimmed and clipped.
std::string first_line_with(const std::string& log, const std::string& what) {
  const std::size_t at = log.find(what);
  if (at == std::string::npos) return "";
  const std::size_t from = log.rfind('\n', at);
  const std::size_t begin = from == std::string::npos ? 0 : from + 1;
  std::string line = log.substr(begin, log.find('\n', at) - begin);
  const std::size_t slash = line.rfind('/', line.find(": ") == std::string::npos ? line.size() : line.find(": "));
  if (slash != std::string::npos && slash < line.find(": ")) line.erase(0, slash + 1);
  return clip(line, 200);
}

/// The tests ctest lists after "The following tests FAILED:" ("\t289 - cli_contract (Failed)").
std::string failed_ctests(const std::string& log) {
  std::string out;
  std::size_t from = log.find("The following tests FAILED:");
  if (from == std::string::npos) return out;
  std::istringstream lines(log.substr(from));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    const std::size_t dash = line.find(" - "), paren = line.rfind(" (");
    if (dash == std::string::npos || paren == std::string::npos || paren < dash) break;
    out += (out.empty() ? "" : ", ") + line.substr(dash + 3, paren - dash - 3);
  }
  return out;
}

/// Files of the tree worth copying: everything but build folders, .git and caches.
bool copied(const fs::path& rel) {
  for (const auto& part : rel) {
    const std::string s = part.string();
    if (s == ".git" || s == "build" || s.rfind("build-", 0) == 0 || s == "__pycache__") return false;
  }
  return true;
}

/// Makes `dst` a copy of `src`, writing only the files whose bytes differ (so that an
/// existing build stays incremental) and removing files `src` no longer has.
void sync_tree(const fs::path& src, const fs::path& dst) {
  std::set<fs::path> kept;
  for (auto it = fs::recursive_directory_iterator(src); it != fs::recursive_directory_iterator(); ++it) {
    const fs::path rel = fs::relative(it->path(), src);
    if (!copied(rel)) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    const fs::path to = dst / rel;
    if (it->is_directory()) {
      fs::create_directories(to);
      continue;
    }
    if (!it->is_regular_file()) continue;
    kept.insert(rel);
    if (fs::exists(to) && fs::file_size(to) == it->file_size() && read_text(to) == read_text(it->path()))
      continue;
    fs::copy_file(it->path(), to, fs::copy_options::overwrite_existing);
  }
  std::vector<fs::path> stale;
  for (auto it = fs::recursive_directory_iterator(dst); it != fs::recursive_directory_iterator(); ++it) {
    const fs::path rel = fs::relative(it->path(), dst);
    if (!copied(rel)) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && !kept.count(rel)) stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove(p);
}

struct Result {
  std::string status;  ///< killed, survived, stillborn, equivalent
  std::string by;      ///< what killed it: "test X", "hang in the tests", "campaign: oracle", or why set aside
  double seconds = 0;
};

nlohmann::json to_json(const SourceMutant& m, const Result& r) {
  return {{"id", m.id},         {"file", m.file},     {"line", m.line},       {"column", m.column},
          {"op", m.op},         {"before", m.before}, {"after", m.after},     {"status", r.status},
          {"by", r.by},         {"seconds", r.seconds}};
}

/// One scratch copy with its build.
class Scratch {
 public:
  Scratch(const SourceRunOptions& o, unsigned index, bool adapters)
      : o_(o), dir_(fs::absolute(fs::path(o.work) / ("copy-" + std::to_string(index)))),
        src_(dir_ / "src"), build_(dir_ / "build"), adapters_(adapters) {}

  /// Copies the tree, configures and builds it, and runs the unmutated suite once (which
  /// must pass). Returns an error message, or "".
  std::string prepare(unsigned ninja_jobs) {
    ninja_jobs_ = ninja_jobs;
    fs::create_directories(src_);
    sync_tree(fs::absolute(o_.root), src_);
    // -D_GLIBCXX_ASSERTIONS: an index one past the end aborts instead of reading on, so a
    // mutant that only reads out of bounds is seen without a sanitizer build
    const std::string configure = fmt::format(
        "cmake -S {} -B {} -G Ninja -DCMAKE_BUILD_TYPE=Release "
        "'-DCMAKE_CXX_FLAGS_RELEASE=-O1 -D_GLIBCXX_ASSERTIONS' -DCMAKE_EXPORT_COMPILE_COMMANDS=ON "
        "-DTOPOFUZZ_WERROR=ON -DTOPOFUZZ_BUILD_ADAPTERS={}",
        quote(src_.string()), quote(build_.string()), adapters_ ? "ON" : "OFF");
    const fs::path stamp = dir_ / "configure.cmd";
    if (!fs::exists(build_ / "build.ninja") || !fs::exists(stamp) || read_text(stamp) != configure) {
      if (shell(configure + " > " + quote((dir_ / "configure.log").string()) + " 2>&1") != 0)
        return "configuring the scratch copy failed: see " + (dir_ / "configure.log").string();
      write_text(stamp, configure);
    }
    if (build() != 0)
      return "the unmutated scratch copy does not build: see " + (dir_ / "build.log").string();
    shell(fmt::format("cd {} && ctest -R '^unpack_cgal_data$' > /dev/null 2>&1", quote(build_.string())));
    objects_ = read_objects();
    const auto t = Clock::now();
    const int tests = run_tests(0);
    baseline_seconds_ = since(t);
    if (tests != 0)
      return "the unmutated tree fails its tests in the scratch copy (exit " + std::to_string(tests) +
             "): see " + (dir_ / "tests.log").string();
    if (!o_.ctest_regex.empty()) {
      if (build_all() != 0)
        return "the unmutated scratch copy does not build all its targets: see " + (dir_ / "build.log").string();
      if (const int c = run_ctest(); c != 0)
        return "the unmutated tree fails its ctest checks in the scratch copy (exit " + std::to_string(c) +
               "): see " + (dir_ / "ctest.log").string();
    }
    return "";
  }

  double baseline_seconds() const { return baseline_seconds_; }

  /// Builds, tests and (if the tests miss it) fuzzes one mutant of `original` (the file's
  /// unmutated text); leaves the mutant in place (restore() puts the file back).
  Result run(const SourceMutant& m, const std::string& original, double test_timeout) {
    const auto t = Clock::now();
    Result r;
    std::string text = original;
    // the line's place in the file
    std::size_t at = 0;
    for (int l = 1; l < m.line; ++l) at = text.find('\n', at) + 1;
    if (text.compare(at, m.before.size(), m.before) != 0) {
      r.status = "stillborn";
      r.by = "the line is no longer in the file";
      return r;
    }
    text.replace(at, m.before.size(), m.after);
    write_text(src_ / m.file, text);
    if (build() != 0) {
      const std::string log = read_text(dir_ / "build.log");
      r.status = "stillborn";
      r.by = first_line_with(log, "error: ");
      if (r.by.empty()) r.by = "the build failed";
      r.seconds = since(t);
      return r;
    }
    // an object older than the mutated source was not rebuilt: the suite does not use it
    const auto written = fs::last_write_time(src_ / m.file);
    bool rebuilt = false, same = objects_.count(m.file) > 0;
    for (const auto& [object, hash] : objects_[m.file]) {
      rebuilt = rebuilt || fs::last_write_time(object) >= written;
      same = same && file_hash(object) == hash;
    }
    if (!rebuilt) {
      r.status = "stillborn";
      r.by = "not compiled into topofuzz_tests or topofuzz";
      r.seconds = since(t);
      return r;
    }
    if (same) {
      r.status = "equivalent";
      r.by = "identical object code";
      r.seconds = since(t);
      return r;
    }
    const int tests = run_tests(test_timeout);
    if (tests != 0) {
      r.status = "killed";
      const std::string log = read_text(dir_ / "tests.log");
      const std::string failed = first_line_with(log, "[  FAILED  ] ");
      if (tests == 124 || tests == 137)
        r.by = "hang in the tests (time limit " + fmt::format("{:.0f}", test_timeout) + " s)";
      else if (!failed.empty())
        r.by = "test " + failed.substr(failed.find("] ") + 2, failed.find_first_of(" (", failed.find("] ") + 2) -
                                                                  failed.find("] ") - 2);
      else if (tests > 128)
        r.by = "the tests crashed (signal " + std::to_string(tests - 128) + ")";
      else
        r.by = "the tests failed (exit " + std::to_string(tests) + ")";
      r.seconds = since(t);
      return r;
    }
    const int campaign = shell(fmt::format(
        "cd {} && timeout -k 5 {:.0f} ./cli/topofuzz fuzz -t {} --seed 1 --out {} > {} 2>&1",
        quote(build_.string()), o_.campaign_seconds + 60, o_.campaign_seconds,
        quote((dir_ / "fuzz-findings").string()), quote((dir_ / "fuzz.log").string())));
    if (campaign != 0) {
      r.status = "killed";
      const std::string log = read_text(dir_ / "fuzz.log");
      std::string oracle = first_line_with(log, "oracle");
      r.by = campaign == 124 ? "hang in the campaign"
                             : "campaign (exit " + std::to_string(campaign) + ")" +
                                   (oracle.empty() ? "" : ": " + clip(oracle, 120));
    } else if (!o_.ctest_regex.empty() && build_all() != 0) {
      r.status = "stillborn";
      r.by = "a target outside the suite does not build: " + first_line_with(read_text(dir_ / "build.log"), "error: ");
    } else if (const int c = o_.ctest_regex.empty() ? 0 : run_ctest(); c != 0) {
      r.status = "killed";
      const std::string failed = failed_ctests(read_text(dir_ / "ctest.log"));
      r.by = "ctest " + (failed.empty() ? "(exit " + std::to_string(c) + ")" : failed);
    } else {
      r.status = "survived";
    }
    r.seconds = since(t);
    return r;
  }

  void restore(const std::string& file, const std::string& original) { write_text(src_ / file, original); }
  std::string original(const std::string& file) const { return read_text(src_ / file); }

 private:
  int build() {
    return shell(fmt::format("timeout -k 5 1800 cmake --build {} --target topofuzz_tests topofuzz -- -j{} > {} 2>&1",
                             quote(build_.string()), ninja_jobs_, quote((dir_ / "build.log").string())));
  }

  int build_all() {
    return shell(fmt::format("timeout -k 5 1800 cmake --build {} -- -j{} > {} 2>&1", quote(build_.string()),
                             ninja_jobs_, quote((dir_ / "build.log").string())));
  }

  int run_ctest() {
    return shell(fmt::format("cd {} && ctest -R {} --timeout 600 > {} 2>&1", quote(build_.string()),
                             quote(o_.ctest_regex), quote((dir_ / "ctest.log").string())));
  }

  int run_tests(double timeout) {
    const std::string limit = timeout > 0 ? fmt::format("timeout -k 5 {:.0f} ", timeout) : "";
    return shell(fmt::format(
        "cd {} && TOPOFUZZ_CGAL_MESHES={} {}./tests/topofuzz_tests --gtest_fail_fast --gtest_brief=1 "
        "--gtest_filter={} > {} 2>&1",
        quote(build_.string()), quote((build_ / "tests/cgal-data/data/meshes").string()), limit,
        quote(o_.tests_filter), quote((dir_ / "tests.log").string())));
  }

  /// The objects each source file compiles to, with the hash of their unmutated bytes.
  std::map<std::string, std::vector<std::pair<fs::path, std::uint64_t>>> read_objects() {
    std::map<std::string, std::vector<std::pair<fs::path, std::uint64_t>>> out;
    const nlohmann::json db = nlohmann::json::parse(read_text(build_ / "compile_commands.json"));
    for (const auto& e : db) {
      const fs::path file = e.at("file").get<std::string>();
      const std::string rel = fs::relative(file, src_).generic_string();
      // the object: "output" where CMake writes it, else the command's -o argument
      std::string output = e.value("output", "");
      if (output.empty()) {
        const std::string command = e.value("command", "");
        const std::size_t o = command.find(" -o ");
        if (o == std::string::npos) continue;
        output = command.substr(o + 4, command.find(' ', o + 4) - o - 4);
      }
      const fs::path object = fs::path(e.at("directory").get<std::string>()) / output;
      if (fs::exists(object)) out[rel].emplace_back(object, file_hash(object));
    }
    return out;
  }

  const SourceRunOptions& o_;
  fs::path dir_, src_, build_;
  bool adapters_;
  unsigned ninja_jobs_ = 1;
  double baseline_seconds_ = 0;
  std::map<std::string, std::vector<std::pair<fs::path, std::uint64_t>>> objects_;
};

std::string diff_of(const SourceMutant& m) {
  return fmt::format("```diff\n--- {}:{}\n-{}\n+{}\n```\n", m.file, m.line, m.before, m.after);
}

/// The report: counts, the score, every survivor with its diff, every set-aside mutant
/// with its reason, and a table of all.
std::string report_md(const SourceRunOptions& o, const std::vector<SourceMutant>& ms,
                      const std::map<std::string, Result>& results, std::size_t generated) {
  std::map<std::string, int> count;
  std::map<std::string, std::map<std::string, int>> by_folder;
  for (const SourceMutant& m : ms) {
    const auto it = results.find(m.id);
    const std::string s = it == results.end() ? "not run" : it->second.status;
    ++count[s];
    ++by_folder[m.file.substr(0, m.file.find('/'))][s];
  }
  const int killed = count["killed"], survived = count["survived"];
  const double score = killed + survived > 0 ? double(killed) / (killed + survived) : 0;
  std::ostringstream md;
  md << "# Source-level mutation testing\n\n"
     << fmt::format(
            "Mutants generated from the real code of {} ({} in all{}), {} run ({}), each built in a "
            "scratch copy (Release at -O1, asserts and _GLIBCXX_ASSERTIONS on) and run against `topofuzz_tests "
            "--gtest_fail_fast` (filter `{}`) and, when the tests miss it, a {} s campaign "
            "(`topofuzz fuzz --seed 1`), then the ctest checks outside it (`{}`).\n\n",
            fmt::join(o.folders, ", "), generated, o.headers ? ", headers included" : ", .cpp files",
            ms.size(), o.sample ? fmt::format("a sample chosen by seed {}", o.seed) : "all of them",
            o.tests_filter, o.campaign_seconds, o.ctest_regex.empty() ? "none" : o.ctest_regex)
     << fmt::format("**Score: {} killed of {} ({:.1f}%)**, after setting aside {} that do not compile, "
                    "{} with identical object code and {} argued equivalent below.{}\n\n",
                    killed, killed + survived, 100 * score, count["stillborn"], count["equivalent"],
                    count["argued"], count["not run"] ? fmt::format(" {} not run yet.", count["not run"]) : "")
     << "| folder | killed | survived | equivalent (same object) | argued equivalent | did not compile |\n"
        "|---|---|---|---|---|---|\n";
  for (auto& [folder, c] : by_folder)
    md << fmt::format("| {} | {} | {} | {} | {} | {} |\n", folder, c["killed"], c["survived"], c["equivalent"],
                      c["argued"], c["stillborn"]);
  md << "\n## Survivors\n\n";
  bool any = false;
  for (const SourceMutant& m : ms) {
    const auto it = results.find(m.id);
    if (it == results.end() || it->second.status != "survived") continue;
    any = true;
    md << fmt::format("### `{}` {}:{} ({})\n\n", m.id, m.file, m.line, m.op) << diff_of(m) << "\n";
  }
  if (!any) md << "None.\n\n";
  md << "## Argued equivalent (set aside)\n\n";
  any = false;
  for (const SourceMutant& m : ms) {
    const auto it = results.find(m.id);
    if (it == results.end() || it->second.status != "argued") continue;
    any = true;
    md << fmt::format("### `{}` {}:{} ({})\n\n", m.id, m.file, m.line, m.op) << diff_of(m)
       << "\n" << it->second.by << "\n\n";
  }
  if (!any) md << "None.\n\n";
  md << "## Every mutant\n\n| id | place | operator | status | by | seconds |\n|---|---|---|---|---|---|\n";
  for (const SourceMutant& m : ms) {
    const auto it = results.find(m.id);
    const Result r = it == results.end() ? Result{"not run", "", 0} : it->second;
    std::string by = r.by;
    for (char& c : by)
      if (c == '|' || c == '\n') c = ' ';
    md << fmt::format("| `{}` | {}:{} | {} | {} | {} | {:.1f} |\n", m.id, m.file, m.line, m.op, r.status, by,
                      r.seconds);
  }
  md << "\nRegenerate: `make mutants-source` (resumable; `--jobs 2` on a machine with cores to spare).\n";
  return md.str();
}

}  // namespace

int run_source_mutants(const SourceRunOptions& o) {
  const fs::path root = fs::absolute(o.root);
  if (!fs::exists(root / "CMakeLists.txt") || !fs::is_directory(root / "kernel")) {
    std::cerr << "mutants --source: " << root.string() << " is not a topofuzz tree (no CMakeLists.txt and kernel/)\n";
    return 2;
  }
  std::vector<SourceMutant> all;
  try {
    all = generate_source_mutants(root, o.folders, o.headers);
  } catch (const std::exception& e) {
    std::cerr << "mutants --source: " << e.what() << "\n";
    return 2;
  }
  std::vector<SourceMutant> ms = sample_mutants(all, o.sample, o.seed);
  if (!o.only.empty()) {
    std::vector<SourceMutant> chosen;
    for (const SourceMutant& m : all)
      if (std::find(o.only.begin(), o.only.end(), m.id) != o.only.end()) chosen.push_back(m);
    for (const std::string& id : o.only)
      if (std::none_of(chosen.begin(), chosen.end(), [&](const SourceMutant& m) { return m.id == id; })) {
        std::cerr << "mutants --source: no mutant " << id << " in " << fmt::format("{}", fmt::join(o.folders, ", "))
                  << " (see --list)\n";
        return 2;
      }
    ms = chosen;
  }
  if (o.list) {
    for (const SourceMutant& m : ms)
      fmt::print("{} {}:{}:{} {}\n  - {}\n  + {}\n", m.id, m.file, m.line, m.column, m.op, m.before, m.after);
    fmt::print("{} mutants ({} generated)\n", ms.size(), all.size());
    return 0;
  }
  // the mutants argued equivalent: id -> reason
  std::map<std::string, std::string> argued;
  if (!o.equivalent.empty()) {
    try {
      const nlohmann::json j = nlohmann::json::parse(read_text(o.equivalent));
      for (const auto& [id, why] : j.items()) argued[id] = why.get<std::string>();
    } catch (const std::exception& e) {
      std::cerr << "mutants --source: " << o.equivalent << ": " << e.what() << "\n";
      return 2;
    }
  }
  const fs::path out_dir = fs::path(o.out) / "source-mutants";
  const fs::path journal = out_dir / "results.jsonl";
  try {
    prepare_output_dir(out_dir.string());
  } catch (const OutputError& e) {
    std::cerr << "mutants --source: " << e.what() << "\n";
    return 2;
  }
  std::map<std::string, Result> results;
  if (o.fresh) fs::remove(journal);
  {
    std::ifstream in(journal);
    for (std::string line; std::getline(in, line);) {
      try {
        const nlohmann::json j = nlohmann::json::parse(line);
        Result r{j.at("status"), j.value("by", ""), j.value("seconds", 0.0)};
        if (o.rerun_survivors && r.status == "survived")
          results.erase(j.at("id").get<std::string>());  // a later line may settle it again
        else
          results[j.at("id")] = r;
      } catch (const std::exception&) {
        // a line cut short by a run that was stopped: that mutant runs again
      }
    }
  }
  std::vector<const SourceMutant*> todo;
  for (const SourceMutant& m : ms)
    if (!o.report_only && !results.count(m.id) && !argued.count(m.id)) todo.push_back(&m);
  fmt::print("mutants --source: {} mutants of {} generated; {} already done, {} to run, {} job(s)\n", ms.size(),
             all.size(), ms.size() - todo.size(), todo.size(), o.jobs);
  // the files, each run by one job, in order
  std::map<std::string, std::vector<const SourceMutant*>> by_file;
  for (const SourceMutant* m : todo) by_file[m->file].push_back(m);
  std::vector<std::string> files;
  for (const auto& [f, list] : by_file) files.push_back(f);
  const bool adapters = std::find(o.folders.begin(), o.folders.end(), "diff") != o.folders.end();
  std::mutex lock;
  std::atomic<std::size_t> next_file{0}, done{0};
  std::atomic<bool> failed{false};
  std::string setup_error;
  std::ofstream journal_out(journal, std::ios::app);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned ninja_jobs = std::max(1u, cores / std::max(1u, o.jobs));
  auto job = [&](unsigned index) {
    if (files.empty()) return;
    Scratch scratch(o, index, adapters);
    std::string error;
    try {
      error = scratch.prepare(ninja_jobs);
    } catch (const std::exception& e) {
      error = std::string("preparing the scratch copy: ") + e.what();
    }
    if (!error.empty()) {
      std::lock_guard<std::mutex> g(lock);
      setup_error = error;
      failed = true;
      return;
    }
    const double limit = o.test_timeout > 0 ? o.test_timeout : std::max(60.0, 4 * scratch.baseline_seconds());
    {
      std::lock_guard<std::mutex> g(lock);
      fmt::print("job {}: the unmutated suite takes {:.1f} s; a mutant's limit is {:.0f} s\n", index,
                 scratch.baseline_seconds(), limit);
    }
    for (std::size_t f; !failed && (f = next_file++) < files.size();) {
      // the unmutated text as the copy has it (the tree itself may change meanwhile)
      const std::string original = scratch.original(files[f]);
      for (const SourceMutant* m : by_file[files[f]]) {
        Result r;
        try {
          r = scratch.run(*m, original, limit);
        } catch (const std::exception& e) {
          r = {"stillborn", std::string("could not be run: ") + e.what(), 0};
        }
        std::lock_guard<std::mutex> g(lock);
        results[m->id] = r;
        journal_out << to_json(*m, r).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n"
                    << std::flush;
        fmt::print("[{}/{}] {} {}:{} {:<10} {}{} ({:.1f} s)\n", ++done, todo.size(), m->id, m->file, m->line,
                   m->op, r.status == "survived" ? "SURVIVED" : r.status, r.by.empty() ? "" : ": " + r.by,
                   r.seconds);
        std::fflush(stdout);
      }
      scratch.restore(files[f], original);
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 0; j < std::max(1u, o.jobs); ++j) threads.emplace_back(job, j);
  for (std::thread& t : threads) t.join();
  if (failed) {
    std::cerr << "mutants --source: " << setup_error << "\n";
    return 2;
  }
  for (const auto& [id, why] : argued)
    if (!results.count(id) || results[id].status == "survived") results[id] = {"argued", why, 0};
  int killed = 0, survived = 0;
  nlohmann::json all_json = nlohmann::json::array();
  for (const SourceMutant& m : ms) {
    const auto it = results.find(m.id);
    if (it == results.end()) continue;
    killed += it->second.status == "killed";
    survived += it->second.status == "survived";
    all_json.push_back(to_json(m, it->second));
  }
  const double score = killed + survived > 0 ? double(killed) / (killed + survived) : 1;
  try {
    write_file_atomically((out_dir / "source-mutants.json").string(), all_json.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    write_file_atomically((out_dir / "source-mutants.md").string(), report_md(o, ms, results, all.size()));
  } catch (const OutputError& e) {
    std::cerr << "mutants --source: " << e.what() << "\n";
    return 2;
  }
  fmt::print("\n{} of {} killed ({:.1f}%), {} survived; wrote {}/source-mutants.md and source-mutants.json\n",
             killed, killed + survived, 100 * score, survived, out_dir.string());
  return score + 1e-12 >= o.min_score ? 0 : 1;
}

}  // namespace topofuzz::cli
