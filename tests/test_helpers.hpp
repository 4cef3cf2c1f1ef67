// Short names for darts and corners, as .ops writes them: P(3) is 3+, at(2) is v2.
#pragma once

#include "topofuzz/kernel/handles.hpp"

namespace topofuzz::test_names {

inline Dart P(Index e) { return Dart::plus(EdgeId{e}); }
inline Dart M(Index e) { return Dart::minus(EdgeId{e}); }
inline Corner after(Dart d) { return Corner::after(d); }
inline Corner at(Index v) { return Corner::at_vertex(VertexId{v}); }

}  // namespace topofuzz::test_names

namespace topofuzz::test_scale {

/// Whether this binary runs under AddressSanitizer (the debug preset), where every operator
/// costs about 30 times more: the long tests do a part of their work there, and the release
/// build runs them at full scale.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace topofuzz::test_scale
