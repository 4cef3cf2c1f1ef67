#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"topofuzz: verification and fuzzing test bed for topological mesh operators"};
  app.set_version_flag("--version", "topofuzz 0.1.0");
  app.require_subcommand(1);
  int exit_code = 0;
  topofuzz::cli::add_check(app, exit_code);
  topofuzz::cli::add_replay(app, exit_code);
  topofuzz::cli::add_convert(app, exit_code);
  topofuzz::cli::add_fuzz(app, exit_code);
  topofuzz::cli::add_mutants(app, exit_code);
  topofuzz::cli::add_diff(app, exit_code);
  topofuzz::cli::add_bench(app, exit_code);
  topofuzz::cli::add_demo(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // usage errors exit 2
  }
  return exit_code;
}
