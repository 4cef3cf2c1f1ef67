// Hole flags (kernel/holes.hpp) with the counts of a mesh as a `?` expectation.
#pragma once

#include "topofuzz/formats/ops.hpp"
#include "topofuzz/kernel/holes.hpp"

namespace topofuzz {

/// The counts of a mesh as an expectation with every key, `holes` included.
inline Expectation expectation_of(const RotationSystem& rs, const HoleFlags& holes) {
  Expectation x = expectation_of(rs);
  x.holes = static_cast<long long>(holes.count(rs));
  return x;
}

}  // namespace topofuzz
