// The command line itself as a fuzz target: libFuzzer draws an argument vector and up to four
// input files, and topofuzz::cli::run runs them in-process inside a fresh temporary folder
// (the working directory while it runs, so every default output lands there and is removed).
// Any exit status is fine; a crash, an uncaught exception, a sanitizer report, a leak or a
// hang is a finding.
//
// Input: the first line is the argument vector, words separated by spaces (`@0` … `@3` name
// the files); then each file as a line `--- NAME` (NAME ends in .ops, .off, .obj, .ply or
// .stl) followed by its bytes up to the next `--- ` line. Example:
//   check --json @0 @1
//   --- a.off
//   OFF
//   3 1 0
//   ...
// Commands that start processes or run for long (bench, report, mutants, diff) are not
// drawn, and numbers above 5000 are refused, so every run is short.
#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"

namespace {

namespace fs = std::filesystem;

struct Case {
  std::vector<std::string> args;
  std::vector<std::pair<std::string, std::string>> files;  ///< name, bytes
};

bool safe_name(std::string_view name) {
  if (name.empty() || name.size() > 40 || name.front() == '.') return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
      return false;
  return true;
}

Case parse(std::string_view input) {
  Case c;
  const std::size_t eol = input.find('\n');
  std::string_view argline = input.substr(0, eol);
  std::size_t i = 0;
  while (i < argline.size()) {
    while (i < argline.size() && argline[i] == ' ') ++i;
    const std::size_t start = i;
    while (i < argline.size() && argline[i] != ' ') ++i;
    if (i > start) c.args.emplace_back(argline.substr(start, i - start));
  }
  if (eol == std::string_view::npos) return c;
  std::string_view rest = input.substr(eol + 1);
  while (rest.substr(0, 4) == "--- " && c.files.size() < 4) {
    const std::size_t name_end = rest.find('\n');
    std::string name(
        rest.substr(4, name_end == std::string_view::npos ? std::string_view::npos : name_end - 4));
    rest = name_end == std::string_view::npos ? std::string_view() : rest.substr(name_end + 1);
    std::size_t next = rest.find("\n--- ");
    std::string_view bytes =
        rest.substr(0, next == std::string_view::npos ? rest.size() : next + 1);
    rest = next == std::string_view::npos ? std::string_view() : rest.substr(next + 1);
    if (!safe_name(name)) name = "file" + std::to_string(c.files.size()) + ".off";
    c.files.emplace_back(name, std::string(bytes));
  }
  return c;
}

/// Commands that are quick and stay in-process.
bool allowed(const Case& c) {
  if (c.args.empty() || c.args.size() > 24) return false;
  const std::string& command = c.args[0];
  if (command != "check" && command != "convert" && command != "replay" && command != "fuzz" &&
      command != "demo" && command[0] != '-')
    return false;
  for (const std::string& a : c.args) {
    if (a.size() > 200) return false;
    // every path stays inside the run's temporary folder
    if (a.find('/') != std::string::npos || a.find("..") != std::string::npos) return false;
    // numbers stay small: budgets, lengths and limits cannot make a run long
    char* end = nullptr;
    const double v = std::strtod(a.c_str(), &end);
    if (end != a.c_str() && std::abs(v) > 5000) return false;
    if (a.find("--seconds") == 0 || a == "-t" || a == "--keep-going") return false;
  }
  if (command == "fuzz" || command == "demo") {
    bool budget = false;
    for (const std::string& a : c.args) budget = budget || a == "-n" || a.find("--operators") == 0;
    if (!budget) return false;  // the default budgets are seconds long
  }
  return true;
}

struct Quiet {
  Quiet() {
    // the commands print a lot; libFuzzer and the sanitizers write to fd 2 directly
    if (std::freopen("/dev/null", "w", stdout) == nullptr) std::abort();
    std::cerr.rdbuf(sink.rdbuf());
  }
  std::ofstream sink{"/dev/null"};
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Quiet quiet;
  static const fs::path home = fs::current_path();
  if (size > 1 << 16) return 0;
  Case c = parse(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!allowed(c)) return 0;
  char folder[] = "/tmp/topofuzz-cli-fuzz-XXXXXX";
  if (::mkdtemp(folder) == nullptr) std::abort();
  fs::current_path(folder);
  for (const auto& [name, bytes] : c.files) std::ofstream(name, std::ios::binary) << bytes;
  std::vector<std::string> words{"topofuzz"};
  for (const std::string& a : c.args) {
    if (a.size() == 2 && a[0] == '@' && a[1] >= '0' && a[1] <= '3') {
      const std::size_t k = static_cast<std::size_t>(a[1] - '0');
      words.push_back(k < c.files.size() ? c.files[k].first : "missing.off");
    } else {
      words.push_back(a);
    }
  }
  // the campaign's forked worker would fork libFuzzer's process: run it in-process here
  if (c.args[0] == "fuzz") words.push_back("--in-process");
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const int status = topofuzz::cli::run(static_cast<int>(words.size()), argv.data());
  std::fflush(stdout);
  if (status < 0 || status > 2) {
    std::fprintf(stderr, "cli_fuzzer: exit status %d is none of 0, 1, 2\n", status);
    std::abort();
  }
  fs::current_path(home);
  std::error_code ec;
  fs::remove_all(folder, ec);
  return 0;
}
