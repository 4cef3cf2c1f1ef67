#include "load.hpp"

#include <fmt/core.h>

#include <iostream>

#include "topofuzz/formats/holes.hpp"
#include "topofuzz/formats/output.hpp"
#include "topofuzz/formats/repair.hpp"

namespace topofuzz::cli {

/// The whole-mesh oracles that need only the rotation system: the kernel's arrays, Facing,
/// E-Validity, F-Validity and the half-edge validator on exports, Euler per component.
/// O(V + E); adds the elements it looked at to `work`.
Verdict check_rotations(const RotationSystem& rs, std::uint64_t& work) {
  work += rs.vertex_id_bound() + rs.dart_id_bound();
  if (auto v = check_rotation_system(rs)) return v;
  const FaceSet traced = facing(rs);
  if (auto v = e_validity(to_winged_edge(rs))) return v;
  if (auto v = f_validity(to_dlfl(rs))) return v;
  if (auto v = validate_half_edge(to_half_edge(rs))) return v;
  const EulerSummary euler = euler_summary(rs);
  if (auto v = check_euler(euler)) return v;
  if (euler.totals.F != static_cast<long long>(traced.size()))
    return Violation{"counts", "faces_agree",
                     "Facing traced " + std::to_string(traced.size()) + " faces, Euler counted " +
                         std::to_string(euler.totals.F)};
  return std::nullopt;
}

namespace {

/// After a whole-mesh check failed at statement `failed_at` (an index into the program),
/// replays the program with every oracle after every statement to name the first statement
/// that breaks one. Quadratic, and run only on failure.
SoupProblem locate_violation(const OpsProgram& program, std::size_t failed_at, const Violation& v) {
  CheckedMesh<LinearFaces> checked;
  for (std::size_t i = 0; i <= failed_at && i < program.statements.size(); ++i) {
    const OpsStatement& st = program.statements[i];
    if (!st.is_op() && !st.is_composite && !st.is_compact) continue;
    const std::string what = st.is_composite ? to_string(st.composite)
                             : st.is_compact ? std::string("compact")
                                             : to_string(st.op);
    try {
      if (st.is_composite)
        apply_composite(checked, st.composite);
      else if (st.is_compact)
        (void)checked.compact();
      else
        apply_op(checked, st.op);
    } catch (const OracleFailure& e) {
      return SoupProblem{"oracle_violation", st.line, what + ": " + e.what()};
    } catch (const TopologyError&) {
      break;
    }
  }
  const OpsStatement& st = program.statements[failed_at];
  return SoupProblem{"oracle_violation", st.line,
                     "after this statement: " + v.oracle + ": " + v.rule + ": " + v.message};
}

/// Runs an .ops program for `check`: each statement on the kernel (O(1) operators), hole
/// statements on the hole flags, every `?` against the counts, and the whole-mesh oracles
/// after operators 1, 2, 4, 8, … and after the last: linear in the program's length.
void load_ops(Loaded& l) {
  OpsProgram program;
  try {
    program = read_ops_file(l.file);
  } catch (const FormatError& e) {
    l.input_error = true;
    l.problems.push_back(SoupProblem{"input_error", e.line(), e.message()});
    return;
  }
  ImplicitMesh mesh;
  HoleFlags holes;
  const RotationSystem& rs = mesh.rotations();
  std::uint64_t applied = 0, next_check = 1;
  std::optional<std::size_t> last_op;
  auto whole_mesh_check = [&](std::size_t index) {
    ++l.stats.checkpoints;
    if (auto v = check_rotations(rs, l.stats.oracle_elements)) {
      l.problems.push_back(locate_violation(program, index, *v));
      return false;
    }
    return true;
  };
  bool checked_last = true;
  for (std::size_t i = 0; i < program.statements.size(); ++i) {
    const OpsStatement& st = program.statements[i];
    ++l.stats.statements;
    if (st.is_expectation) {
      const std::string diff = expectation_mismatch(st.expect, expectation_of(rs, holes));
      l.stats.oracle_elements += rs.vertex_id_bound() + rs.dart_id_bound();
      if (!diff.empty())
        l.problems.push_back(SoupProblem{"expectation_mismatch", st.line, "expected " + diff});
      continue;
    }
    if (st.hole != HoleStatement::none) {
      const char* word = st.hole == HoleStatement::mark ? "H" : "U";
      if (!rs.has_edge(st.hole_dart.edge())) {
        l.input_error = true;
        l.problems.push_back(SoupProblem{
            "invalid_statement", st.line,
            fmt::format("{} {}: edge {} does not exist", word,
                        to_string(Corner::after(st.hole_dart)), st.hole_dart.edge().value)});
        break;
      }
      holes.set_face(rs, st.hole_dart, st.hole == HoleStatement::mark);
      continue;
    }
    try {
      if (st.is_composite) {
        // the program on the kernel, and the composite's postcondition after it
        apply_composite(mesh, st.composite, holes);
      } else if (st.is_compact) {
        holes.rename(mesh.compact());
      } else {
        holes.apply(mesh, st.op);
      }
    } catch (const TopologyError& e) {
      l.input_error = true;
      l.problems.push_back(SoupProblem{
          "invalid_statement", st.line,
          (st.is_composite ? to_string(st.composite) : to_string(st.op)) + ": " + e.what()});
      break;
    } catch (const OracleFailure& e) {
      l.problems.push_back(
          SoupProblem{"oracle_violation", st.line, to_string(st.composite) + ": " + e.what()});
      break;
    }
    last_op = i;
    checked_last = false;
    if (++applied == next_check) {
      next_check *= 2;
      checked_last = true;
      if (!whole_mesh_check(i)) break;
    }
  }
  if (l.problems.empty() && !checked_last && last_op) whole_mesh_check(*last_op);
  l.mesh.emplace(RotationSystem(rs));
  if (l.problems.empty())
    if (auto v = check_stored_faces(l.mesh->rotations(), l.mesh->faces()))
      l.problems.push_back(
          SoupProblem{"oracle_violation", 0, v->oracle + ": " + v->rule + ": " + v->message});
  l.extra.hole_dart = holes.per_dart();
  l.holes = holes.count(rs);
  // a rotation system is always a valid closed surface; the file is valid when it ran
  l.valid = !l.input_error && l.problems.empty();
}

/// What the chapter-9 reader changed, in one sentence per kind of change.
std::vector<std::string> repair_notes(const RepairResult& r, const Soup& soup,
                                      const RotationSystem& rs) {
  std::vector<std::string> notes;
  notes.push_back(
      fmt::format("repaired with the chapter-9 reader: {} edges inserted for {} polygons",
                  r.inserted, soup.faces.size()));
  if (r.duplicates)
    notes.push_back(
        fmt::format("{} face edges were already there (a second polygon on that side) and were not "
                    "inserted again",
                    r.duplicates));
  if (r.loops)
    notes.push_back(
        fmt::format("{} face edges joined a vertex to itself and were dropped", r.loops));
  if (r.bad_faces)
    notes.push_back(
        fmt::format("{} faces with a vertex index out of range were dropped", r.bad_faces));
  if (r.forced)
    notes.push_back(fmt::format(
        "{} edges had no matching corner and were inserted at a vertex's first corner", r.forced));
  const std::size_t faces = count_faces(rs) - rs.isolated_vertex_count();
  if (faces != soup.faces.size())
    notes.push_back(fmt::format(
        "the surface has {} faces (point-spheres aside) where the input lists {} polygons", faces,
        soup.faces.size()));
  return notes;
}

void load_soup(Loaded& l, bool repair, const std::string& format) {
  Soup soup;
  try {
    soup = read_soup_file(l.file, format);
  } catch (const FormatError& e) {
    l.input_error = true;
    l.problems.push_back(SoupProblem{"input_error", e.line(), e.message()});
    return;
  }
  l.extra.positions = soup.positions;
  SoupManifold m = analyse_soup(soup);
  if (repair && !m.valid) {
    // only a mesh the strict reading rejects is repaired: a valid manifold comes back as it
    // is, whatever its face order
    const RepairResult r = repair_soup(soup);
    LinearMesh mesh;
    apply_script(mesh, r.script);
    l.notes = repair_notes(r, soup, mesh.rotations());
    l.notes.push_back(fmt::format("the strict reading found {} problem{} (first: {})",
                                  m.problems.size(), m.problems.size() == 1 ? "" : "s",
                                  m.problems.empty() ? "-" : m.problems.front().message));
    l.mesh = std::move(mesh);
    l.valid = true;
    return;
  }
  if (repair) l.notes.push_back("already a valid manifold: read as it is, nothing repaired");
  l.problems = m.problems;
  if (!m.valid) return;
  l.extra.hole_dart = m.hole_dart;
  l.holes = m.holes;
  l.mesh.emplace(bulk_build(std::move(m)));
  l.valid = true;
}

}  // namespace

Loaded load(const std::string& file, bool repair, const std::string& format_override) {
  Loaded l;
  l.file = file;
  const std::string format = format_override.empty() ? format_of_path(file) : format_override;
  if (format == "ops")
    load_ops(l);
  else if (!format.empty())
    load_soup(l, repair, format);
  else {
    l.input_error = true;
    l.problems.push_back(SoupProblem{"input_error", 0,
                                     "unknown file type (expected .ops, .off, .obj, .ply or .stl; "
                                     "--format names it for a path without one)"});
  }
  return l;
}

std::string checked_output(const char* command, const std::string& out,
                           const std::vector<std::string>& inputs, bool force) {
  const std::string format = format_of_path(out);
  if (format.empty() || format == "stl") {
    std::cerr << printable(out, std::string::npos)
              << ": cannot write this format (write .ops, .off, .obj or .ply)\n";
    return "";
  }
  try {
    check_output_file(out, inputs, force);
  } catch (const OutputError& e) {
    std::cerr << command << ": " << printable(e.what(), std::string::npos) << "\n";
    return "";
  }
  return format;
}

int write_mesh(const char* command, const std::string& out, const std::string& format,
               const RotationSystem& rs, const PolygonExport& extra,
               const std::vector<bool>* hole_dart) {
  std::string text;
  try {
    if (format == "ops")
      text = write_rebuild_ops(rs, nullptr, nullptr, nullptr, hole_dart);
    else if (format == "off")
      text = write_off(rs, extra);
    else if (format == "obj")
      text = write_obj(rs, extra);
    else
      text = write_ply(rs, extra);
  } catch (const std::invalid_argument& e) {
    std::cerr << printable(out, std::string::npos) << ": " << e.what() << "\n";
    return 1;
  }
  try {
    write_file_atomically(out, text);
  } catch (const OutputError& e) {
    std::cerr << command << ": " << printable(e.what(), std::string::npos) << "\n";
    return 2;
  }
  return 0;
}

void print_diagnostics(const Loaded& l) {
  constexpr std::size_t kPrinted = 20;
  const std::string shown = printable(l.file, std::string::npos);
  for (std::size_t i = 0; i < l.problems.size() && i < kPrinted; ++i) {
    const auto& p = l.problems[i];
    std::cerr << FormatError::render(shown, p.line, p.kind + ": " + printable(p.message, 400))
              << "\n";
  }
  if (l.problems.size() > kPrinted)
    std::cerr << fmt::format(
        "{}: ... and {} more problems ({} in all; `topofuzz check --json` lists every one)\n",
        shown, l.problems.size() - kPrinted, l.problems.size());
  for (const auto& n : l.notes) std::cerr << shown << ": " << n << "\n";
}

MeshCounts counts_of(const Loaded& l) {
  const RotationSystem& rs = l.mesh->rotations();
  const Counts c = topofuzz::counts_of(rs);
  return MeshCounts{c.V,
                    c.E,
                    c.F,
                    static_cast<long long>(l.holes),
                    static_cast<long long>(rs.isolated_vertex_count()),
                    c.C,
                    c.chi(),
                    c.G};
}

}  // namespace topofuzz::cli
