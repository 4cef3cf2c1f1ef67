#include "topofuzz/oracles/compaction.hpp"

#include <string>

namespace topofuzz {

namespace {

/// The first id where the kernel's and the model's renumbering differ, or -1.
long long first_difference(const std::vector<Index>& kernel, const std::vector<int>& model) {
  const std::size_t n = std::max(kernel.size(), model.size());
  for (std::size_t i = 0; i < n; ++i) {
    const long long k = i >= kernel.size()      ? -3
                        : kernel[i] == kNoIndex ? -1
                                                : static_cast<long long>(kernel[i]);
    const long long m = i < model.size() ? model[i] : -2;
    if (k != m) return static_cast<long long>(i);
  }
  return -1;
}

std::string id_text(const std::vector<Index>& ids, long long i) {
  const std::size_t at = static_cast<std::size_t>(i);
  if (at >= ids.size()) return "no entry";
  return ids[at] == kNoIndex ? "dead" : std::to_string(ids[at]);
}

std::string id_text(const std::vector<int>& ids, long long i) {
  const std::size_t at = static_cast<std::size_t>(i);
  if (at >= ids.size()) return "no entry";
  return ids[at] < 0 ? "dead" : std::to_string(ids[at]);
}

}  // namespace

Verdict check_compaction(const Renaming& kernel, const model::AdjacencyModel::Renumbering& model,
                         const RotationSystem& after) {
  if (const long long v = first_difference(kernel.vertex, model.vertex); v >= 0)
    if (auto x = violated("compaction", "same_renaming",
                    "compact() renumbers vertex v" + std::to_string(v) + " to " +
                        id_text(kernel.vertex, v) + " in the kernel, to " +
                        id_text(model.vertex, v) + " in the adjacency model"))
      return x;
  if (const long long e = first_difference(kernel.edge, model.edge); e >= 0)
    if (auto x = violated("compaction", "same_renaming",
                    "compact() renumbers edge " + std::to_string(e) + " to " +
                        id_text(kernel.edge, e) + " in the kernel, to " + id_text(model.edge, e) +
                        " in the adjacency model"))
      return x;
  if (after.vertex_id_bound() != after.vertex_count() || after.edge_id_bound() != after.edge_count())
    return violated("compaction", "dense_ids",
                    "after compact() the id bounds are " + std::to_string(after.vertex_id_bound()) +
                        " vertices and " + std::to_string(after.edge_id_bound()) + " edges for " +
                        std::to_string(after.vertex_count()) + " and " +
                        std::to_string(after.edge_count()) + " live ones");
  return std::nullopt;
}

}  // namespace topofuzz
