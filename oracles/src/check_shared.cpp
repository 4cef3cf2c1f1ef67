#include "topofuzz/oracles/checked_mesh.hpp"

namespace topofuzz {

bool same_model_rotation(const RotationSystem& rs, const model::AdjacencyModel& model, VertexId v) {
  const int mv = static_cast<int>(v.value);
  if (rs.has_vertex(v) != model.has_vertex(mv)) return false;
  if (!rs.has_vertex(v)) return true;
  const std::vector<model::End>& list = model.rotation(mv);
  if (list.size() != rs.valence(v)) return false;
  const Dart start = rs.first_dart(v);
  if (list.empty()) return !start.valid();
  const auto dart_of = [](model::End e) {
    return static_cast<Index>(2 * e.edge + (e.plus ? 0 : 1));
  };
  std::size_t at = 0;
  while (at < list.size() && dart_of(list[at]) != start.value) ++at;
  if (at == list.size()) return false;
  Dart d = start;
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (dart_of(list[(at + k) % list.size()]) != d.value) return false;
    d = rs.next(d);
  }
  return d == start;
}

namespace {

/// The rotations of kernel and model compared vertex by vertex without building snapshots;
/// on a difference, compare_rotations names it (and builds the message).
Verdict compare_model_rotations(const RotationSystem& rs, const model::AdjacencyModel& model) {
  bool same = rs.vertex_id_bound() == static_cast<Index>(model.vertex_bound());
  for (Index i = 0; same && i < rs.vertex_id_bound(); ++i)
    same = same_model_rotation(rs, model, VertexId{i});
  if (same) return std::nullopt;
  if (auto v = compare_rotations(snapshot(model), snapshot(rs), "model", "the adjacency model",
                                 "the kernel"))
    return v;
  return std::nullopt;  // the snapshots agree after all (a rule mutant, or a valence mismatch
                        // check_rotation_system reports)
}

}  // namespace

Verdict check_shared(const RotationSystem& rs, const model::AdjacencyModel& model,
                     SharedTruth& truth, SharedLevel level, ExportBuffers* exports) {
  if (auto v = check_rotation_system(rs)) return v;
  if (auto v = validate_adjacency(model.lists())) return v;
  if (auto v = compare_model_rotations(rs, model)) return v;
  truth.with_facing = level.facing;
  truth.stored_sets = level.stored_sets;
  long long model_faces_count = 0;
  if (level.facing) {
    truth.traced = facing(rs);
    const FaceSet of_model = model_faces(model);  // the model's own tracing, once
    model_faces_count = static_cast<long long>(of_model.size());
    if (auto v = compare_faces(of_model, truth.traced, "facing", "the adjacency model",
                               "Facing on the kernel"))
      return v;
  }
  if (level.exports) {
    ExportBuffers local;
    ExportBuffers& x = exports ? *exports : local;
    export_all(rs, x);
    if (auto v = e_validity(x.winged_edge)) return v;
    if (auto v = f_validity(x.dlfl)) return v;
    if (auto v = validate_half_edge(x.half_edge)) return v;
  }
  const EulerSummary euler = euler_summary(rs);
  if (auto v = check_euler(euler)) return v;
  truth.totals = euler.totals;
  const Counts& t = truth.totals;
  const auto sz = [](auto x) { return static_cast<long long>(x); };
  if ((level.facing && t.F != sz(truth.traced.size())) || sz(model.vertex_count()) != t.V ||
      sz(model.edge_count()) != t.E ||
      (level.facing && (model_faces_count != t.F || sz(model.component_count()) != t.C)))
    return violated("counts", "queries_agree",
                    "Euler counts " + to_string(t) + " but Facing traced " +
                        std::to_string(truth.traced.size()) +
                        " faces and the model reports V=" + std::to_string(model.vertex_count()) +
                        " E=" + std::to_string(model.edge_count()) +
                        " F=" + std::to_string(model_faces_count) +
                        " C=" + std::to_string(model.component_count()));
  return std::nullopt;
}

}  // namespace topofuzz
