#include "topofuzz/formats/repair.hpp"

#include <optional>
#include <set>

namespace topofuzz {

namespace {

/// A face edge u->w with the face corners at both ends: {prev, u, w} and {u, w, after}.
struct FaceEdge {
  Index prev, u, w, after;
};

class Reader {
 public:
  explicit Reader(Index n) {
    for (Index i = 0; i < n; ++i) record(Op::create_vertex());
  }

  /// Tries to insert `fe`; returns false when it must wait. `force` takes tagged corners.
  bool try_insert(const FaceEdge& fe, bool force) {
    const auto c1 = corner(fe.u, fe.prev, /*match_entering=*/true, force);
    const auto c2 = corner(fe.w, fe.after, /*match_entering=*/false, force);
    if (!c1 || !c2) return false;
    record(Op::insert_edge(*c1, *c2));
    edges_.insert(std::minmax(fe.u, fe.w));
    return true;
  }

  [[nodiscard]] bool has_edge(Index a, Index b) const { return edges_.count(std::minmax(a, b)) > 0; }
  Script take() { return std::move(script_); }

 private:
  void record(const Op& op) {
    apply_op(mesh_, op);
    script_.push_back(op);
  }

  /// The corner at `v` to use: the only one, a matching one, or (forced) the tagged one.
  /// A gap after dart d is walked x -> v -> y with x = target(d), y = target(next(d)).
  /// At the tail of the new edge the face enters v from `other`; at its head it leaves to
  /// `other`.
  std::optional<Corner> corner(Index v, Index other, bool match_entering, bool force) const {
    const RotationSystem& rs = mesh_.rotations();
    const VertexId vid{v};
    if (rs.is_isolated(vid)) return Corner::at_vertex(vid);
    if (rs.valence(vid) == 1) return Corner::after(rs.first_dart(vid));
    std::optional<Corner> found;
    rs.for_each_dart_at(vid, [&](Dart d) {
      if (found) return;
      const Index x = rs.target(d).value, y = rs.target(rs.next(d)).value;
      if (match_entering ? x == other : y == other) found = Corner::after(d);
    });
    if (found || !force) return found;
    return Corner::after(oldest_dart(vid));
  }

  Dart oldest_dart(VertexId v) const {
    Dart best;
    mesh_.rotations().for_each_dart_at(v, [&](Dart d) {
      if (!best.valid() || d.value < best.value) best = d;
    });
    return best;
  }

  ImplicitMesh mesh_;
  Script script_;
  std::set<std::pair<Index, Index>> edges_;
};

}  // namespace

RepairResult repair_soup(const Soup& soup) {
  RepairResult r;
  const auto n = static_cast<Index>(soup.positions.size());
  Reader reader(n);
  // Step 2: the edges of every face, each with its two corners.
  std::vector<FaceEdge> pending;
  for (const auto& face : soup.faces) {
    bool ok = !face.empty();
    for (long long i : face) ok = ok && i >= 0 && i < static_cast<long long>(n);
    if (!ok) {
      ++r.bad_faces;
      continue;
    }
    const std::size_t k = face.size();
    for (std::size_t i = 0; i < k; ++i) {
      const auto at = [&](std::size_t j) { return static_cast<Index>(face[j % k]); };
      pending.push_back(FaceEdge{at(i + k - 1), at(i), at(i + 1), at(i + 2)});
    }
  }
  // Step 3: insert, postponing edges whose corners cannot be matched yet.
  bool force_next = false;
  while (!pending.empty()) {
    ++r.passes;
    std::vector<FaceEdge> later;
    bool progress = false;
    for (std::size_t i = 0; i < pending.size(); ++i) {
      const FaceEdge& fe = pending[i];
      if (fe.u == fe.w) {
        ++r.loops;
        continue;
      }
      if (reader.has_edge(fe.u, fe.w)) {
        ++r.duplicates;
        continue;
      }
      const bool force = force_next && !progress && later.empty();
      if (reader.try_insert(fe, force)) {
        ++r.inserted;
        if (force) ++r.forced;
        progress = true;
      } else {
        later.push_back(fe);
      }
    }
    r.postponed += later.size();
    // two passes in a row without progress: force the first postponed edge next time
    force_next = !progress;
    pending = std::move(later);
  }
  r.script = reader.take();
  return r;
}

}  // namespace topofuzz
