// `topofuzz replay FILE.ops`: every statement under each of the four face policies (implicit,
// linear, balanced, and hybrid with its tree threshold at 4 darts, as the campaign runs it)
// with every oracle after it; names the first failing statement, policy and oracle.
#include <fmt/core.h>

#include <algorithm>
#include <iostream>

#include "commands.hpp"
#include "load.hpp"
#include "topofuzz/formats/holes.hpp"

namespace topofuzz::cli {

namespace {

struct ReplayOptions {
  std::string file;
  bool quiet = false;
  bool expand = false;
};

/// The program with every composite statement replaced by its expansion, each preceded by
/// the composite as a comment: a version 1 file unless hole statements remain.
int print_expansion(const OpsProgram& program, const std::string& file) {
  ImplicitMesh scratch;
  HoleFlags holes;
  OpsProgram out;
  out.version = 1;
  std::string text;
  auto flush = [&] {
    std::string body = write_ops(out);
    text += body.substr(body.find('\n') + 1);  // the header is written once, below
    out.statements.clear();
  };
  bool v2 = false;
  for (const OpsStatement& st : program.statements) {
    try {
      if (st.is_composite) {
        const Expansion x = expand(scratch.rotations(), st.composite, holes);
        flush();
        text += "# " + to_string(st.composite) + "\n";
        std::size_t mark = 0;
        for (std::size_t i = 0; i <= x.ops.size(); ++i) {
          for (; mark < x.marks.size() && x.marks[mark].at == i; ++mark) {
            // a hole mark of the program: an H or U statement (version 2)
            holes.set_face(scratch.rotations(), x.marks[mark].dart, x.marks[mark].hole);
            OpsStatement m;
            m.hole = x.marks[mark].hole ? HoleStatement::mark : HoleStatement::unmark;
            m.hole_dart = x.marks[mark].dart;
            m.line = st.line;
            out.statements.push_back(m);
            v2 = true;
          }
          if (i == x.ops.size()) break;
          holes.apply(scratch, x.ops[i]);
          OpsStatement m;
          m.op = x.ops[i];
          m.line = st.line;
          out.statements.push_back(m);
        }
        flush();
        continue;
      }
      if (st.is_compact) {
        holes.rename(scratch.compact());
        v2 = true;
      }
      if (st.is_op()) holes.apply(scratch, st.op);
      if (st.hole != HoleStatement::none && scratch.rotations().has_edge(st.hole_dart.edge()))
        holes.set_face(scratch.rotations(), st.hole_dart, st.hole == HoleStatement::mark);
    } catch (const TopologyError& e) {
      std::cerr << FormatError::render(file, st.line,
                                       (st.is_composite ? to_string(st.composite) : to_string(st.op)) +
                                           ": " + e.what())
                << "\n";
      return 2;
    }
    v2 = v2 || st.hole != HoleStatement::none || st.expect.holes.has_value();
    out.statements.push_back(st);
  }
  flush();
  std::cout << (v2 ? "topofuzz-ops 2\n" : "topofuzz-ops 1\n") << text;
  return 0;
}

template <class P>
int replay_with(const OpsProgram& program, const std::string& file, std::size_t& expectations) {
  CheckedMesh<P> checked;
  HoleFlags holes;
  expectations = 0;
  for (const OpsStatement& st : program.statements) {
    if (st.hole != HoleStatement::none) {
      if (!checked.mesh().rotations().has_edge(st.hole_dart.edge())) {
        std::cerr << FormatError::render(file, st.line, fmt::format("{} {}: edge {} does not exist",
                                                                    st.hole == HoleStatement::mark ? "H" : "U",
                                                                    to_string(Corner::after(st.hole_dart)),
                                                                    st.hole_dart.edge().value))
                  << "\n";
        return 2;
      }
      holes.set_face(checked.mesh().rotations(), st.hole_dart, st.hole == HoleStatement::mark);
      continue;
    }
    if (st.is_expectation) {
      const std::string diff = expectation_mismatch(st.expect, expectation_of(checked.mesh().rotations(), holes));
      if (!diff.empty()) {
        std::cerr << FormatError::render(file, st.line, "expectation failed under the " + std::string(P::name) +
                                                            " policy: expected " + diff) << "\n";
        return 1;
      }
      ++expectations;
      continue;
    }
    const std::string what = st.is_composite ? to_string(st.composite)
                             : st.is_compact ? std::string("compact")
                                             : to_string(st.op);
    try {
      if (st.is_composite)
        apply_composite(checked, st.composite, holes);
      else if (st.is_compact)
        holes.rename(checked.compact());
      else
        holes.apply(checked, st.op);
    } catch (const TopologyError& e) {
      std::cerr << FormatError::render(file, st.line, what + ": " + e.what()) << "\n";
      return 2;
    } catch (const OracleFailure& e) {
      std::cerr << FormatError::render(file, st.line, what + ": oracle " +
                                                          e.violation().oracle + " (" + std::string(P::name) +
                                                          " policy): " + e.violation().rule + ": " +
                                                          e.violation().message) << "\n";
      return 1;
    }
  }
  return 0;
}

int run_replay(const ReplayOptions& o) {
  OpsProgram program;
  try {
    program = read_ops_file(o.file);
  } catch (const FormatError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  if (o.expand) return print_expansion(program, o.file);
  std::size_t expectations = 0;
  if (int rc = replay_with<ImplicitFaces>(program, o.file, expectations)) return rc;
  if (int rc = replay_with<LinearFaces>(program, o.file, expectations)) return rc;
  if (int rc = replay_with<BalancedFaces>(program, o.file, expectations)) return rc;
  if (int rc = replay_with<HybridFaces4>(program, o.file, expectations)) return rc;
  LinearMesh mesh;
  const Script script = program.script();
  apply_script(mesh, script);
  const Counts c = topofuzz::counts_of(mesh.rotations());
  const auto composites = std::count_if(program.statements.begin(), program.statements.end(),
                                        [](const OpsStatement& st) { return st.is_composite; });
  if (!o.quiet)
    fmt::print("{}: {} operators{} under 4 policies, every oracle held after each; {} expectations "
               "held; final {}\n",
               o.file, script.size(),
               composites ? fmt::format(" ({} composite statements, each with its postcondition)",
                                        composites)
                          : std::string(),
               expectations, to_string(c));
  return 0;
}

}  // namespace

void add_replay(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ReplayOptions>();
  auto* cmd = app.add_subcommand(
      "replay", "Run an .ops sequence under all four face policies with every oracle after every statement");
  cmd->add_option("file", o->file, ".ops file")->required();
  cmd->add_flag("-q,--quiet", o->quiet, "print nothing on success");
  cmd->add_flag("--expand", o->expand,
                "print the program with every composite statement replaced by its minimal "
                "operators (run nothing else)");
  cmd->footer("Exit status: 0 all held, 1 an oracle or expectation failed, 2 a malformed or invalid statement.");
  cmd->callback([o, &exit_code] { exit_code = run_replay(*o); });
}

}  // namespace topofuzz::cli
