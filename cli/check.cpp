// `topofuzz check FILE…`: the strict verdict on every file, readable or as JSON Lines
// (contracts §4).
#include <fmt/core.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "load.hpp"

namespace topofuzz::cli {

namespace {

struct CheckOptions {
  std::vector<std::string> files;
  bool json = false;
  bool repair = false;
};

nlohmann::json to_json(const Loaded& l) {
  nlohmann::json j;
  j["file"] = l.file;
  j["valid"] = l.valid;
  if (l.mesh) {
    const MeshCounts c = counts_of(l);
    j["vertices"] = c.vertices;
    j["edges"] = c.edges;
    j["faces"] = c.faces;
    j["holes"] = c.holes;
    j["point_spheres"] = c.point_spheres;
    j["components"] = c.components;
    j["euler_characteristic"] = c.chi;
    j["genus"] = c.genus;
  }
  j["problems"] = nlohmann::json::array();
  for (const auto& p : l.problems)
    j["problems"].push_back({{"kind", p.kind}, {"line", p.line}, {"message", p.message}});
  return j;
}

int run_check(const CheckOptions& o) {
  int worst = 0;
  for (const auto& file : o.files) {
    const Loaded l = load(file, o.repair);
    for (const auto& p : l.problems)
      std::cerr << FormatError::render(file, p.line, p.kind + ": " + p.message) << "\n";
    if (o.json) {
      std::cout << to_json(l).dump() << "\n";
    } else if (l.mesh) {
      const MeshCounts c = counts_of(l);
      fmt::print("{}: {} V={} E={} F={} (holes {}, point-spheres {}) C={} chi={} genus={}\n", file,
                 l.valid ? "valid" : "INVALID", c.vertices, c.edges, c.faces, c.holes, c.point_spheres,
                 c.components, c.chi, c.genus);
    } else {
      fmt::print("{}: {} ({} problem{})\n", file, l.input_error ? "UNREADABLE" : "INVALID",
                 l.problems.size(), l.problems.size() == 1 ? "" : "s");
    }
    worst = std::max(worst, l.input_error ? 2 : (l.valid ? 0 : 1));
  }
  std::cout.flush();
  return worst;
}

}  // namespace

void add_check(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CheckOptions>();
  auto* cmd = app.add_subcommand("check", "Check mesh files (.ops .off .obj .ply .stl) under the strict reading");
  cmd->add_option("files", o->files, "files to check")->required();
  cmd->add_flag("--json", o->json, "one JSON object per file, one per line (contracts §4)");
  cmd->add_flag("--repair", o->repair, "read polygon files with the chapter-9 manifold reader instead of rejecting");
  cmd->footer(
      "Exit status: 0 every file valid, 1 some file invalid (or an .ops expectation failed), "
      "2 some file unreadable or malformed.");
  cmd->callback([o, &exit_code] { exit_code = run_check(*o); });
}

}  // namespace topofuzz::cli
