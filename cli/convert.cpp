// `topofuzz convert IN OUT`: between .ops, OFF, OBJ and PLY (STL is read, not written).
#include <fmt/core.h>

#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "load.hpp"

namespace topofuzz::cli {

namespace {

struct ConvertOptions {
  std::string in, out;
  bool repair = false;
};

int run_convert(const ConvertOptions& o) {
  const Loaded l = load(o.in, o.repair);
  for (const auto& p : l.problems)
    std::cerr << FormatError::render(o.in, p.line, p.kind + ": " + p.message) << "\n";
  if (l.input_error) return 2;
  if (!l.valid || !l.mesh) return 1;
  const std::string format = format_of_path(o.out);
  std::string text;
  try {
    const RotationSystem& rs = l.mesh->rotations();
    if (format == "ops")
      text = write_rebuild_ops(rs);
    else if (format == "off")
      text = write_off(rs, l.extra);
    else if (format == "obj")
      text = write_obj(rs, l.extra);
    else if (format == "ply")
      text = write_ply(rs, l.extra);
    else {
      std::cerr << o.out << ": cannot write this format (write .ops, .off, .obj or .ply)\n";
      return 2;
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << o.out << ": " << e.what() << "\n";
    return 1;
  }
  std::ofstream out(o.out, std::ios::binary);
  out << text;
  if (!out) {
    std::cerr << o.out << ": cannot write the file\n";
    return 2;
  }
  return 0;
}

}  // namespace

void add_convert(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ConvertOptions>();
  auto* cmd = app.add_subcommand("convert", "Convert between .ops, .off, .obj, .ply (and read .stl)");
  cmd->add_option("in", o->in, "input file")->required();
  cmd->add_option("out", o->out, "output file; its extension picks the format")->required();
  cmd->add_flag("--repair", o->repair, "read polygon input with the chapter-9 manifold reader");
  cmd->footer(
      "Writing .ops gives CREATEVERTEX/INSERTEDGE statements that rebuild every rotation. Polygon "
      "output drops hole faces (they become boundary) and keeps point-spheres as unreferenced "
      "vertices; a self-loop or a second edge between two vertices cannot be written (exit 1).\n"
      "Exit status: 0 written, 1 the input is invalid or not representable, 2 usage or input error.");
  cmd->callback([o, &exit_code] { exit_code = run_convert(*o); });
}

}  // namespace topofuzz::cli
