// Template part of checked_mesh.hpp.
#pragma once

#include <string>
#include <utility>

namespace topofuzz {

/// The policy's name for messages ("policy" for one without a name).
template <class P>
std::string policy_label() {
  if constexpr (requires { P::name; })
    return std::string(P::name) + " policy";
  else
    return "policy";
}

template <class P>
Verdict check_policy(const Mesh<P>& mesh, const SharedTruth& truth, bool component_query) {
  if constexpr (P::stores_faces) {
    if (auto v = check_stored_faces(mesh.rotations(), mesh.faces(),
                                    truth.with_facing ? &truth.traced : nullptr,
                                    truth.with_facing && truth.stored_sets))
      return v;
  }
  const Counts& t = truth.totals;
  const auto sz = [](auto x) { return static_cast<long long>(x); };
  if (sz(mesh.face_count()) != t.F || (component_query && sz(mesh.component_count()) != t.C) ||
      sz(mesh.vertex_count()) != t.V || sz(mesh.edge_count()) != t.E)
    return violated("counts", "queries_agree",
                    "Euler counts " + to_string(t) + " but the kernel with the " +
                        policy_label<P>() + " reports V=" + std::to_string(mesh.vertex_count()) +
                        " E=" + std::to_string(mesh.edge_count()) +
                        " F=" + std::to_string(mesh.face_count()) +
                        " C=" + std::to_string(mesh.component_count()));
  return std::nullopt;
}

template <class P>
Verdict check_everything(const Mesh<P>& mesh, const model::AdjacencyModel& model) {
  SharedTruth truth;
  if (auto v = check_shared(mesh.rotations(), model, truth)) return v;
  return check_policy(mesh, truth);
}

inline model::Gap to_gap(Corner c) {
  if (c.is_vertex()) return model::Gap{true, static_cast<int>(c.vertex().value), {}};
  const Dart d = c.dart();
  return model::Gap{false, -1, model::End{static_cast<int>(d.edge().value), d.is_plus()}};
}

template <class P>
Renaming CheckedMesh<P>::compact() {
  FaceIds before;
  if constexpr (P::stores_faces) record_face_ids(mesh_.rotations(), mesh_.faces(), before);
  const Renaming r = mesh_.compact();
  const model::AdjacencyModel::Renumbering m = model_.compact();
  if (auto v = check_compaction(r, m, mesh_.rotations())) throw OracleFailure(*v);
  if constexpr (P::stores_faces)
    if (auto v = check_face_ids_kept(before, r, mesh_.faces(), P::name.data()))
      throw OracleFailure(*v);
  check_now();
  return r;
}

template <class P>
void CheckedMesh<P>::check_now() const {
  if (auto v = check_everything(mesh_, model_)) throw OracleFailure(*v);
}

template <class P>
void CheckedMesh<P>::after_operator() const {
  if (options_.full_check_every_op) check_now();
}

// Runs `kernel` on the mesh and `model` on the model; both must accept or both reject, and a
// rejection must leave the mesh exactly as it was.
template <class P>
template <class Kernel, class Model>
auto CheckedMesh<P>::lockstep(const char* what, Kernel&& kernel, Model&& model) {
  const Mesh<P> before = mesh_;
  std::optional<TopologyError> kernel_error;
  using Result = decltype(kernel());
  std::optional<Result> result;
  try {
    result.emplace(kernel());
  } catch (const TopologyError& e) {
    kernel_error.emplace(e);
  }
  std::optional<std::string> model_error;
  try {
    model();
  } catch (const model::ModelError& e) {
    model_error = e.what();
  }
  if (kernel_error) {
    if (!(mesh_ == before))
      fail("rejection_changes_nothing", std::string(what) + " was rejected (" +
                                            kernel_error->what() + ") but changed the mesh");
    if (!model_error)
      fail("same_verdict", std::string(what) + ": the kernel rejected it (" +
                               kernel_error->what() + "), the adjacency model accepted it");
    throw *kernel_error;
  }
  if (model_error)
    fail("same_verdict", std::string(what) + ": the kernel accepted it, the adjacency model "
                         "rejected it (" + *model_error + ")");
  ++operators_;
  return std::pair<Mesh<P>, Result>{before, std::move(*result)};
}

template <class P>
VertexId CheckedMesh<P>::create_vertex() {
  auto [before, v] = lockstep("CREATEVERTEX", [&] { return mesh_.create_vertex(); },
                              [&] { return model_.create_vertex(); });
  (void)before;
  after_operator();
  return v;
}

template <class P>
void CheckedMesh<P>::delete_vertex(VertexId v) {
  lockstep(
      "DELETEVERTEX",
      [&] {
        mesh_.delete_vertex(v);
        return 0;
      },
      [&] { model_.delete_vertex(static_cast<int>(v.value)); });
  after_operator();
}

template <class P>
InsertResult CheckedMesh<P>::insert_edge(Corner c1, Corner c2) {
  const std::string what = "INSERTEDGE " + to_string(c1) + " " + to_string(c2);
  std::optional<InsertPrediction> prediction;
  try {
    mesh_.rotations().require_corner(c1);
    mesh_.rotations().require_corner(c2);
    prediction = predict_insert(mesh_.rotations(), c1, c2);
  } catch (const TopologyError&) {
    // rejected below, in lockstep
  }
  auto [before, result] = lockstep(what.c_str(), [&] { return mesh_.insert_edge(c1, c2); },
                                   [&] { model_.insert_edge(to_gap(c1), to_gap(c2)); });
  if (static_cast<int>(result.edge.value) != model_.edge_bound() - 1)
    fail("same_ids", what + " made edge " + std::to_string(result.edge.value) +
                         " in the kernel, " + std::to_string(model_.edge_bound() - 1) +
                         " in the model");
  if (auto v = check_insert(mesh_.rotations(), *prediction, result)) throw OracleFailure(*v);
  if (options_.verify_inverse) {
    Mesh<P> undone = mesh_;
    undone.delete_edge(result.edge);
    if (auto v = compare_rotations(snapshot(before.rotations()), snapshot(undone.rotations()),
                                   "inverse", "before " + what, "after it and DELETEEDGE"))
      throw OracleFailure(*v);
  }
  after_operator();
  return result;
}

template <class P>
DeleteResult CheckedMesh<P>::delete_edge(EdgeId e) {
  const std::string what = "DELETEEDGE " + std::to_string(e.value);
  std::optional<DeletePrediction> prediction;
  if (mesh_.rotations().has_edge(e)) prediction = predict_delete(mesh_.rotations(), e);
  auto [before, result] = lockstep(what.c_str(), [&] { return mesh_.delete_edge(e); },
                                   [&] { model_.delete_edge(static_cast<int>(e.value)); });
  if (auto v = check_delete(mesh_.rotations(), *prediction, result)) throw OracleFailure(*v);
  if (options_.verify_inverse) {
    // Re-inserting at the corners the edge left restores the rotations, with the new edge in
    // the place of the old (reversed only for a k-, k+ self-loop among other darts).
    Mesh<P> redone = mesh_;
    const EdgeId again = redone.insert_edge(result.left_plus, result.left_minus).edge;
    const RotationSnapshot old_state = snapshot(before.rotations());
    const RotationSnapshot same = rename_edge(snapshot(redone.rotations()), again.value, e.value, false);
    if (!(same == old_state)) {
      const RotationSystem& rs = before.rotations();
      const Dart p = Dart::plus(e), m = Dart::minus(e);
      const bool reversed_loop = rs.origin(p) == rs.origin(m) && rs.next(m) == p &&
                                 rs.valence(rs.origin(p)) > 2;
      const RotationSnapshot flipped =
          rename_edge(snapshot(redone.rotations()), again.value, e.value, true);
      if (!reversed_loop || !(flipped == old_state)) {
        auto v = compare_rotations(old_state, same, "inverse", "before " + what,
                                   "after it and INSERTEDGE at its corners");
        if (!rule_disabled("inverse", "same_rotations"))
          throw OracleFailure(v.value_or(Violation{"inverse", "same_rotations", what}));
      }
    }
  }
  after_operator();
  return result;
}

}  // namespace topofuzz
