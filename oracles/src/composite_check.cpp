#include "topofuzz/oracles/composite_check.hpp"

#include <algorithm>
#include <iterator>
#include <string>

#include "topofuzz/kernel/queries.hpp"

namespace topofuzz {

namespace {

std::string cycle_text(const VertexCycle& c) {
  if (c.point_sphere) return "point-sphere of v" + std::to_string(c.vertices.front());
  std::string out = c.hole ? "hole (" : "(";
  for (std::size_t i = 0; i < c.vertices.size(); ++i)
    out += (i ? " v" : "v") + std::to_string(c.vertices[i]);
  return out + ")";
}

}  // namespace

Verdict check_composite(const RotationSystem& before, const RotationSystem& after,
                        const CompositeOp& op, const CompositePrediction& p,
                        const HoleFlags& holes_before, const HoleFlags& holes_after) {
  const std::string what = to_string(op);
  auto fail = [&](const char* rule, const std::string& msg) {
    return violated("composite", rule, what + ": " + msg);
  };
  struct Count {
    const char* name;
    long before, after, delta;
  };
  const Count counts[] = {
      {"V", static_cast<long>(before.vertex_count()), static_cast<long>(after.vertex_count()),
       p.dv},
      {"E", static_cast<long>(before.edge_count()), static_cast<long>(after.edge_count()), p.de},
      {"F", static_cast<long>(count_faces(before)), static_cast<long>(count_faces(after)), p.df},
      {"C", static_cast<long>(count_components(before)), static_cast<long>(count_components(after)),
       p.dc},
      {"G", static_cast<long>(genus(before)), static_cast<long>(genus(after)), p.dg}};
  for (const Count& c : counts)
    if (c.after - c.before != c.delta)
      if (auto v = fail("counts", std::string(c.name) + " went from " + std::to_string(c.before) +
                                      " to " + std::to_string(c.after) + ", predicted change " +
                                      std::to_string(c.delta)))
        return v;
  // ids: the removed ones dead, every other old one alive, the predicted number of new ones
  for (EdgeId e : p.removed_edges)
    if (after.has_edge(e))
      if (auto v = fail("ids", "edge " + std::to_string(e.value) + " should be gone")) return v;
  for (VertexId x : p.removed_vertices)
    if (after.has_vertex(x))
      if (auto v = fail("ids", "vertex " + to_string(x) + " should be gone")) return v;
  for (Index e = 0; e < before.edge_id_bound(); ++e)
    if (before.has_edge(EdgeId{e}) && !after.has_edge(EdgeId{e}) &&
        std::find(p.removed_edges.begin(), p.removed_edges.end(), EdgeId{e}) ==
            p.removed_edges.end())
      if (auto v = fail("ids", "edge " + std::to_string(e) + " was not to be removed")) return v;
  for (Index x = 0; x < before.vertex_id_bound(); ++x)
    if (before.has_vertex(VertexId{x}) && !after.has_vertex(VertexId{x}) &&
        std::find(p.removed_vertices.begin(), p.removed_vertices.end(), VertexId{x}) ==
            p.removed_vertices.end())
      if (auto v = fail("ids", "vertex v" + std::to_string(x) + " was not to be removed")) return v;
  std::size_t new_edges = 0, new_vertices = 0;
  for (Index e = before.edge_id_bound(); e < after.edge_id_bound(); ++e)
    new_edges += after.has_edge(EdgeId{e});
  for (Index x = before.vertex_id_bound(); x < after.vertex_id_bound(); ++x)
    new_vertices += after.has_vertex(VertexId{x});
  if (new_edges != p.new_edges || new_vertices != p.new_vertices)
    if (auto v =
            fail("ids", std::to_string(new_vertices) + " new vertices and " +
                            std::to_string(new_edges) + " new edges live, predicted " +
                            std::to_string(p.new_vertices) + " and " + std::to_string(p.new_edges)))
      return v;
  // faces as vertex cycles: the faces before, less the replaced ones, renamed, plus the made
  const std::vector<VertexCycle> expected = predicted_faces(before, holes_before, p);
  const std::vector<VertexCycle> got = vertex_cycles(after, holes_after);
  if (got != expected) {
    std::vector<VertexCycle> missing, extra;
    std::set_difference(expected.begin(), expected.end(), got.begin(), got.end(),
                        std::back_inserter(missing));
    std::set_difference(got.begin(), got.end(), expected.begin(), expected.end(),
                        std::back_inserter(extra));
    std::string msg = "the faces differ from the prediction:";
    if (!missing.empty()) msg += " predicted but absent " + cycle_text(missing.front());
    if (!missing.empty() && !extra.empty()) msg += ";";
    if (!extra.empty()) msg += " present but not predicted " + cycle_text(extra.front());
    if (auto v = fail("faces", msg)) return v;
  }
  return std::nullopt;
}

}  // namespace topofuzz
