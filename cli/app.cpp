// The `topofuzz` command line as a function, so main() and the command-line fuzz target
// (fuzz/targets/cli_fuzzer.cpp) run the same code.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <string_view>

#include "commands.hpp"
#include "topofuzz/formats/format_error.hpp"
#include "topofuzz/formats/text.hpp"

namespace topofuzz::cli {

namespace {

/// Levenshtein distance, for "did you mean".
std::size_t distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// An unknown first word: names it, suggests the nearest command and lists them all.
int unknown_command(const CLI::App& app, const std::string& word) {
  std::string best, names;
  std::size_t best_distance = 3;  // suggest only close spellings
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    const std::string& name = sub->get_name();
    names += (names.empty() ? "" : ", ") + name;
    if (const std::size_t d = distance(word, name); d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  std::cerr << "topofuzz: unknown command '" << printable(word, 40) << "'"
            << (best.empty() ? "" : " (did you mean '" + best + "'?)") << "; the commands are "
            << names << " (topofuzz --help)\n";
  return 2;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"topofuzz: verification and fuzzing test bed for topological mesh operators"};
  app.set_version_flag("--version", "topofuzz 0.1.0");
  app.require_subcommand(1);
  int exit_code = 0;
  add_check(app, exit_code);
  add_replay(app, exit_code);
  add_convert(app, exit_code);
  add_fuzz(app, exit_code);
  add_mutants(app, exit_code);
  add_diff(app, exit_code);
  add_native(app, exit_code);
  add_builders(app, exit_code);
  add_exhaust(app, exit_code);
  add_bench(app, exit_code);
  add_remesh(app, exit_code);
  add_remesh_diff(app, exit_code);
  add_demo(app, exit_code);
  app.footer(
      "Exit status of every command: 0 every check held, 1 a check failed (an invalid mesh, an "
      "oracle violation, an expectation mismatch, a new finding), 2 a usage or input error.");
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    const auto subs = app.get_subcommands([](const CLI::App*) { return true; });
    if (std::none_of(subs.begin(), subs.end(),
                     [&](const CLI::App* s) { return s->get_name() == word; }))
      return unknown_command(app, word);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // usage errors exit 2
  }
  return exit_code;
}

}  // namespace topofuzz::cli
