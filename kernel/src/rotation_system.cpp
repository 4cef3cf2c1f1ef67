#include "topofuzz/kernel/rotation_system.hpp"

#include <algorithm>
#include <limits>

#include "topofuzz/kernel/detail/reserve.hpp"

namespace topofuzz {

namespace {
// Written with append: g++ 12 warns falsely (-Wrestrict, PR 105329) on "x" + std::string.
std::string prefixed(char prefix, Index value) {
  std::string s(1, prefix);
  s.append(value == kNoIndex ? std::string("?") : std::to_string(value));
  return s;
}
}  // namespace

std::string to_string(VertexId v) { return prefixed('v', v.value); }
std::string to_string(EdgeId e) { return prefixed('e', e.value); }
std::string to_string(FaceId f) { return prefixed('f', f.value); }
std::string to_string(Dart d) {
  if (!d.valid()) return "?";
  return std::to_string(d.edge().value) + (d.is_plus() ? "+" : "-");
}
std::string to_string(Corner c) {
  return c.is_vertex() ? to_string(c.vertex()) : to_string(c.dart());
}

std::string_view error_code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::no_such_vertex: return "no_such_vertex";
    case ErrorCode::vertex_deleted: return "vertex_deleted";
    case ErrorCode::no_such_edge: return "no_such_edge";
    case ErrorCode::edge_deleted: return "edge_deleted";
    case ErrorCode::vertex_not_isolated: return "vertex_not_isolated";
    case ErrorCode::corner_not_isolated: return "corner_not_isolated";
    case ErrorCode::id_space_exhausted: return "id_space_exhausted";
    case ErrorCode::precondition_failed: return "precondition_failed";
  }
  return "unknown_error";
}

std::optional<ErrorCode> RotationSystem::check_vertex(VertexId v) const noexcept {
  if (!v.valid() || v.value >= first_.size()) return ErrorCode::no_such_vertex;
  if (first_[v.value] == kDeadVertex) return ErrorCode::vertex_deleted;
  return std::nullopt;
}

std::optional<ErrorCode> RotationSystem::check_edge(EdgeId e) const noexcept {
  if (!e.valid() || e.value >= edge_id_bound()) return ErrorCode::no_such_edge;
  if (origin_[2 * std::size_t{e.value}] == kNoIndex) return ErrorCode::edge_deleted;
  return std::nullopt;
}

std::optional<ErrorCode> RotationSystem::check_dart(Dart d) const noexcept {
  if (!d.valid() || d.value >= next_.size()) return ErrorCode::no_such_edge;
  if (origin_[d.value] == kNoIndex) return ErrorCode::edge_deleted;
  return std::nullopt;
}

std::optional<ErrorCode> RotationSystem::check_corner(Corner c) const noexcept {
  if (!c.is_vertex()) return check_dart(c.dart());
  if (auto bad = check_vertex(c.vertex())) return bad;
  if (!is_isolated(c.vertex()) && !TOPOFUZZ_MUTANT(14)) return ErrorCode::corner_not_isolated;
  return std::nullopt;
}

void RotationSystem::fail_vertex(VertexId v) const {
  const auto bad = check_vertex(v);
  throw TopologyError(*bad, *bad == ErrorCode::no_such_vertex
                                ? "vertex " + to_string(v) + " does not exist"
                                : "vertex " + to_string(v) + " was deleted");
}

void RotationSystem::fail_edge(EdgeId e) const {
  const auto bad = check_edge(e);
  throw TopologyError(*bad, *bad == ErrorCode::no_such_edge
                                ? "edge " + std::to_string(e.value) + " does not exist"
                                : "edge " + std::to_string(e.value) + " was deleted");
}

void RotationSystem::fail_dart(Dart d) const {
  const auto bad = check_dart(d);
  throw TopologyError(*bad, *bad == ErrorCode::no_such_edge
                                ? "dart " + to_string(d) + " does not exist (no such edge)"
                                : "dart " + to_string(d) + " belongs to a deleted edge");
}

void RotationSystem::require_isolated_corner(Corner c) const {
  require_vertex(c.vertex());
  if (check_corner(c))
    throw TopologyError(ErrorCode::corner_not_isolated,
                        "corner " + to_string(c.vertex()) +
                            " names a vertex that has darts; "
                            "name the corner by the dart before it instead");
}

