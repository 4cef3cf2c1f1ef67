// Loading any supported file into a kernel mesh, for check, replay and convert.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "topofuzz/formats/text.hpp"
#include "topofuzz/formats/export.hpp"
#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/composite_check.hpp"

namespace topofuzz::cli {

/// The work `check` did on an .ops file (deterministic; a linear-time gate counts it).
struct OpsCheckStats {
  std::uint64_t statements = 0;       ///< statements run
  std::uint64_t checkpoints = 0;      ///< whole-mesh oracle batteries run
  std::uint64_t oracle_elements = 0;  ///< vertex and dart slots the batteries and `?` lines read
};

/// What a file gave: a mesh when it could be read and was valid, or the problems.
struct Loaded {
  std::string file;
  bool input_error = false;  ///< unreadable or malformed: exit 2
  bool valid = false;        ///< a valid 2-manifold under the strict reading
  std::vector<SoupProblem> problems;
  std::optional<LinearMesh> mesh;
  PolygonExport extra;
  std::size_t holes = 0;
  std::vector<std::string> notes;  ///< what --repair did (or that it changed nothing)
  OpsCheckStats stats;
};

/// Reads FILE (.ops, .off, .obj, .ply, .stl). For .ops every statement runs on the kernel,
/// every `?` is checked, and the whole-mesh oracles run after operators 1, 2, 4, 8, … and
/// the last (linear in the file; `replay` checks after every statement); a `?` mismatch or
/// an oracle failure is a problem (check failed, exit 1); a bad statement is an input error.
/// With `repair`, a polygon file the strict reading rejects goes through the chapter-9
/// reader, and `notes` say what it changed; a valid one is read as it is.
/// `format` ("ops", "off", "obj", "ply", "stl") overrides the file's extension, for paths
/// without one such as /dev/stdin or a shell's <(…).
Loaded load(const std::string& file, bool repair, const std::string& format = "");

/// Prints a file's problems to stderr as FILE:LINE: kind: message (the first 20, then how
/// many more: `check --json` lists every one) and its notes.
void print_diagnostics(const Loaded& l);

/// Counts as JSON-ready numbers.
struct MeshCounts {
  long long vertices, edges, faces, holes, point_spheres, components, chi, genus;
};
MeshCounts counts_of(const Loaded& l);

}  // namespace topofuzz::cli
