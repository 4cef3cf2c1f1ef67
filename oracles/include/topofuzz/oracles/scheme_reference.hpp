// The schemes' oracle (oracle `scheme`): what a remeshing scheme must give, computed without
// its program. Two independent predictions:
//
// - counts: V, E, F after k levels in closed form from V, E, F and the point-spheres P before
//   (docs/schemes.md derives each formula); components and genus never change.
// - a reference construction: the result built directly as a rotation system from the old
//   darts (RotationSystem::from_arrays), by the dart formulas of docs/schemes.md: dual,
//   ambo (mid_edge), kis, Catmull-Clark and the Loop split directly; Doo-Sabin as ambo of
//   ambo, vertex truncation as dual(kis(dual)), sqrt3 as kis(dual) (Conway's identities:
//   e = aa, t = dkd, n = kd). The program's result must be isomorphic to it (canonical.hpp),
//   orientation included.
#pragma once

#include <cstddef>

#include "topofuzz/kernel/rotation_system.hpp"
#include "topofuzz/oracles/euler.hpp"
#include "topofuzz/oracles/violation.hpp"
#include "topofuzz/schemes/schemes.hpp"

namespace topofuzz {

/// The counts after `levels` applications of `kind` to a mesh with counts `before` of which
/// `point_spheres` are point-spheres (they pass through every scheme). Closed form in
/// `levels`; throws std::overflow_error when a count leaves 63 bits.
Counts predict_scheme_counts(SchemeKind kind, const Counts& before, long long point_spheres,
                             unsigned levels = 1);

/// The reference result of one level of `kind` on `rs`, built directly (no operator runs).
/// Loop and sqrt3 assume triangles (require_scheme_domain). O(V + E).
RotationSystem reference_scheme(const RotationSystem& rs, SchemeKind kind);

/// Conway's operators on rotation systems, the pieces of the references: dual (a vertex per
/// face), ambo (a vertex per edge), kis (a vertex in each face joined to its corners).
RotationSystem reference_dual(const RotationSystem& rs);
RotationSystem reference_ambo(const RotationSystem& rs);
RotationSystem reference_kis(const RotationSystem& rs);

/// Checks `after` = `levels` applications of `kind` to `before`: rule `counts` (V, E, F as
/// predicted), rule `surface` (components and genus kept), and, when `reference` is set, rule
/// `reference` (isomorphic to the reference construction iterated `levels` times; canonical
/// forms cost up to O(m^2) on dart-transitive meshes, so large callers leave it out).
Verdict check_scheme(const RotationSystem& before, const RotationSystem& after, SchemeKind kind,
                     unsigned levels = 1, bool reference = true);

}  // namespace topofuzz