RotationSystem RotationSystem::from_arrays(Index vertex_count, std::vector<Index> origin,
                                           std::vector<Index> next) {
  const std::size_t n = next.size();
  auto bad = [](const std::string& msg) { throw std::invalid_argument("bulk build: " + msg); };
  if (origin.size() != n || n % 2 != 0) bad("origin and next must cover both darts of every edge");
  if (vertex_count >= kDeadVertex || n >= kNoIndex) bad("too many vertices or darts");
  RotationSystem rs;
  rs.first_.assign(vertex_count, kNoDartAtVertex);
  rs.valence_.assign(vertex_count, 0);
  rs.next_ = std::move(next);
  rs.origin_ = std::move(origin);
  const auto& nx = rs.next_;
  const auto& org = rs.origin_;
  rs.prev_.assign(n, kNoIndex);
  for (std::size_t d = 0; d < n; ++d) {
    if (org[d] >= vertex_count)
      bad("dart " + to_string(Dart{static_cast<Index>(d)}) + " leaves a missing vertex");
    if (nx[d] >= n || rs.prev_[nx[d]] != kNoIndex)
      bad("next is not a permutation at dart " + to_string(Dart{static_cast<Index>(d)}));
    if (org[nx[d]] != org[d])
      bad("next(" + to_string(Dart{static_cast<Index>(d)}) + ") leaves another vertex");
    rs.prev_[nx[d]] = static_cast<Index>(d);
    if (rs.first_[org[d]] == kNoDartAtVertex) rs.first_[org[d]] = static_cast<Index>(d);
    ++rs.valence_[org[d]];
  }
  for (Index v = 0; v < vertex_count; ++v) {
    if (rs.first_[v] == kNoDartAtVertex) continue;
    std::size_t cycle = 0;
    Index d = rs.first_[v];
    do {
      ++cycle;
      d = nx[d];
    } while (d != rs.first_[v]);
    if (cycle != rs.valence_[v])
      bad("the darts at v" + std::to_string(v) + " form more than one cycle (" +
          std::to_string(cycle) + " of " + std::to_string(rs.valence_[v]) + ")");
  }
  rs.live_vertices_ = vertex_count;
  rs.live_edges_ = n / 2;
  rs.isolated_vertices_ =
      static_cast<std::size_t>(std::count(rs.first_.begin(), rs.first_.end(), kNoDartAtVertex));
  return rs;
}

std::size_t RotationSystem::face_degree_by_tracing(Dart d) const {
  std::size_t n = 0;
  for_each_dart_of_face(d, [&](Dart) { ++n; });
  return n;
}

void RotationSystem::grow_vertices() {
  if (first_.size() >= kDeadVertex)
    throw TopologyError(ErrorCode::id_space_exhausted, "no more vertex ids");
  detail::reserve_more(first_, 1);
  detail::reserve_more(valence_, 1);
}

VertexId RotationSystem::add_vertex() noexcept {
  VertexId v{static_cast<Index>(first_.size())};
  first_.push_back(kNoDartAtVertex);  // capacity reserved: cannot throw
  valence_.push_back(0);
  ++live_vertices_;
  ++isolated_vertices_;
  return v;
}

void RotationSystem::remove_vertex(VertexId v) noexcept {
  first_[v.value] = kDeadVertex;
  if (!TOPOFUZZ_MUTANT(11)) --live_vertices_;
  if (!TOPOFUZZ_MUTANT(74)) --isolated_vertices_;
}

void RotationSystem::grow_edges() {
  if (edge_ids_exhausted()) throw TopologyError(ErrorCode::id_space_exhausted, "no more edge ids");
  detail::reserve_more(next_, 2);
  detail::reserve_more(prev_, 2);
  detail::reserve_more(origin_, 2);
}

void RotationSystem::link_after(Dart d, Dart after, VertexId at) noexcept {
  origin_[d.value] = at.value;
  if (!after.valid()) {  // at was isolated: d becomes its only dart
    next_[d.value] = prev_[d.value] = d.value;
    first_[at.value] = d.value;
    if (!TOPOFUZZ_MUTANT(4)) --isolated_vertices_;
  } else {
    const Index a = TOPOFUZZ_MUTANT(3) ? next_[after.value] : after.value;
    Index succ = next_[a];
    next_[a] = d.value;
    prev_[d.value] = a;
    next_[d.value] = succ;
    if (!TOPOFUZZ_MUTANT(2)) prev_[succ] = d.value;
  }
  ++valence_[at.value];
}

