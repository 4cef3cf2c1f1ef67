// Subcommands of `topofuzz`. Each registers itself on the app and sets the exit code
// (contracts §3: 0 all checks held, 1 a check failed, 2 usage or input error).
#pragma once

#include <CLI/CLI.hpp>

namespace topofuzz::cli {

/// The whole command line: parses `argv` and runs the command; returns the exit status.
int run(int argc, char** argv);

void add_demo(CLI::App& app, int& exit_code);
void add_check(CLI::App& app, int& exit_code);
void add_replay(CLI::App& app, int& exit_code);
void add_convert(CLI::App& app, int& exit_code);
void add_fuzz(CLI::App& app, int& exit_code);
void add_mutants(CLI::App& app, int& exit_code);
void add_diff(CLI::App& app, int& exit_code);
void add_native(CLI::App& app, int& exit_code);
void add_builders(CLI::App& app, int& exit_code);
void add_exhaust(CLI::App& app, int& exit_code);
void add_bench(CLI::App& app, int& exit_code);

}  // namespace topofuzz::cli
