// Loading any supported file into a kernel mesh, for check, replay and convert.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "topofuzz/formats/export.hpp"
#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/formats/text.hpp"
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

/// The whole-mesh oracles that need only the rotation system: the kernel's arrays, Facing,
/// E-Validity, F-Validity and the half-edge validator on exports, Euler per component.
/// O(V + E); adds the elements it looked at to `work`.
Verdict check_rotations(const RotationSystem& rs, std::uint64_t& work);

/// The polygon or .ops format of an output path after checking, before any work, that it
/// can be written, is no folder and none of `inputs` (unless `force`); "" after printing why
/// to stderr as `command: reason` (the caller exits 2).
std::string checked_output(const char* command, const std::string& out,
                           const std::vector<std::string>& inputs, bool force);

/// Writes `rs` to `out` atomically in `format` (from checked_output): .ops rebuilds every
/// rotation (with H statements when `hole_dart` is given), OFF, OBJ and PLY from `extra`.
/// Returns the exit status: 0 written, 1 not representable in that format (said on stderr),
/// 2 the write failed.
int write_mesh(const char* command, const std::string& out, const std::string& format,
               const RotationSystem& rs, const PolygonExport& extra,
               const std::vector<bool>* hole_dart = nullptr);

/// Prints a file's problems to stderr as FILE:LINE: kind: message (the first 20, then how
/// many more: `check --json` lists every one) and its notes.
void print_diagnostics(const Loaded& l);

/// Counts as JSON-ready numbers.
struct MeshCounts {
  long long vertices, edges, faces, holes, point_spheres, components, chi, genus;
};
MeshCounts counts_of(const Loaded& l);

}  // namespace topofuzz::cli
