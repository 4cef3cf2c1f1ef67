#include "load.hpp"

#include "topofuzz/formats/repair.hpp"

namespace topofuzz::cli {

namespace {

void load_ops(Loaded& l) {
  OpsProgram program;
  try {
    program = read_ops_file(l.file);
  } catch (const FormatError& e) {
    l.input_error = true;
    l.problems.push_back(SoupProblem{"input_error", e.line(), e.message()});
    return;
  }
  CheckedMesh<LinearFaces> checked;
  for (const OpsStatement& st : program.statements) {
    if (st.is_expectation) {
      const std::string diff = expectation_mismatch(st.expect, expectation_of(checked.mesh().rotations()));
      if (!diff.empty()) l.problems.push_back(SoupProblem{"expectation_mismatch", st.line, "expected " + diff});
      continue;
    }
    try {
      apply_op(checked, st.op);
    } catch (const TopologyError& e) {
      l.input_error = true;
      l.problems.push_back(SoupProblem{"invalid_statement", st.line, to_string(st.op) + ": " + e.what()});
      break;
    } catch (const OracleFailure& e) {
      l.problems.push_back(SoupProblem{"oracle_violation", st.line, to_string(st.op) + ": " + e.what()});
      break;
    }
  }
  l.mesh = checked.mesh();
  // a rotation system is always a valid closed surface; the file is valid when it ran
  l.valid = !l.input_error && l.problems.empty();
}

void load_soup(Loaded& l, bool repair) {
  Soup soup;
  try {
    soup = read_soup_file(l.file);
  } catch (const FormatError& e) {
    l.input_error = true;
    l.problems.push_back(SoupProblem{"input_error", e.line(), e.message()});
    return;
  }
  l.extra.positions = soup.positions;
  if (repair) {
    const RepairResult r = repair_soup(soup);
    LinearMesh mesh;
    apply_script(mesh, r.script);
    l.mesh = std::move(mesh);
    l.valid = true;
    return;
  }
  const SoupManifold m = analyse_soup(soup);
  l.problems = m.problems;
  if (!m.valid) return;
  l.mesh.emplace(bulk_build(m));
  l.extra.hole_dart = m.hole_dart;
  l.holes = m.holes;
  l.valid = true;
}

}  // namespace

Loaded load(const std::string& file, bool repair) {
  Loaded l;
  l.file = file;
  const std::string format = format_of_path(file);
  if (format == "ops")
    load_ops(l);
  else if (!format.empty())
    load_soup(l, repair);
  else {
    l.input_error = true;
    l.problems.push_back(SoupProblem{"input_error", 0, "unknown file type (expected .ops, .off, .obj, .ply or .stl)"});
  }
  return l;
}

MeshCounts counts_of(const Loaded& l) {
  const RotationSystem& rs = l.mesh->rotations();
  const Counts c = topofuzz::counts_of(rs);
  return MeshCounts{c.V, c.E, c.F, static_cast<long long>(l.holes),
                    static_cast<long long>(rs.isolated_vertex_count()), c.C, c.chi(), c.G};
}

}  // namespace topofuzz::cli
