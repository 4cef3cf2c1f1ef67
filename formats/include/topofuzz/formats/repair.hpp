// The manifold reader of chapter 9 (§9.2.1): any polygon list becomes a manifold, using
// CREATEVERTEX and INSERTEDGE only. Every vertex is kept; no self-loop and no second edge
// between two vertices is ever inserted; the result depends only on the face order.
//
// Each face edge u->w is inserted between the corner at u that the face walk enters from
// its previous vertex and the corner at w that it leaves towards its next vertex (corner
// matching). An end whose vertex has several corners and none matches is postponed; passes
// repeat while they resolve edges. When a pass resolves nothing, the first postponed edge is
// forced: an unmatched end takes its vertex's originally tagged corner, read here as the
// corner after the oldest live dart at that vertex (deterministic for a given face order).
#pragma once

#include <cstddef>

#include "topofuzz/formats/soup.hpp"
#include "topofuzz/kernel/kernel.hpp"

namespace topofuzz {

struct RepairResult {
  Script script;                 ///< CREATEVERTEX per vertex, then INSERTEDGE per new edge
  std::size_t inserted = 0;      ///< edges inserted
  std::size_t duplicates = 0;    ///< face edges skipped: an edge between the ends existed
  std::size_t loops = 0;         ///< face edges skipped: both ends one vertex
  std::size_t postponed = 0;     ///< postponements (an edge counts once per pass it waits)
  std::size_t forced = 0;        ///< insertions forced with a tagged corner
  std::size_t bad_faces = 0;     ///< faces skipped: an index out of range
  std::size_t passes = 0;        ///< passes over the postponed edges
};

RepairResult repair_soup(const Soup& soup);

}  // namespace topofuzz
