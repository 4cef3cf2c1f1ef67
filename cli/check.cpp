// `topofuzz check FILE…`: the strict verdict on every file, readable or as JSON Lines
// (contracts §4).
#include <fmt/core.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "load.hpp"
#include "topofuzz/oracles/canonical.hpp"

namespace topofuzz::cli {

namespace {

struct CheckOptions {
  std::vector<std::string> files;
  bool json = false;
  bool repair = false;
  std::string format;  ///< --format: the input's format when its name has no extension
};

/// Text for JSON: invalid UTF-8 bytes escaped as \xNN, so every file name and message
/// survives (the path "as given" stays recognizable).
std::string json_text(const std::string& s) { return printable(s, std::string::npos); }

/// The canonical form's digest (oracles/canonical.hpp), hole faces included.
std::string canonical_digest(const LinearMesh& mesh, const std::vector<bool>& hole_dart) {
  const RotationSystem& rs = mesh.rotations();
  HoleFlags holes;
  std::vector<bool> marked(hole_dart.size(), false);
  for (Index d = 0; d < hole_dart.size() && d < rs.dart_id_bound(); ++d)
    if (hole_dart[d] && !marked[d] && rs.has_dart(Dart{d})) {
      rs.for_each_dart_of_face(Dart{d}, [&](Dart x) {
        if (x.value < marked.size()) marked[x.value] = true;
      });
      holes.set_face(rs, Dart{d}, true);
    }
  return canonical_form(rs, holes).digest();
}

nlohmann::json to_json(const Loaded& l) {
  nlohmann::json j;
  j["file"] = json_text(l.file);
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
    j["canonical"] = canonical_digest(*l.mesh, l.extra.hole_dart);
  }
  j["problems"] = nlohmann::json::array();
  for (const auto& p : l.problems)
    j["problems"].push_back({{"kind", p.kind}, {"line", p.line}, {"message", json_text(p.message)}});
  if (!l.notes.empty()) {
    j["notes"] = nlohmann::json::array();
    for (const auto& n : l.notes) j["notes"].push_back(json_text(n));
  }
  return j;
}

int run_check(const CheckOptions& o) {
  int worst = 0;
  for (const auto& file : o.files) {
    const Loaded l = load(file, o.repair, o.format);
    const std::string shown = printable(file, std::string::npos);
    print_diagnostics(l);
    if (o.json) {
      // replace: a last guard, so no byte can abort the run
      std::cout << to_json(l).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    } else if (l.mesh) {
      const MeshCounts c = counts_of(l);
      fmt::print("{}: {} V={} E={} F={} (holes {}, point-spheres {}) C={} chi={} genus={}\n", shown,
                 l.valid ? "valid" : "INVALID", c.vertices, c.edges, c.faces, c.holes, c.point_spheres,
                 c.components, c.chi, c.genus);
    } else {
      fmt::print("{}: {} ({} problem{})\n", shown, l.input_error ? "UNREADABLE" : "INVALID",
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
  cmd->add_option("--format", o->format, "read every file as this format (for names without an extension, e.g. /dev/stdin)")
      ->check(CLI::IsMember({"ops", "off", "obj", "ply", "stl"}));
  cmd->add_flag("--repair", o->repair, "read polygon files with the chapter-9 manifold reader instead of rejecting");
  cmd->footer(
      "Exit status: 0 every file valid, 1 some file invalid (or an .ops expectation failed), "
      "2 some file unreadable or malformed.");
  cmd->callback([o, &exit_code] { exit_code = run_check(*o); });
}

}  // namespace topofuzz::cli
