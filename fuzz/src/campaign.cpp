#include "topofuzz/fuzz/campaign.hpp"

#include <chrono>
#include <random>

#include "topofuzz/oracles/checked_mesh.hpp"

namespace topofuzz::gen {

namespace {

std::vector<Corner> corners_of(const RotationSystem& rs) {
  std::vector<Corner> out;
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.is_isolated(VertexId{v})) out.push_back(Corner::at_vertex(VertexId{v}));
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d})) out.push_back(Corner::after(Dart{d}));
  return out;
}

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

namespace {

/// An operator the kernel must reject on `rs`, or nullopt when `rs` offers none of that kind.
std::optional<Op> invalid_op(const Choice& c, const RotationSystem& rs) {
  std::vector<VertexId> busy;
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.has_vertex(VertexId{v}) && !rs.is_isolated(VertexId{v})) busy.push_back(VertexId{v});
  switch (c.first % 4) {
    case 0:
      if (!busy.empty()) return Op::delete_vertex(busy[c.second % busy.size()]);
      break;
    case 1:
      if (!busy.empty()) {
        const Corner bad = Corner::at_vertex(busy[c.second % busy.size()]);
        return Op::insert_edge(bad, bad);
      }
      break;
    case 2: return Op::delete_edge(EdgeId{rs.edge_id_bound() + c.second % 3});
    default:
      for (Index e = 0; e < rs.edge_id_bound(); ++e)
        if (!rs.has_edge(EdgeId{e})) return Op::delete_edge(EdgeId{e});
  }
  return std::nullopt;
}

}  // namespace

Op decode(const Choice& c, const RotationSystem& rs, const CampaignOptions& o, bool* must_reject) {
  if (must_reject) *must_reject = false;
  if (c.invalid % 16 == 15)
    if (auto op = invalid_op(c, rs)) {
      if (must_reject) *must_reject = true;
      return *op;
    }
  const OperatorMix& w = o.mix;
  const unsigned total =
      std::max(1u, w.create_vertex + w.delete_vertex + w.insert_edge + w.delete_edge);
  unsigned k = c.kind % total;
  enum { create, remove_vertex, insert, remove_edge } what = create;
  if (k < w.create_vertex)
    what = create;
  else if ((k -= w.create_vertex) < w.delete_vertex)
    what = remove_vertex;
  else if ((k -= w.delete_vertex) < w.insert_edge)
    what = insert;
  else
    what = remove_edge;

  const std::vector<Corner> corners = corners_of(rs);
  auto edges = [&] {
    std::vector<EdgeId> es;
    for (Index e = 0; e < rs.edge_id_bound(); ++e)
      if (rs.has_edge(EdgeId{e})) es.push_back(EdgeId{e});
    return es;
  };
  if (what == create && rs.vertex_count() < o.max_vertices) return Op::create_vertex();
  if (what == remove_vertex) {
    std::vector<VertexId> isolated;
    for (Index v = 0; v < rs.vertex_id_bound(); ++v)
      if (rs.is_isolated(VertexId{v})) isolated.push_back(VertexId{v});
    if (!isolated.empty()) return Op::delete_vertex(isolated[c.first % isolated.size()]);
  }
  if ((what == remove_edge || rs.edge_count() >= o.max_edges) && rs.edge_count() > 0) {
    const auto es = edges();
    return Op::delete_edge(es[c.first % es.size()]);
  }
  if (corners.empty()) return Op::create_vertex();
  const Corner c1 = corners[c.first % corners.size()];
  const CornerMix& cm = o.corners;
  const unsigned ways = std::max(1u, cm.same_gap + cm.same_face + cm.any);
  const unsigned how = c.how % ways;
  if (how < cm.same_gap) return Op::insert_edge(c1, c1);
  if (how < cm.same_gap + cm.same_face && !c1.is_vertex()) {
    Dart x = rs.next(c1.dart());
    for (int s = c.steps % 16; s > 0; --s) x = rs.phi(x);
    return Op::insert_edge(c1, Corner::after(rs.prev(x)));
  }
  return Op::insert_edge(c1, corners[c.second % corners.size()]);
}