EdgeId RotationSystem::add_edge(Corner c1, Corner c2) noexcept {
  EdgeId e{edge_id_bound()};
  for (int i = 0; i < 2; ++i) {  // capacity reserved: cannot throw
    next_.push_back(kNoIndex);
    prev_.push_back(kNoIndex);
    origin_.push_back(kNoIndex);
  }
  const Dart plus = Dart::plus(e), minus = Dart::minus(e);
  const VertexId u = corner_vertex(c1), w = corner_vertex(c2);
  link_after(plus, c1.dart(), u);
  // Same gap (same dart, or the same isolated vertex): k- goes right after k+.
  Dart after2 = (c1 == c2 && !TOPOFUZZ_MUTANT(1)) ? plus : c2.dart();
  if (TOPOFUZZ_MUTANT(8) && u == w && c1 != c2 && !c1.is_vertex()) after2 = c1.dart();
  link_after(minus, after2, w);
  if (TOPOFUZZ_MUTANT(81) && c1 == c2 && c1.is_vertex()) --isolated_vertices_;
  ++live_edges_;
  return e;
}

void RotationSystem::unlink(Dart d) noexcept {
  const Index v = origin_[d.value];
  if (next_[d.value] == d.value) {
    if (!TOPOFUZZ_MUTANT(6)) {
      first_[v] = kNoDartAtVertex;
      if (!TOPOFUZZ_MUTANT(75) || d.is_plus()) ++isolated_vertices_;
    }
  } else {
    if (first_[v] == d.value && !TOPOFUZZ_MUTANT(5)) first_[v] = next_[d.value];
    next_[prev_[d.value]] = next_[d.value];
    if (!TOPOFUZZ_MUTANT(76)) prev_[next_[d.value]] = prev_[d.value];
  }
  if (!TOPOFUZZ_MUTANT(7)) --valence_[v];
  next_[d.value] = prev_[d.value] = origin_[d.value] = kNoIndex;
}

void RotationSystem::remove_edge(EdgeId e) noexcept {
  unlink(Dart::plus(e));
  if (!TOPOFUZZ_MUTANT(9)) unlink(Dart::minus(e));
  if (!TOPOFUZZ_MUTANT(10)) --live_edges_;
}

Renaming RotationSystem::plan_compaction() const {
  Renaming r;
  r.vertex.assign(first_.size(), kNoIndex);
  r.edge.assign(edge_id_bound(), kNoIndex);
  Index next_id = 0;
  for (Index v = 0; v < first_.size(); ++v)
    if (first_[v] != kDeadVertex) r.vertex[v] = next_id++;
  next_id = 0;
  for (Index e = 0; e < edge_id_bound(); ++e)
    if (origin_[2 * std::size_t{e}] != kNoIndex) r.edge[e] = next_id++;
  return r;
}

void RotationSystem::apply_compaction(const Renaming& r) noexcept {
  const auto dart = [&](Index d) {
    return d == kNoIndex ? kNoIndex : 2 * r.edge[d >> 1] + (d & 1);
  };
  // Ids only move down (a new id is a rank among the old ones), so one forward pass moves
  // every entry after it has been read.
  for (Index v = 0; v < first_.size(); ++v) {
    const Index nv = r.vertex[v];
    if (nv == kNoIndex) continue;
    first_[nv] = first_[v] == kNoDartAtVertex || TOPOFUZZ_MUTANT(83) ? first_[v] : dart(first_[v]);
    valence_[nv] = valence_[v];
  }
  first_.resize(live_vertices_);
  valence_.resize(live_vertices_);
  for (Index e = 0; e < edge_id_bound(); ++e) {
    const Index ne = r.edge[e];
    if (ne == kNoIndex) continue;
    for (Index side = 0; side < 2; ++side) {
      const Index od = 2 * e + side, nd = 2 * ne + side;
      next_[nd] = dart(next_[od]);
      prev_[nd] = TOPOFUZZ_MUTANT(82) ? prev_[od] : dart(prev_[od]);
      origin_[nd] = r.vertex[origin_[od]];
    }
  }
  next_.resize(2 * live_edges_);
  prev_.resize(2 * live_edges_);
  origin_.resize(2 * live_edges_);
}

}  // namespace topofuzz
