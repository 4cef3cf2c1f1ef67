#include "topofuzz/formats/export.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace topofuzz {

std::vector<std::vector<Index>> export_polygons(const RotationSystem& rs, const PolygonExport& extra) {
  std::vector<Index> dense(rs.vertex_id_bound(), kNoIndex);
  Index n = 0;
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.has_vertex(VertexId{v})) dense[v] = n++;
  std::map<std::pair<Index, Index>, Index> edge_of_pair;
  for (Index e = 0; e < rs.edge_id_bound(); ++e) {
    if (!rs.has_edge(EdgeId{e})) continue;
    const Index a = rs.origin(Dart::plus(EdgeId{e})).value, b = rs.origin(Dart::minus(EdgeId{e})).value;
    if (a == b)
      throw std::invalid_argument("edge " + std::to_string(e) + " is a self-loop at v" +
                                  std::to_string(a) + "; a polygon file cannot express it");
    auto [it, fresh] = edge_of_pair.emplace(std::minmax(a, b), e);
    if (!fresh)
      throw std::invalid_argument("edges " + std::to_string(it->second) + " and " + std::to_string(e) +
                                  " both join v" + std::to_string(a) + " and v" + std::to_string(b) +
                                  "; a polygon file cannot tell them apart");
  }
  std::vector<std::vector<Index>> polygons;
  std::vector<bool> traced(rs.dart_id_bound(), false);
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    if (!rs.has_dart(Dart{i}) || traced[i]) continue;
    std::vector<Index> polygon;
    const bool hole = i < extra.hole_dart.size() && extra.hole_dart[i];
    rs.for_each_dart_of_face(Dart{i}, [&](Dart d) {
      traced[d.value] = true;
      polygon.push_back(dense[rs.origin(d).value]);
    });
    if (!hole) polygons.push_back(std::move(polygon));
  }
  return polygons;
}

std::string polygon_mesh_problem(const RotationSystem& rs) {
  try {
    (void)export_polygons(rs, PolygonExport{});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (rs.isolated_vertex_count()) return "it has an isolated vertex (a point-sphere)";
  std::vector<bool> traced(rs.dart_id_bound(), false);
  std::vector<Index> seen;
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    if (!rs.has_dart(Dart{i}) || traced[i]) continue;
    seen.clear();
    rs.for_each_dart_of_face(Dart{i}, [&](Dart d) {
      traced[d.value] = true;
      seen.push_back(rs.origin(d).value);
    });
    if (seen.size() < 3)
      return "the face of dart " + to_string(Dart{i}) + " has " + std::to_string(seen.size()) +
             " sides";
    std::sort(seen.begin(), seen.end());
    if (std::adjacent_find(seen.begin(), seen.end()) != seen.end())
      return "the face of dart " + to_string(Dart{i}) + " passes a vertex twice";
  }
  return "";
}

namespace {

std::array<double, 3> position(const PolygonExport& extra, Index i) {
  return i < extra.positions.size() ? extra.positions[i] : std::array<double, 3>{0, 0, 0};
}

}  // namespace

namespace {

/// Appends one line per vertex: `prefix` x y z.
void append_vertices(std::string& out, const RotationSystem& rs, const PolygonExport& extra,
                     const char* prefix) {
  for (Index i = 0; i < rs.vertex_count(); ++i) {
    const auto p = position(extra, i);
    out += fmt::format("{}{} {} {}\n", prefix, p[0], p[1], p[2]);
  }
}

/// Appends one line per polygon: `prefix`, then the size (if `with_size`), then the indices
/// plus `base`.
void append_polygons(std::string& out, const std::vector<std::vector<Index>>& polygons,
                     const char* prefix, bool with_size, Index base) {
  for (const auto& poly : polygons) {
    out += prefix;
    if (with_size) out += std::to_string(poly.size());
    for (Index v : poly) out += " " + std::to_string(v + base);
    out += "\n";
  }
}

}  // namespace

std::string write_off(const RotationSystem& rs, const PolygonExport& extra) {
  const auto polygons = export_polygons(rs, extra);
  std::string out = fmt::format("OFF\n{} {} {}\n", rs.vertex_count(), polygons.size(), rs.edge_count());
  append_vertices(out, rs, extra, "");
  append_polygons(out, polygons, "", true, 0);
  return out;
}

std::string write_obj(const RotationSystem& rs, const PolygonExport& extra) {
  const auto polygons = export_polygons(rs, extra);
  std::string out = "# written by topofuzz\n";
  append_vertices(out, rs, extra, "v ");
  append_polygons(out, polygons, "f", false, 1);
  return out;
}

std::string write_ply(const RotationSystem& rs, const PolygonExport& extra) {
  const auto polygons = export_polygons(rs, extra);
  std::string out = fmt::format(
      "ply\nformat ascii 1.0\ncomment written by topofuzz\nelement vertex {}\nproperty double x\n"
      "property double y\nproperty double z\nelement face {}\nproperty list int int vertex_indices\n"
      "end_header\n",
      rs.vertex_count(), polygons.size());
  append_vertices(out, rs, extra, "");
  append_polygons(out, polygons, "", true, 0);
  return out;
}

}  // namespace topofuzz