Script decode_all(const std::vector<Choice>& choices, const CampaignOptions& o) {
  ImplicitMesh m;
  Script s;
  for (const Choice& c : choices) {
    bool reject = false;
    s.push_back(decode(c, m.rotations(), o, &reject));
    try {
      apply_op(m, s.back());
    } catch (const TopologyError&) {
      // a statement meant to be rejected stays in the reproducer
    }
  }
  return s;
}

namespace {

/// True when two face-storing policies name the same face for every dart and vertex (they
/// follow the same identity rules).
template <class A, class B>
bool same_face_ids(const RotationSystem& rs, const A& a, const B& b) {
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d}) && a.face_of(Dart{d}) != b.face_of(Dart{d})) return false;
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (a.point_sphere_face(VertexId{v}) != b.point_sphere_face(VertexId{v})) return false;
  return a.face_count() == b.face_count();
}

}  // namespace

std::optional<Failure> run_choices(const std::vector<Choice>& choices, const CampaignOptions& o) {
  auto wants = [&](const char* p) {
    return std::find(o.policies.begin(), o.policies.end(), p) != o.policies.end();
  };
  std::optional<CheckedMesh<ImplicitFaces>> a;
  std::optional<CheckedMesh<LinearFaces>> b;
  std::optional<CheckedMesh<BalancedFaces>> c;
  std::optional<CheckedMesh<HybridFaces4>> h;
  if (wants("implicit")) a.emplace();
  if (wants("linear")) b.emplace();
  if (wants("balanced")) c.emplace();
  if (wants("hybrid")) h.emplace();
  for (std::size_t i = 0; i < choices.size(); ++i) {
    const RotationSystem& rs = a   ? a->mesh().rotations()
                               : b ? b->mesh().rotations()
                               : c ? c->mesh().rotations()
                                   : h->mesh().rotations();
    bool must_reject = false;
    const Op op = decode(choices[i], rs, o, &must_reject);
    // CheckedMesh checks that the model gives the same verdict and that a rejection changes
    // nothing; here each policy must reject exactly the operators meant to be rejected.
    auto run = [&](auto& checked) -> std::optional<Failure> {
      try {
        apply_op(checked, op);
        if (must_reject)
          return Failure{i, "lockstep/rejects_invalid",
                         to_string(op) + " was accepted but must be rejected"};
      } catch (const TopologyError& e) {
        if (!must_reject)
          return Failure{i, "decoder/valid_operator", to_string(op) + " was rejected: " + e.what()};
      }
      return std::nullopt;
    };
    try {
      if (a)
        if (auto f = run(*a)) return f;
      if (b)
        if (auto f = run(*b)) return f;
      if (c)
        if (auto f = run(*c)) return f;
      if (h)
        if (auto f = run(*h)) return f;
    } catch (const OracleFailure& f) {
      return Failure{i, f.violation().oracle + "/" + f.violation().rule, f.violation().message};
    }
    const auto snap = snapshot(rs);
    auto differs = [&](const auto& m) { return !(snapshot(m->mesh().rotations()) == snap); };
    if ((b && differs(b)) || (c && differs(c)) || (h && differs(h)))
      return Failure{i, "lockstep/same_policies",
                     "the policies' rotations disagree after " + to_string(op)};
    const RotationSystem& now = b ? b->mesh().rotations() : rs;
    if (b && c && !same_face_ids(now, b->mesh().faces(), c->mesh().faces()))
      return Failure{i, "lockstep/same_face_ids",
                     "linear and balanced name faces differently after " + to_string(op)};
    if (b && h && !same_face_ids(now, b->mesh().faces(), h->mesh().faces()))
      return Failure{i, "lockstep/same_face_ids",
                     "linear and hybrid name faces differently after " + to_string(op)};
  }
  return std::nullopt;
}

