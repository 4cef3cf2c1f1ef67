// The CGAL Linear_cell_complex adapter (CGAL 5.5, Debian bookworm) behind the plain adapter API:
// no CGAL type appears here, so only adapters/cgal-lcc/lcc.cpp compiles the combinatorial map.
// An adapter of `topofuzz native` only (docs/native-operators.md, "Combinatorial maps"): a
// combinatorial map has no isolated vertex (a vertex is an orbit of darts), which CREATEVERTEX
// makes, so the minimal operators are declined.
#pragma once

#include <memory>
#include <string>

#include "topofuzz/diff/adapter.hpp"
#include "topofuzz/kernel/holes.hpp"
#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz::cgal_lcc {

/// "cgal-lcc": CGAL::Linear_cell_complex_for_combinatorial_map<2, 2> (darts with beta1 the face
/// successor and beta2 the twin; a border is a 2-free dart; vertex attributes hold the points)
/// driven through the combinatorial-map operations: insert_cell_0_in_cell_1,
/// insert_cell_0_in_cell_2, insert_cell_1_in_cell_2, insert_dangling_cell_1_in_cell_2,
/// remove_cell<0/1/2>, contract_cell<1/2>, sew<2> and unsew<2>; verdict
/// Linear_cell_complex::is_valid. `workarounds` is accepted for symmetry (no workaround yet).
std::unique_ptr<diff::Adapter> make_adapter(bool workarounds = false);

/// What a 2-dimensional combinatorial map with free darts as its border holds, as a predicate
/// on a rotation system with holes: "" when `rs` fits, else the first element that does not (a
/// vertex without an edge: "v3 is isolated", a vertex on a hole twice or on holes only).
std::string combinatorial_map_problem(const RotationSystem& rs, const HoleFlags& holes);

}  // namespace topofuzz::cgal_lcc
