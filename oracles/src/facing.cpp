#include "topofuzz/oracles/facing.hpp"

#include <algorithm>

namespace topofuzz {

std::string to_string(const CanonicalFace& f) {
  if (f.darts.empty()) return "point-sphere of v" + std::to_string(f.point_sphere);
  std::string s = "(";
  for (std::size_t i = 0; i < f.darts.size(); ++i) {
    if (i) s += ' ';
    s += to_string(Dart{f.darts[i]});
  }
  return s + ")";
}

CanonicalFace canonical(std::vector<Index> darts) {
  auto smallest = std::min_element(darts.begin(), darts.end());
  std::rotate(darts.begin(), smallest, darts.end());
  return CanonicalFace{std::move(darts), kNoIndex};
}

FaceSet facing(const RotationSystem& rs) {
  FaceSet faces;
  // 1. a face with a degenerate boundary for every isolated vertex
  for (Index i = 0; i < rs.vertex_id_bound(); ++i)
    if (rs.has_vertex(VertexId{i}) && rs.is_isolated(VertexId{i}))
      faces.push_back(CanonicalFace{{}, i});
  // 2. FaceTrace from every directed edge not traced yet
  std::vector<bool> traced(rs.dart_id_bound(), false);
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    if (traced[i] || !rs.has_dart(Dart{i})) continue;
    std::vector<Index> walk;
    Dart d{i};
    do {
      traced[d.value] = true;
      walk.push_back(d.value);
      d = rs.next(d.rev());  // the directed edge after the reverse, at its origin
    } while (d != Dart{i} && walk.size() <= rs.dart_count());
    faces.push_back(canonical(std::move(walk)));
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

FaceSet model_faces(const model::AdjacencyModel& m) {
  std::vector<int> spheres;
  auto walks = m.faces(&spheres);
  FaceSet faces;
  std::size_t sphere = 0;
  for (auto& walk : walks) {
    if (walk.empty()) {
      faces.push_back(CanonicalFace{{}, static_cast<Index>(spheres[sphere++])});
      continue;
    }
    std::vector<Index> darts;
    for (auto d : walk) darts.push_back(static_cast<Index>(2 * d.edge + (d.plus ? 0 : 1)));
    faces.push_back(canonical(std::move(darts)));
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

Verdict compare_faces(const FaceSet& expected, const FaceSet& actual, const std::string& oracle,
                      const std::string& expected_name, const std::string& actual_name) {
  std::vector<CanonicalFace> missing, extra;
  std::set_difference(expected.begin(), expected.end(), actual.begin(), actual.end(),
                      std::back_inserter(missing));
  std::set_difference(actual.begin(), actual.end(), expected.begin(), expected.end(),
                      std::back_inserter(extra));
  if (missing.empty() && extra.empty()) return std::nullopt;
  std::string msg = expected_name + " has " + std::to_string(expected.size()) + " faces, " +
                    actual_name + " " + std::to_string(actual.size());
  if (!missing.empty()) msg += "; only in " + expected_name + ": " + to_string(missing.front());
  if (!extra.empty()) msg += "; only in " + actual_name + ": " + to_string(extra.front());
  return violated(oracle, "same_faces", msg);
}

}  // namespace topofuzz
