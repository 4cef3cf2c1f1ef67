// `topofuzz convert IN OUT`: between .ops, OFF, OBJ and PLY (STL is read, not written).
#include <fmt/core.h>

#include <iostream>

#include "commands.hpp"
#include "load.hpp"
#include "topofuzz/formats/output.hpp"

namespace topofuzz::cli {

namespace {

struct ConvertOptions {
  std::string in, out;
  bool repair = false;
  std::string format;  ///< --format: the input's format when its name has no extension
  bool force = false;
};

int run_convert(const ConvertOptions& o) {
  // the output is checked before any work: never an input, never a folder
  const std::string format = checked_output("convert", o.out, {o.in}, o.force);
  if (format.empty()) return 2;
  const Loaded l = load(o.in, o.repair, o.format);
  const std::string shown = printable(o.in, std::string::npos);
  print_diagnostics(l);
  if (l.input_error) return 2;
  if (!l.valid || !l.mesh) return 1;
  if (const int rc = write_mesh("convert", o.out, format, l.mesh->rotations(), l.extra,
                                l.holes ? &l.extra.hole_dart : nullptr))
    return rc;
  if (same_file(o.out, o.in))
    std::cerr << "convert: " << shown
              << " was rewritten in place (--force): its comments, texture coordinates, normals, "
                 "colours and "
                 "`?` lines are not kept\n";
  return 0;
}

}  // namespace

void add_convert(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ConvertOptions>();
  auto* cmd =
      app.add_subcommand("convert", "Convert between .ops, .off, .obj, .ply (and read .stl)");
  cmd->add_option("in", o->in, "input file")->required();
  cmd->add_option("out", o->out, "output file; its extension picks the format")->required();
  add_file_options(cmd, o->repair, o->format, o->force);
  cmd->footer(
      "Writing .ops gives CREATEVERTEX/INSERTEDGE statements that rebuild every rotation, and an H "
      "statement (.ops version 2) per hole face. Polygon output drops hole faces (they become "
      "boundary) and keeps point-spheres as unreferenced vertices; a self-loop or a second edge "
      "between two vertices cannot be written (exit 1). The output is written atomically (a "
      "temporary file renamed into place) and is never the input unless --force.\n"
      "Exit status: 0 written, 1 the input is invalid or not representable, 2 usage or input "
      "error.");
  cmd->callback([o, &exit_code] { exit_code = run_convert(*o); });
}

}  // namespace topofuzz::cli
