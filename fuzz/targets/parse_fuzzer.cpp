// Parser targets, one per format (TOPOFUZZ_FORMAT = ops, off, obj, ply or stl): any bytes in,
// a clean result or a clean FormatError out, never a crash, a leak or a hang. A parsed mesh is
// re-validated: .ops programs run under every oracle and round-trip through the writer; a
// valid soup is built by both builders, which must agree, and every soup goes through the
// chapter-9 reader, whose result must be a valid rotation system.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "topofuzz/formats/holes.hpp"
#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/formats/repair.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/composite_check.hpp"

#ifndef TOPOFUZZ_FORMAT
#error "define TOPOFUZZ_FORMAT"
#endif
#define TOPOFUZZ_STR2(x) #x
#define TOPOFUZZ_STR(x) TOPOFUZZ_STR2(x)

namespace {

using namespace topofuzz;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "parse_fuzzer(%s): %s\n", TOPOFUZZ_STR(TOPOFUZZ_FORMAT), what.c_str());
  std::abort();
}

void fuzz_ops(std::string_view bytes) {
  OpsProgram p;
  try {
    p = parse_ops(bytes, "input.ops");
  } catch (const FormatError&) {
    return;
  }
  {
    OpsProgram again = parse_ops(write_ops(p), "again.ops");
    for (auto& st : again.statements) st.line = 0;
    OpsProgram original = p;
    for (auto& st : original.statements) st.line = 0;
    if (again.statements != original.statements) fail("write/read round trip differs");
  }
  CheckedMesh<LinearFaces> m(CheckOptions{false, true});
  HoleFlags holes;
  for (const auto& st : p.statements) {
    if (st.is_expectation) continue;
    if (st.hole != HoleStatement::none) {
      if (m.mesh().rotations().has_edge(st.hole_dart.edge()))
        holes.set_face(m.mesh().rotations(), st.hole_dart, st.hole == HoleStatement::mark);
      continue;
    }
    try {
      if (st.is_composite)  // the program under every oracle, then the postcondition
        apply_composite(m, st.composite, holes);
      else
        holes.apply(m, st.op);
    } catch (const TopologyError&) {
      // an invalid statement: rejected, mesh unchanged (CheckedMesh verifies that)
    } catch (const OracleFailure& e) {
      fail(e.what());
    }
  }
  try {
    m.check_now();
  } catch (const OracleFailure& e) {
    fail(e.what());
  }
  // every dart of a face carries the face's hole flag
  const RotationSystem& rs = m.mesh().rotations();
  for (Index i = 0; i < rs.dart_id_bound(); ++i)
    if (rs.has_edge(Dart{i}.edge()) && holes.is_hole(Dart{i}) != holes.is_hole(rs.phi(Dart{i})))
      fail("a face is a hole on one dart and not on the next (dart " + std::to_string(i) + ")");
}

Soup read(std::string_view bytes) {
  const std::string name = std::string("input.") + TOPOFUZZ_STR(TOPOFUZZ_FORMAT);
  const std::string_view f = TOPOFUZZ_STR(TOPOFUZZ_FORMAT);
  if (f == "off") return read_off(bytes, name);
  if (f == "obj") return read_obj(bytes, name);
  if (f == "ply") return read_ply(bytes, name);
  return read_stl(bytes, name);
}

void fuzz_soup(std::string_view bytes) {
  Soup soup;
  try {
    soup = read(bytes);
  } catch (const FormatError&) {
    return;
  }
  const SoupManifold m = analyse_soup(soup);
  if (m.valid) {
    const RotationSystem bulk = bulk_build(m);
    if (auto v = check_rotation_system(bulk)) fail(v->to_string());
    ImplicitMesh ops;
    apply_script(ops, operator_build_script(m));
    if (!(snapshot(ops.rotations()) == snapshot(bulk))) fail("the bulk and operator-only builders disagree");
  } else if (m.problems.empty()) {
    fail("invalid without a problem");
  }
  ImplicitMesh repaired;
  apply_script(repaired, repair_soup(soup).script);
  if (auto v = check_rotation_system(repaired.rotations())) fail(v->to_string());
  if (repaired.vertex_count() != soup.positions.size()) fail("the chapter-9 reader lost a vertex");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (std::string_view(TOPOFUZZ_STR(TOPOFUZZ_FORMAT)) == "ops")
    fuzz_ops(bytes);
  else
    fuzz_soup(bytes);
  return 0;
}