std::vector<Choice> shrink(std::vector<Choice> c,
                           const std::function<bool(const std::vector<Choice>&)>& fails) {
  // 1. delta debugging over statements
  std::size_t n = 2;
  while (c.size() >= 2) {
    const std::size_t chunk = (c.size() + n - 1) / n;
    bool reduced = false;
    for (std::size_t start = 0; start < c.size(); start += chunk) {
      std::vector<Choice> rest(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(start));
      rest.insert(rest.end(),
                  c.begin() + static_cast<std::ptrdiff_t>(std::min(c.size(), start + chunk)),
                  c.end());
      if (!rest.empty() && fails(rest)) {
        c = std::move(rest);
        n = std::max<std::size_t>(n - 1, 2);
        reduced = true;
        break;
      }
    }
    if (!reduced) {
      if (n >= c.size()) break;
      n = std::min(2 * n, c.size());
    }
  }
  // 2. lower every choice towards 0: simpler operators and corners
  auto lower = [&](auto field) {
    for (std::size_t i = 0; i < c.size(); ++i) {
      auto& value = c[i].*field;
      while (value > 0) {
        const auto old = value;
        bool better = false;
        for (auto candidate : {decltype(old){0}, static_cast<decltype(old)>(old / 2),
                               static_cast<decltype(old)>(old - 1)}) {
          value = candidate;
          if (candidate < old && fails(c)) {
            better = true;
            break;
          }
          value = old;
        }
        if (!better) break;
      }
    }
  };
  lower(&Choice::kind);
  lower(&Choice::first);
  lower(&Choice::how);
  lower(&Choice::steps);
  lower(&Choice::second);
  lower(&Choice::invalid);
  return c;
}

std::uint64_t sequence_seed(std::uint64_t seed, std::uint64_t seq) {
  return splitmix(seed * 0x100000001B3ull + seq);
}

std::vector<Choice> random_choices(std::uint64_t seed, unsigned length, bool allow_invalid) {
  std::mt19937_64 rng(seed);
  std::vector<Choice> choices(length);
  for (auto& c : choices) {
    const std::uint64_t x = rng();
    c = Choice{static_cast<std::uint8_t>(x),
               static_cast<std::uint16_t>(x >> 8),
               static_cast<std::uint8_t>(x >> 24),
               static_cast<std::uint8_t>(x >> 32),
               static_cast<std::uint16_t>(x >> 40),
               allow_invalid ? static_cast<std::uint8_t>(x >> 56) : std::uint8_t{0}};
  }
  return choices;
}

CampaignResult run_campaign(const CampaignOptions& o, const Progress& progress) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = start;
  CampaignResult r;
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  for (std::uint64_t seq = 0;; ++seq) {
    if (o.max_operators && r.operators >= o.max_operators) break;
    if (o.max_seconds > 0 && elapsed() >= o.max_seconds) break;
    const std::uint64_t seed = sequence_seed(o.seed, seq);
    std::vector<Choice> choices = random_choices(seed, o.sequence_length);
    const auto failure = run_choices(choices, o);
    ++r.sequences;
    r.operators += failure ? failure->statement + 1 : choices.size();
    if (failure) {
      ++r.failures;
      choices.resize(failure->statement + 1);
      const auto fails = [&](const std::vector<Choice>& c) {
        return run_choices(c, o).has_value();
      };
      const auto small = shrink(choices, fails);
      const Failure f = *run_choices(small, o);
      const Script script = decode_all(
          std::vector<Choice>(small.begin(),
                              small.begin() + static_cast<std::ptrdiff_t>(f.statement + 1)),
          o);
      std::string ops = "topofuzz-ops 1\n# found by topofuzz fuzz --seed " +
                        std::to_string(o.seed) + " (sequence " + std::to_string(seq) +
                        ", sequence seed " + std::to_string(seed) + ")\n# " + f.oracle + ": " +
                        f.message + "\n";
      for (const Op& op : script) ops += to_string(op) + "\n";
      r.findings.push_back(CampaignResult::Finding{seed, f, ops, script.size()});
      if (o.stop_at_first_failure) break;
    }
    if (progress && std::chrono::duration<double>(Clock::now() - last).count() >= 0.2) {
      last = Clock::now();
      r.seconds = elapsed();
      progress(r, false);
    }
  }
  r.seconds = elapsed();
  if (progress) progress(r, true);
  return r;
}

}  // namespace topofuzz::gen
