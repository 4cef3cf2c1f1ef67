#include "topofuzz/kernel/queries.hpp"

namespace topofuzz {

std::size_t count_faces(const RotationSystem& rs) {
  std::vector<bool> traced(rs.dart_id_bound(), false);
  std::size_t faces = rs.isolated_vertex_count();
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    const Dart start{i};
    if (traced[i] || !rs.has_dart(start)) continue;
    ++faces;
    rs.for_each_dart_of_face(start, [&](Dart d) { traced[d.value] = true; });
  }
  return faces;
}

std::vector<Index> component_labels(const RotationSystem& rs) {
  std::vector<Index> label(rs.vertex_id_bound(), kNoIndex);
  std::vector<VertexId> stack;
  Index next_label = 0;
  for (Index i = 0; i < rs.vertex_id_bound(); ++i) {
    if (!rs.has_vertex(VertexId{i}) || label[i] != kNoIndex) continue;
    label[i] = next_label;
    stack.push_back(VertexId{i});
    while (!stack.empty()) {
      VertexId v = stack.back();
      stack.pop_back();
      rs.for_each_dart_at(v, [&](Dart d) {
        VertexId w = rs.target(d);
        if (label[w.value] == kNoIndex) {
          label[w.value] = next_label;
          stack.push_back(w);
        }
      });
    }
    ++next_label;
  }
  return label;
}

std::size_t count_components(const RotationSystem& rs) {
  Index n = 0;
  for (Index l : component_labels(rs))
    if (l != kNoIndex && l + 1 > n) n = l + 1;
  return n;
}

std::size_t genus(const RotationSystem& rs) {
  // sum (2 - chi_c)/2 = C - chi/2 with chi = V - E + F.
  const auto chi = static_cast<long long>(rs.vertex_count()) -
                   static_cast<long long>(rs.edge_count()) +
                   static_cast<long long>(count_faces(rs));
  const auto c = static_cast<long long>(count_components(rs));
  return static_cast<std::size_t>(c - chi / 2);
}

}  // namespace topofuzz
