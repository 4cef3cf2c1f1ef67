// Subcommands of `topofuzz`. Each registers itself on the app and sets the exit code
// (contracts §3: 0 all checks held, 1 a check failed, 2 usage or input error).
#pragma once

#include <CLI/CLI.hpp>

namespace topofuzz::cli {

/// The options of a command that reads one mesh and writes one (convert, remesh): --repair,
/// --format and --force.
inline void add_file_options(CLI::App* cmd, bool& repair, std::string& format, bool& force) {
  cmd->add_flag("--repair", repair,
                "read a polygon input the strict reading rejects with the chapter-9 manifold reader "
                "(a valid one is kept as it is; stderr says what was changed)");
  cmd->add_option("--format", format, "read the input as this format (for a name without an extension)")
      ->check(CLI::IsMember({"ops", "off", "obj", "ply", "stl"}));
  cmd->add_flag("--force", force, "allow the output to be the input file (rewritten atomically)");
}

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
void add_remesh(CLI::App& app, int& exit_code);
void add_remesh_diff(CLI::App& app, int& exit_code);

}  // namespace topofuzz::cli
