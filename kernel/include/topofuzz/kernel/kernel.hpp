// Umbrella header of the reference kernel.
#pragma once

#include "topofuzz/kernel/builders.hpp"
#include "topofuzz/kernel/cost_counters.hpp"
#include "topofuzz/kernel/error.hpp"
#include "topofuzz/kernel/face_policy.hpp"
#include "topofuzz/kernel/handles.hpp"
#include "topofuzz/kernel/holes.hpp"
#include "topofuzz/kernel/implicit_faces.hpp"
#include "topofuzz/kernel/linear_faces.hpp"
#include "topofuzz/kernel/mesh.hpp"
#include "topofuzz/kernel/queries.hpp"
#include "topofuzz/kernel/rotation_system.hpp"
#include "topofuzz/kernel/script.hpp"
#include "topofuzz/kernel/tree_faces.hpp"

namespace topofuzz {

/// O(1) operators, faces traced on demand.
using ImplicitMesh = Mesh<ImplicitFaces>;
/// Explicit face ids, O(min(s1, s2)) relabelling.
using LinearMesh = Mesh<LinearFaces>;
/// The DLFL with a balanced tree per face, O(log s) operators.
using BalancedMesh = Mesh<BalancedFaces>;
/// Plain cycles for small faces, balanced trees for large ones.
using HybridMesh = Mesh<HybridFaces>;

}  // namespace topofuzz
