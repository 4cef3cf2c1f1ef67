// Short names for darts and corners, as .ops writes them: P(3) is 3+, at(2) is v2.
#pragma once

#include "topofuzz/kernel/handles.hpp"

namespace topofuzz::test_names {

inline Dart P(Index e) { return Dart::plus(EdgeId{e}); }
inline Dart M(Index e) { return Dart::minus(EdgeId{e}); }
inline Corner after(Dart d) { return Corner::after(d); }
inline Corner at(Index v) { return Corner::at_vertex(VertexId{v}); }

}  // namespace topofuzz::test_names
