// The number of rooted orientable maps by edges, faces and genus, from the literature: the
// recurrence of Carrell and Chapuy, "Simple recurrence formulas to count maps on orientable
// surfaces", J. Combin. Theory Ser. A 133 (2015) 58-75 (arXiv:1402.6300), in its refined form
// by faces (the OEIS A269921/A288084 family lists the same numbers). `topofuzz exhaust` checks
// its enumeration against it; tests check it against the genus-0 closed form and A000698.
#pragma once

#include <cstdint>

namespace topofuzz {

/// Rooted maps with `edges` edges, `faces` faces and genus `genus` (0 outside the range;
/// the map with no edge, a point-sphere, is the one rooted map with 0 edges and 1 face).
/// Exact; throws std::overflow_error past 64 bits (not before edges = 14).
std::uint64_t rooted_maps(int edges, int faces, int genus);

}  // namespace topofuzz
