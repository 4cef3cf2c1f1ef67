// Whole-mesh queries computed from the rotations alone, O(V + E) each.
#pragma once

#include <cstddef>
#include <vector>

#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz {

/// Faces of the closed surface by tracing phi-orbits, point-spheres included.
std::size_t count_faces(const RotationSystem& rs);

/// Connected components; every isolated vertex is one.
std::size_t count_components(const RotationSystem& rs);

/// Per vertex id, the index of its component (0, 1, … in order of the smallest vertex id);
/// kNoIndex for deleted ids.
std::vector<Index> component_labels(const RotationSystem& rs);

/// Sum over components of (2 - chi_c) / 2.
std::size_t genus(const RotationSystem& rs);

}  // namespace topofuzz
