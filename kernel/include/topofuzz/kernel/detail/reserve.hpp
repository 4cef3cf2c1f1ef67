// Geometric pre-allocation, so that an operator can allocate everything it needs before it
// changes anything and then commit with noexcept pushes.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace topofuzz::detail {

/// Ensures `v` can take `extra` more push_backs without reallocating. Amortised O(1).
template <class T>
void reserve_more(std::vector<T>& v, std::size_t extra) {
  const std::size_t need = v.size() + extra;
  if (need > v.capacity()) v.reserve(std::max<std::size_t>({need, 2 * v.capacity(), 16}));
}

}  // namespace topofuzz::detail
