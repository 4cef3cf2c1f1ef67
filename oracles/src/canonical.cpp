#include "topofuzz/oracles/canonical.hpp"

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace topofuzz {

namespace {

/// Scratch space for coding one component from several roots.
struct Coder {
  const RotationSystem& rs;
  const HoleFlags& holes;
  std::vector<Index> label;  ///< per dart id: its label from the current root, or kNoIndex
  std::vector<Dart> order;   ///< darts in label order

  Coder(const RotationSystem& r, const HoleFlags& h)
      : rs(r), holes(h), label(r.dart_id_bound(), kNoIndex) {}

  Index label_of(Dart d) {
    Index& l = label[d.value];
    if (l == kNoIndex) {
      l = static_cast<Index>(order.size());
      order.push_back(d);
    }
    return l;
  }

  /// Codes the component from `root` into `out` (m darts). With `best` non-empty, stops as
  /// soon as the code exceeds it and returns +1; else returns -1 (smaller) or 0 (equal).
  int code_from(Dart root, std::size_t m, const std::vector<std::uint32_t>& best,
                std::vector<std::uint32_t>& out) {
    out.clear();
    out.push_back(static_cast<std::uint32_t>(m));
    order.clear();
    label_of(root);
    int cmp = best.empty() ? -1 : 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
      const Dart d = order[i];
      const std::uint32_t word[3] = {label_of(rs.next(d)), label_of(d.rev()),
                                     holes.is_hole(d) ? 1u : 0u};
      for (std::uint32_t w : word) {
        if (cmp == 0) {
          const std::uint32_t b = best[out.size()];
          if (w > b) {
            cmp = 1;
            break;
          }
          if (w < b) cmp = -1;
        }
        out.push_back(w);
      }
      if (cmp == 1) break;
    }
    for (Dart d : order) label[d.value] = kNoIndex;
    return cmp;
  }
};

/// The darts of the component of `root`, by a walk over next and rev.
std::vector<Dart> component_darts(const RotationSystem& rs, Dart root, std::vector<char>& seen) {
  std::vector<Dart> darts{root};
  seen[root.value] = 1;
  for (std::size_t i = 0; i < darts.size(); ++i)
    for (Dart n : {rs.next(darts[i]), darts[i].rev()})
      if (!seen[n.value]) {
        seen[n.value] = 1;
        darts.push_back(n);
      }
  return darts;
}

/// Replaces each colour by the rank of its key among the distinct keys (sorted), so colours
/// depend on the structure only; returns the number of colours.
template <class Key>
std::size_t rank_colours(const std::vector<Key>& keys, std::vector<std::uint32_t>& colour) {
  std::vector<std::uint32_t> idx(keys.size());
  std::iota(idx.begin(), idx.end(), 0u);
  std::sort(idx.begin(), idx.end(),
            [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
  std::uint32_t rank = 0;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    if (i > 0 && keys[idx[i - 1]] < keys[idx[i]]) ++rank;
    colour[idx[i]] = rank;
  }
  return idx.empty() ? 0 : rank + 1;
}

/// The roots worth coding: every dart of a small component; for a large one the darts of the
/// smallest class of a stable colour refinement (lowest colour among equally small classes).
std::vector<Dart> candidate_roots(const RotationSystem& rs, const HoleFlags& holes,
                                  const std::vector<Dart>& darts) {
  if (darts.size() <= kAllRootsUpTo) return darts;
  const std::size_t m = darts.size();
  std::vector<Index> local(rs.dart_id_bound(), kNoIndex);
  for (std::size_t i = 0; i < m; ++i) local[darts[i].value] = static_cast<Index>(i);
  std::vector<std::uint32_t> face_degree(m, 0);
  for (std::size_t i = 0; i < m; ++i) {
    if (face_degree[i] != 0) continue;
    const auto deg = static_cast<std::uint32_t>(rs.face_degree_by_tracing(darts[i]));
    rs.for_each_dart_of_face(darts[i], [&](Dart d) { face_degree[local[d.value]] = deg; });
  }
  std::vector<std::uint32_t> colour(m);
  {
    std::vector<std::array<std::uint32_t, 3>> keys(m);
    for (std::size_t i = 0; i < m; ++i)
      keys[i] = {static_cast<std::uint32_t>(rs.valence(rs.origin(darts[i]))), face_degree[i],
                 holes.is_hole(darts[i]) ? 1u : 0u};
    std::size_t classes = rank_colours(keys, colour);
    for (int round = 0; round < 64 && classes < m; ++round) {
      for (std::size_t i = 0; i < m; ++i)
        keys[i] = {colour[i], colour[local[rs.next(darts[i]).value]],
                   colour[local[darts[i].rev().value]]};
      const std::size_t refined = rank_colours(keys, colour);
      if (refined == classes) break;
      classes = refined;
    }
  }
  std::vector<std::uint32_t> size(m, 0);
  for (std::uint32_t c : colour) ++size[c];
  std::uint32_t pick = 0;
  for (std::uint32_t c = 0; c < m; ++c)
    if (size[c] != 0 && (size[pick] == 0 || size[c] < size[pick])) pick = c;
  std::vector<Dart> roots;
  for (std::size_t i = 0; i < m; ++i)
    if (colour[i] == pick) roots.push_back(darts[i]);
  return roots;
}

ComponentForm code_component(Coder& coder, const std::vector<Dart>& darts,
                             std::uint64_t* roots_tried) {
  ComponentForm best;
  std::vector<std::uint32_t> trial;
  for (Dart r : candidate_roots(coder.rs, coder.holes, darts)) {
    if (roots_tried) ++*roots_tried;
    const int cmp = coder.code_from(r, darts.size(), best.code, trial);
    if (cmp < 0) {
      best.code.swap(trial);
      best.automorphisms = 1;
    } else if (cmp == 0) {
      ++best.automorphisms;
    }
  }
  return best;
}

}  // namespace

ComponentForm canonical_component(const RotationSystem& rs, Dart root, const HoleFlags& holes) {
  if (!rs.has_dart(root)) throw std::invalid_argument("canonical_component: not a live dart");
  std::vector<char> seen(rs.dart_id_bound(), 0);
  Coder coder(rs, holes);
  return code_component(coder, component_darts(rs, root, seen), nullptr);
}

CanonicalForm canonical_form(const RotationSystem& rs, const HoleFlags& holes,
                             std::uint64_t* roots_tried) {
  CanonicalForm form;
  std::vector<char> seen(rs.dart_id_bound(), 0);
  Coder coder(rs, holes);
  for (Index v = 0; v < rs.vertex_id_bound(); ++v) {
    const VertexId vid{v};
    if (!rs.has_vertex(vid)) continue;
    if (rs.is_isolated(vid)) {
      form.components.push_back(ComponentForm{{0u}, 1});
      continue;
    }
    const Dart d = rs.first_dart(vid);
    if (seen[d.value]) continue;
    form.components.push_back(code_component(coder, component_darts(rs, d, seen), roots_tried));
  }
  std::sort(form.components.begin(), form.components.end());
  return form;
}

bool isomorphic(const RotationSystem& a, const RotationSystem& b, const HoleFlags& holes_a,
                const HoleFlags& holes_b) {
  if (a.vertex_count() != b.vertex_count() || a.edge_count() != b.edge_count()) return false;
  return canonical_form(a, holes_a) == canonical_form(b, holes_b);
}

std::string CanonicalForm::digest() const {
  // Two independent 64-bit streams over the words: FNV-1a on their bytes, and a multiply-
  // xorshift accumulator with the splitmix64 finaliser.
  std::uint64_t fnv = 14695981039346656037ull, mix = 0x243F6A8885A308D3ull;
  auto word = [&](std::uint32_t w) {
    for (int b = 0; b < 4; ++b) fnv = (fnv ^ ((w >> (8 * b)) & 0xFFu)) * 1099511628211ull;
    mix = (mix ^ w) * 0x9E3779B97F4A7C15ull;
    mix ^= mix >> 29;
  };
  word(static_cast<std::uint32_t>(components.size()));
  for (const ComponentForm& c : components) {
    word(static_cast<std::uint32_t>(c.code.size()));
    for (std::uint32_t w : c.code) word(w);
  }
  std::uint64_t z = mix + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  char hex[33];
  std::snprintf(hex, sizeof hex, "%016" PRIx64 "%016" PRIx64, fnv, z);
  return hex;
}

}  // namespace topofuzz
