#include "topofuzz/oracles/adjacency_model.hpp"

#include <algorithm>

namespace topofuzz::model {

namespace {
int key(End d) { return 2 * d.edge + (d.plus ? 0 : 1); }
}  // namespace

int AdjacencyModel::create_vertex() {
  data_.lists.emplace_back(std::vector<End>{});
  ++vertices_;
  return vertex_bound() - 1;
}

bool AdjacencyModel::has_vertex(int v) const {
  return v >= 0 && v < vertex_bound() && data_.lists[static_cast<std::size_t>(v)].has_value();
}

bool AdjacencyModel::has_edge(int e) const {
  return e >= 0 && e < edge_bound() && data_.ends[static_cast<std::size_t>(e)].first >= 0;
}

int AdjacencyModel::origin(End d) const {
  const auto& ends = data_.ends.at(static_cast<std::size_t>(d.edge));
  return d.plus ? ends.first : ends.second;
}

const std::vector<End>& AdjacencyModel::rotation(int v) const {
  return *data_.lists.at(static_cast<std::size_t>(v));
}

std::size_t AdjacencyModel::position(End d) const {
  const auto& list = rotation(origin(d));
  auto it = std::find(list.begin(), list.end(), d);
  return static_cast<std::size_t>(it - list.begin());
}

End AdjacencyModel::next(End d) const {
  const auto& list = rotation(origin(d));
  return list[(position(d) + 1) % list.size()];
}

void AdjacencyModel::delete_vertex(int v) {
  if (!has_vertex(v)) throw ModelError("no vertex " + std::to_string(v));
  if (!rotation(v).empty()) throw ModelError("vertex " + std::to_string(v) + " has edges");
  data_.lists[static_cast<std::size_t>(v)].reset();
  --vertices_;
}

void AdjacencyModel::check_gap(const Gap& g, const char* which) const {
  if (g.isolated) {
    if (!has_vertex(g.vertex))
      throw ModelError(std::string(which) + ": no vertex " + std::to_string(g.vertex));
    if (!rotation(g.vertex).empty())
      throw ModelError(std::string(which) + ": vertex " + std::to_string(g.vertex) +
                       " is not isolated");
  } else if (!has_edge(g.after.edge)) {
    throw ModelError(std::string(which) + ": no edge " + std::to_string(g.after.edge));
  }
}

int AdjacencyModel::insert_edge(Gap a, Gap b) {
  check_gap(a, "first corner");
  check_gap(b, "second corner");
  const int e = edge_bound();
  const End first{e, true}, second{e, false};
  const int u = a.isolated ? a.vertex : origin(a.after);
  const int w = b.isolated ? b.vertex : origin(b.after);
  data_.ends.emplace_back(u, w);
  auto insert_after = [&](int v, const Gap& g, End item) {
    auto& list = list_of(v);
    if (g.isolated && list.empty()) {
      list.push_back(item);
      return;
    }
    std::size_t at = g.isolated ? list.size() - 1 : position(g.after);
    list.insert(list.begin() + static_cast<std::ptrdiff_t>(at + 1), item);
  };
  insert_after(u, a, first);
  if (a == b)  // same gap: the second end follows the first
    insert_after(w, Gap{false, -1, first}, second);
  else
    insert_after(w, b, second);
  ++edges_;
  return e;
}

void AdjacencyModel::delete_edge(int e) {
  if (!has_edge(e)) throw ModelError("no edge " + std::to_string(e));
  for (End d : {End{e, true}, End{e, false}}) {
    auto& list = list_of(origin(d));
    list.erase(std::find(list.begin(), list.end(), d));
  }
  data_.ends[static_cast<std::size_t>(e)] = {-1, -1};
  --edges_;
}

std::vector<std::vector<End>> AdjacencyModel::faces(std::vector<int>* point_spheres) const {
  std::vector<std::vector<End>> result;
  std::vector<bool> seen(static_cast<std::size_t>(2 * edge_bound()), false);
  // next() of every directed edge, read off the lists in one pass (next() alone searches the
  // list: O(valence) a step); an end no list holds at its place keeps edge -1 and falls back
  // to next()
  std::vector<End> after(static_cast<std::size_t>(2 * edge_bound()), End{-1, true});
  for (const auto& list : data_.lists) {
    if (!list) continue;
    for (std::size_t i = 0; i < list->size(); ++i) {
      const End d = (*list)[i];
      if (d.edge >= 0 && d.edge < edge_bound())
        after[static_cast<std::size_t>(key(d))] = (*list)[(i + 1) % list->size()];
    }
  }
  for (int e = 0; e < edge_bound(); ++e) {
    if (!has_edge(e)) continue;
    for (End start : {End{e, true}, End{e, false}}) {
      if (seen[static_cast<std::size_t>(key(start))]) continue;
      std::vector<End> walk;
      End d = start;
      do {  // the face successor of d is the directed edge after its reverse
        seen[static_cast<std::size_t>(key(d))] = true;
        walk.push_back(d);
        const End rev{d.edge, !d.plus};
        const End a = after[static_cast<std::size_t>(key(rev))];
        d = a.edge >= 0 ? a : next(rev);
      } while (!(d == start));
      result.push_back(std::move(walk));
    }
  }
  for (int v = 0; v < vertex_bound(); ++v)
    if (has_vertex(v) && rotation(v).empty()) {
      result.emplace_back();
      if (point_spheres) point_spheres->push_back(v);
    }
  return result;
}

int AdjacencyModel::face_count() const { return static_cast<int>(faces().size()); }

int AdjacencyModel::component_count() const {
  std::vector<int> parent(static_cast<std::size_t>(vertex_bound()));
  for (int v = 0; v < vertex_bound(); ++v) parent[static_cast<std::size_t>(v)] = v;
  auto find = [&](int v) {
    while (parent[static_cast<std::size_t>(v)] != v)
      v = parent[static_cast<std::size_t>(v)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
    return v;
  };
  for (int e = 0; e < edge_bound(); ++e)
    if (has_edge(e)) parent[static_cast<std::size_t>(find(origin({e, true})))] = find(origin({e, false}));
  int c = 0;
  for (int v = 0; v < vertex_bound(); ++v)
    if (has_vertex(v) && find(v) == v) ++c;
  return c;
}

AdjacencyModel::Renumbering AdjacencyModel::compact() {
  Renumbering r;
  r.vertex.assign(data_.lists.size(), -1);
  r.edge.assign(data_.ends.size(), -1);
  int next_vertex = 0, next_edge = 0;
  for (std::size_t v = 0; v < data_.lists.size(); ++v)
    if (data_.lists[v].has_value()) r.vertex[v] = next_vertex++;
  for (std::size_t e = 0; e < data_.ends.size(); ++e)
    if (data_.ends[e].first != -1) r.edge[e] = next_edge++;
  AdjacencyLists renumbered;
  for (const std::optional<std::vector<End>>& list : data_.lists) {
    if (!list) continue;
    std::vector<End> moved;
    for (const End& d : *list)
      moved.push_back(End{r.edge[static_cast<std::size_t>(d.edge)], d.plus});
    renumbered.lists.emplace_back(std::move(moved));
  }
  for (const auto& [a, b] : data_.ends)
    if (a != -1)
      renumbered.ends.emplace_back(r.vertex[static_cast<std::size_t>(a)],
                                   r.vertex[static_cast<std::size_t>(b)]);
  data_ = std::move(renumbered);
  return r;
}

}  // namespace topofuzz::model
