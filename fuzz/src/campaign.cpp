#include "topofuzz/fuzz/campaign.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <new>
#include <random>
#include <sstream>
#include <stdexcept>

#include "topofuzz/composite/draw.hpp"
#include "topofuzz/fuzz/crash_names.hpp"
#include "topofuzz/fuzz/shares.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/composite_check.hpp"
#include "topofuzz/oracles/lockstep.hpp"

namespace topofuzz::gen {

namespace {

/// Every corner of `rs` in id order, into a buffer reused between calls (decode runs once per
/// statement: no allocation once it is large enough).
const std::vector<Corner>& corners_of(const RotationSystem& rs) {
  static thread_local std::vector<Corner> out;
  out.clear();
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

  const std::vector<Corner>& corners = corners_of(rs);
  auto edges = [&]() -> const std::vector<EdgeId>& {
    static thread_local std::vector<EdgeId> es;
    es.clear();
    for (Index e = 0; e < rs.edge_id_bound(); ++e)
      if (rs.has_edge(EdgeId{e})) es.push_back(EdgeId{e});
    return es;
  };
  if (what == create && rs.vertex_count() < o.max_vertices) return Op::create_vertex();
  if (what == remove_vertex) {
    static thread_local std::vector<VertexId> isolated;
    isolated.clear();
    for (Index v = 0; v < rs.vertex_id_bound(); ++v)
      if (rs.is_isolated(VertexId{v})) isolated.push_back(VertexId{v});
    if (!isolated.empty()) return Op::delete_vertex(isolated[c.first % isolated.size()]);
  }
  if ((what == remove_edge || rs.edge_count() >= o.max_edges) && rs.edge_count() > 0) {
    const auto& es = edges();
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

std::string to_string(const Statement& s) {
  return s.compact     ? std::string("compact")
         : s.composite ? to_string(*s.composite)
                       : to_string(s.op);
}

namespace {

/// The composite statement a choice asks for, when its draw meets the catalog's
/// preconditions and keeps the mesh within the campaign's bounds.
std::optional<CompositeOp> composite_of(const Choice& c, const RotationSystem& rs,
                                        const HoleFlags& holes, const CampaignOptions& o,
                                        Expansion* program, CompositePrediction* prediction) {
  std::mt19937_64 rng(splitmix((std::uint64_t{c.first} << 32) ^ (std::uint64_t{c.second} << 16) ^
                               (std::uint64_t{c.how} << 8) ^ c.steps));
  return draw_applicable(rng, rs, holes, composite_catalog()[c.second % kCompositeKinds].kind,
                         o.max_vertices, o.max_edges, program, prediction);
}

/// A composite statement's program and prediction, made while drawing it.
struct Plan {
  Expansion program;
  CompositePrediction prediction;
};

/// decode_statement, keeping a composite's plan in `plan` (when given).
Statement decode_planned(const Choice& c, const RotationSystem& rs, const HoleFlags& holes,
                         const CampaignOptions& o, bool* must_reject, Plan* plan) {
  const OperatorMix& w = o.mix;
  const unsigned four = w.create_vertex + w.delete_vertex + w.insert_edge + w.delete_edge;
  const unsigned slot = c.kind % std::max(1u, four + w.composite + w.compact);
  if (c.invalid % 16 != 15 && slot >= four + w.composite) {
    // a compaction, when it would move an id
    if (rs.vertex_id_bound() != rs.vertex_count() || rs.edge_id_bound() != rs.edge_count()) {
      if (must_reject) *must_reject = false;
      return Statement{Op{}, std::nullopt, true};
    }
  } else if (w.composite > 0 && c.invalid % 16 != 15 && slot >= four) {
    if (std::optional<CompositeOp> op = composite_of(
            c, rs, holes, o, plan ? &plan->program : nullptr, plan ? &plan->prediction : nullptr)) {
      if (must_reject) *must_reject = false;
      return Statement{Op{}, *op};
    }
  }
  return Statement{decode(c, rs, o, must_reject), std::nullopt};
}

}  // namespace

Statement decode_statement(const Choice& c, const RotationSystem& rs, const HoleFlags& holes,
                           const CampaignOptions& o, bool* must_reject) {
  return decode_planned(c, rs, holes, o, must_reject, nullptr);
}

namespace {

/// Applies a statement to `m`, whose hole flags are `holes`.
template <class M>
void apply_statement(M& m, const Statement& s, HoleFlags& holes) {
  if (s.compact)
    holes.rename(m.compact());
  else if (s.composite)
    (void)apply_composite(m, *s.composite, holes);
  else
    holes.apply(m, s.op);
}

/// The statements a choice list makes; every statement is decoded, and applied unless it is
/// the last and `apply_last` is false (the last statement of a crash or a hang is the one that
/// crashed or hung: the campaign's own process never runs it).
std::vector<Statement> decode_choices(const std::vector<Choice>& choices, const CampaignOptions& o,
                                      bool apply_last) {
  ImplicitMesh m;
  HoleFlags holes;
  std::vector<Statement> s;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    bool reject = false;
    s.push_back(decode_statement(choices[i], m.rotations(), holes, o, &reject));
    if (i + 1 == choices.size() && !apply_last) break;
    try {
      apply_statement(m, s.back(), holes);
    } catch (const TopologyError&) {
      // a statement meant to be rejected stays in the reproducer
    } catch (const OracleFailure&) {
      // a composite whose postcondition fails (the finding itself, or one before it): its
      // program ran, as it did in the run that failed
    }
  }
  return s;
}

}  // namespace

std::vector<Statement> decode_all(const std::vector<Choice>& choices, const CampaignOptions& o) {
  return decode_choices(choices, o, true);
}

namespace {

/// The engine before the shared lockstep (CampaignOptions::per_policy_oracles): every policy
/// its own CheckedMesh, with every whole-mesh oracle after every operator, and the policies
/// compared after every statement. Kept as an independent harness and for comparisons.
std::optional<Failure> run_per_policy(const std::vector<Choice>& choices, const CampaignOptions& o,
                                      std::atomic<std::uint64_t>* running) {
  auto wants = [&](const char* p) {
    return std::find(o.policies.begin(), o.policies.end(), p) != o.policies.end();
  };
  std::optional<CheckedMesh<ImplicitFaces>> a;
  std::optional<CheckedMesh<LinearFaces>> b;
  std::optional<CheckedMesh<BalancedFaces>> c;
  std::optional<CheckedMesh<HybridFaces4>> h;
  HoleFlags holes_a, holes_b, holes_c, holes_h;  // each policy carries its own flags
  if (wants("implicit")) a.emplace();
  if (wants("linear")) b.emplace();
  if (wants("balanced")) c.emplace();
  if (wants("hybrid")) h.emplace();
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (running) running->store(i, std::memory_order_relaxed);
    const RotationSystem& rs = a   ? a->mesh().rotations()
                               : b ? b->mesh().rotations()
                               : c ? c->mesh().rotations()
                                   : h->mesh().rotations();
    const HoleFlags& holes = a ? holes_a : b ? holes_b : c ? holes_c : holes_h;
    bool must_reject = false;
    const Statement op = decode_statement(choices[i], rs, holes, o, &must_reject);
    // CheckedMesh checks that the model gives the same verdict and that a rejection changes
    // nothing; here each policy must reject exactly the operators meant to be rejected. A
    // composite statement runs its program under the same oracles, then its postcondition.
    auto run = [&](auto& checked, HoleFlags& flags) -> std::optional<Failure> {
      try {
        apply_statement(checked, op, flags);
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
        if (auto f = run(*a, holes_a)) return f;
      if (b)
        if (auto f = run(*b, holes_b)) return f;
      if (c)
        if (auto f = run(*c, holes_c)) return f;
      if (h)
        if (auto f = run(*h, holes_h)) return f;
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
    if (o.after_operator) {
      try {
        o.after_operator(i, op, now);
      } catch (const OracleFailure& f) {
        return Failure{i, f.violation().oracle + "/" + f.violation().rule, f.violation().message};
      }
    }
  }
  return std::nullopt;
}

}  // namespace

namespace {

/// Applies a statement to the lockstep: a composite runs its program (each operator checked
/// by the lockstep) and then its postcondition; unchecked, only its program. `plan` is the
/// composite's, made when it was drawn on this mesh.
void apply_to(Lockstep& l, const Statement& s, HoleFlags& holes, Plan& plan) {
  if (s.compact) {
    holes.rename(l.compact());
    return;
  }
  if (!s.composite) {
    holes.apply(l, s.op);
    return;
  }
  if (l.options().checked) {
    (void)apply_planned_composite(l, *s.composite, holes, std::move(plan.program), plan.prediction,
                                  [&](const Op& x) { holes.apply(l, x); });
    return;
  }
  run_program(
      plan.program, holes, [&]() -> const RotationSystem& { return l.rotations(); },
      [&](const Op& x) { holes.apply(l, x); });
}

/// run_choices, telling `running` (when given) which statement is about to run: a crashing or
/// hanging worker leaves it there for the parent to read.
std::optional<Failure> run_checked(const std::vector<Choice>& choices, const CampaignOptions& o,
                                   std::atomic<std::uint64_t>* running) {
  if (o.per_policy_oracles) return run_per_policy(choices, o, running);
  LockstepOptions lo;
  lo.check_every = o.check_every;
  lo.checked = !o.unchecked;
  Lockstep lockstep(o.policies, lo);
  HoleFlags holes;  // the flag rule depends on the rotations only: one set for every policy
  Plan plan;
  const auto oracle_failure = [](std::size_t i, const OracleFailure& f) {
    return Failure{i, f.violation().oracle + "/" + f.violation().rule, f.violation().message};
  };
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (running) running->store(i, std::memory_order_relaxed);
    bool must_reject = false;
    const Statement op =
        decode_planned(choices[i], lockstep.rotations(), holes, o, &must_reject, &plan);
    // The lockstep checks that every policy and the model give the same verdict and that a
    // rejection changes nothing; here the policies must reject exactly the operators meant to
    // be rejected. A composite statement runs its program under the same oracles, then its
    // postcondition.
    try {
      // a minimal operator the argument checks reject goes through the non-throwing path
      const std::optional<ErrorCode> code =
          op.composite || op.compact ? std::nullopt : lockstep.rejection(op.op);
      if (code && !must_reject && !o.unchecked)
        return Failure{i, "decoder/valid_operator",
                       to_string(op) + " was rejected: " + std::string(error_code_name(*code))};
      if (!code) {
        apply_to(lockstep, op, holes, plan);
        if (must_reject && !o.unchecked)
          return Failure{i, "lockstep/rejects_invalid",
                         to_string(op) + " was accepted but must be rejected"};
      }
    } catch (const TopologyError& e) {
      if (!must_reject && !o.unchecked)
        return Failure{i, "decoder/valid_operator", to_string(op) + " was rejected: " + e.what()};
    } catch (const OracleFailure& f) {
      return oracle_failure(i, f);
    }
    if (i + 1 == choices.size()) {
      try {
        lockstep.finish();
      } catch (const OracleFailure& f) {
        return oracle_failure(i, f);
      }
    }
    if (o.after_operator) {
      try {
        o.after_operator(i, op, lockstep.rotations());
      } catch (const OracleFailure& f) {
        return oracle_failure(i, f);
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<Failure> run_choices(const std::vector<Choice>& choices, const CampaignOptions& o) {
  return run_checked(choices, o, nullptr);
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

// ---- isolation: the worker ------------------------------------------------------------
// The crash naming (crash_names.hpp) is shared with diff/src/worker.cpp. Unlike that
// worker (one fork per run), this one serves run after run.

namespace {

using Clock = std::chrono::steady_clock;

Clock::duration span(double seconds) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

/// A run in the worker (a choice list, or a batch of the campaign's sequences): what failed
/// (or nothing), with a crash's stderr and how the run ended ("died of signal SIGSEGV",
/// "exited with status 1", "was stopped after 2 s").
struct Outcome {
  std::optional<Failure> failure;
  bool interrupted = false;  ///< the deadline came first: the run was stopped, nothing found
  std::string log, how;
  /// A batch: the sequences and operators it completed (a failing sequence included), and
  /// the sequence that failed.
  std::uint64_t sequences = 0, operators = 0, sequence = 0;
};

constexpr std::size_t kMaxLog = 64 * 1024;

/// The page the worker shares with the campaign: what is running since when, what a batch
/// has done, a crash's stack.
struct Shared {
  std::atomic<std::uint64_t> statement;  ///< the statement running
  std::atomic<std::int64_t> started;     ///< when the run (a batch: the sequence) started
  std::atomic<std::uint64_t> sequence;   ///< a batch: the sequence running
  std::atomic<std::uint64_t> sequences, operators;  ///< a batch: completed so far
  crash::Trace trace;
};

std::int64_t now_ticks() { return Clock::now().time_since_epoch().count(); }

/// The campaign's own frames: a crash is named by the frames above them.
bool campaign_frame(const std::string& symbol) { return symbol.rfind("topofuzz::gen::", 0) == 0; }

/// The last line of `log` that says something.
std::string last_line(const std::string& log) {
  std::size_t end = log.find_last_not_of(" \n");
  if (end == std::string::npos) return "";
  const std::size_t from = log.rfind('\n', end);
  const std::size_t begin = from == std::string::npos ? 0 : from + 1;
  return log.substr(begin, end + 1 - begin);
}

bool read_exact(int fd, void* data, std::size_t n) {
  auto* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t k = ::read(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

bool send_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t k = ::send(fd, s.data() + done, s.size() - done, MSG_NOSIGNAL);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    done += static_cast<std::size_t>(k);
  }
  return true;
}

template <class T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}
void put_text(std::string& out, const std::string& text) {
  put(out, static_cast<std::uint32_t>(text.size()));
  out += text;
}

/// A worker's answer: a flag, then the failure (statement, kind, oracle, message).
std::string encode_answer(const std::optional<Failure>& f) {
  std::string out;
  put(out, static_cast<std::uint8_t>(f ? 1 : 0));
  if (!f) return out;
  put(out, static_cast<std::uint64_t>(f->statement));
  put(out, static_cast<std::uint8_t>(f->kind));
  put_text(out, f->oracle);
  put_text(out, f->message);
  return out;
}

/// Decodes a complete answer from the front of `in`; false while it is incomplete.
bool decode_answer(const std::string& in, std::optional<Failure>& f) {
  std::size_t at = 0;
  auto get = [&](auto& value) {
    if (in.size() < at + sizeof value) return false;
    std::memcpy(&value, in.data() + at, sizeof value);
    at += sizeof value;
    return true;
  };
  auto get_text = [&](std::string& text) {
    std::uint32_t n = 0;
    if (!get(n) || in.size() < at + n) return false;
    text.assign(in, at, n);
    at += n;
    return true;
  };
  std::uint8_t has = 0, kind = 0;
  std::uint64_t statement = 0;
  if (!get(has)) return false;
  if (!has) {
    f.reset();
    return true;
  }
  Failure out;
  if (!get(statement) || !get(kind) || !get_text(out.oracle) || !get_text(out.message))
    return false;
  out.statement = statement;
  out.kind = static_cast<FailureKind>(kind);
  f = out;
  return true;
}

/// A forked process that serves the campaign request after request until it dies: a batch
/// of sequences, or one choice list (a shrinking trial). A crash ends it (the next request
/// forks a new one), and a run beyond its limit is killed (a hang). What is running, since
/// when, sits in shared memory, and so does a crashing stack.
class Worker {
 public:
  explicit Worker(const CampaignOptions& o) : o_(o) {
    void* page =
        ::mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (page == MAP_FAILED) throw std::runtime_error("campaign: mmap failed");
    shared_ = new (page) Shared{};
    // the worker's stderr: an anonymous file, read after a crash
    log_ = ::memfd_create("topofuzz-campaign-stderr", MFD_CLOEXEC);
  }
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;
  ~Worker() {
    end_worker();
    ::munmap(shared_, sizeof(Shared));
    if (log_ >= 0) ::close(log_);
  }

  /// Runs `choices` in the worker: at most `limit` seconds and never past `deadline`;
  /// `tick` is called about every 0.2 s while it waits.
  Outcome run(const std::vector<Choice>& choices, double limit, Clock::time_point deadline,
              const std::function<void()>& tick) {
    std::string request;
    put(request, kTrial);
    put(request, static_cast<std::uint64_t>(choices.size()));
    request.append(reinterpret_cast<const char*>(choices.data()), choices.size() * sizeof(Choice));
    return ask(request, limit, deadline, tick);
  }

  /// Runs the campaign's sequences from `first` on in the worker, each at most `limit`
  /// seconds, until one fails, the operator budget is spent (`operators` done before) or the
  /// deadline comes. No round trip per sequence: the worker runs them back to back.
  Outcome search(std::uint64_t first, std::uint64_t operators, double limit,
                 Clock::time_point deadline, const std::function<void()>& tick) {
    std::string request;
    put(request, kSearch);
    put(request, first);
    put(request, operators);
    Outcome out = ask(request, limit, deadline, tick);
    out.sequences = shared_->sequences.load();
    out.operators = shared_->operators.load();
    out.sequence = shared_->sequence.load();
    if (out.failure && out.failure->kind != FailureKind::oracle && !out.interrupted) {
      ++out.sequences;  // the sequence that crashed or hung
      out.operators += out.failure->statement + 1;
    }
    return out;
  }

  /// The sequences and operators the batch running has completed.
  std::pair<std::uint64_t, std::uint64_t> batch_progress() const {
    return {shared_->sequences.load(), shared_->operators.load()};
  }

 private:
  static constexpr std::uint8_t kTrial = 0, kSearch = 1;

  /// Sends a request and waits for its answer, the worker's death or the time limit (from
  /// the start of the run, or of a batch's sequence, that the worker notes).
  Outcome ask(const std::string& request, double limit, Clock::time_point deadline,
              const std::function<void()>& tick) {
    Outcome out;
    if (Clock::now() >= deadline) {
      out.interrupted = true;
      return out;
    }
    if (pid_ < 0) start_worker();
    shared_->statement.store(0);
    shared_->sequences.store(0);
    shared_->operators.store(0);
    shared_->started.store(now_ticks());
    shared_->trace.frames = 0;
    struct stat st {};
    const off_t log_from = log_ >= 0 && ::fstat(log_, &st) == 0 ? st.st_size : 0;
    if (!send_all(sock_, request)) return died(log_from);
    std::string answer;
    for (;;) {
      const auto now = Clock::now();
      const auto limit_at =
          Clock::time_point(Clock::duration(shared_->started.load())) + span(limit);
      if (now >= limit_at || now >= deadline) {
        // out of time: a hang, or the campaign's deadline
        const std::uint64_t running = shared_->statement.load();
        end_worker();
        if (now >= limit_at) {
          const std::string seconds = seconds_text(limit);
          out.failure = Failure{running, "hang/timeout", "no end within " + seconds + " s",
                                FailureKind::hang};
          out.how = "was stopped after " + seconds + " s";
        } else {
          out.interrupted = true;
        }
        return out;
      }
      const double wait =
          std::min(std::chrono::duration<double>(std::min(limit_at, deadline) - now).count(), 0.2);
      pollfd p{sock_, POLLIN, 0};
      const int ready = ::poll(&p, 1, static_cast<int>(std::ceil(wait * 1000)));
      if (ready < 0 && errno != EINTR) throw std::runtime_error("campaign: poll failed");
      if (ready <= 0) {
        if (tick) tick();
        continue;
      }
      char buf[4096];
      const ssize_t k = ::recv(sock_, buf, sizeof buf, 0);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) return died(log_from);  // the worker is gone: a crash
      answer.append(buf, static_cast<std::size_t>(k));
      if (decode_answer(answer, out.failure)) {
        if (out.failure && out.failure->kind == FailureKind::crash)
          out.how = "let an exception escape";
        return out;
      }
    }
  }

  void start_worker() {
    int sv[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
      throw std::runtime_error("campaign: socketpair failed");
    std::fflush(nullptr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("campaign: fork failed");
    if (pid == 0) {
      ::close(sv[0]);
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a worker never outlives its campaign
      if (::getppid() != parent) ::_exit(0);
      if (log_ >= 0) ::dup2(log_, STDERR_FILENO);
      const rlimit no_core{0, 0};
      ::setrlimit(RLIMIT_CORE, &no_core);  // a crash is a finding, not a core file
      crash::record_fatal_signals(&shared_->trace);
      serve(sv[1]);
    }
    ::close(sv[1]);
    sock_ = sv[0];
    pid_ = pid;
  }

  /// A batch in the worker: the campaign's loop over sequences, as run_campaign runs it
  /// in-process, noting each sequence and its start in shared memory.
  std::optional<Failure> run_batch(std::uint64_t first, std::uint64_t operators_before) {
    for (std::uint64_t seq = first;; ++seq) {
      const std::uint64_t operators = operators_before + shared_->operators.load();
      if (o_.max_operators && operators >= o_.max_operators) return std::nullopt;
      shared_->sequence.store(seq);
      shared_->statement.store(0);
      shared_->started.store(now_ticks());
      const auto choices =
          random_choices(sequence_seed(o_.seed, o_.sequence_index(seq)), o_.sequence_length);
      auto f = run_checked(choices, o_, &shared_->statement);
      shared_->operators.fetch_add(f ? f->statement + 1 : choices.size());
      shared_->sequences.fetch_add(1);
      if (f) return f;
    }
  }

  /// The worker's loop: a request (a trial's choices, or a batch), an answer, until the
  /// campaign closes the socket.
  [[noreturn]] void serve(int fd) {
    std::vector<Choice> choices;
    for (;;) {
      std::uint8_t type = 0;
      std::uint64_t n = 0, operators = 0;
      if (!read_exact(fd, &type, sizeof type) || !read_exact(fd, &n, sizeof n)) ::_exit(0);
      if (type == kSearch) {
        if (!read_exact(fd, &operators, sizeof operators)) ::_exit(0);
      } else {
        choices.resize(n);
        if (!read_exact(fd, choices.data(), n * sizeof(Choice))) ::_exit(0);
      }
      std::optional<Failure> f;
      try {
        f = type == kSearch ? run_batch(n, operators)
                            : run_checked(choices, o_, &shared_->statement);
      } catch (const std::exception& e) {
        f = Failure{shared_->statement.load(), "crash/exception",
                    std::string("an exception escaped: ") + e.what(), FailureKind::crash};
      } catch (...) {
        f = Failure{shared_->statement.load(), "crash/exception", "an exception escaped",
                    FailureKind::crash};
      }
      if (!send_all(fd, encode_answer(f))) ::_exit(0);
    }
  }

  /// Kills and reaps the worker, if there is one.
  void end_worker() {
    if (pid_ < 0) return;
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    ::close(sock_);
    pid_ = -1;
    sock_ = -1;
  }

  /// The worker died during a run: reaps it and describes the crash.
  Outcome died(off_t log_from) {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    ::close(sock_);
    pid_ = -1;
    sock_ = -1;
    Outcome out;
    if (log_ >= 0) {
      char buf[4096];
      ssize_t k = 0;
      for (off_t at = log_from;
           out.log.size() < kMaxLog && (k = ::pread(log_, buf, sizeof buf, at)) > 0; at += k)
        out.log.append(buf, static_cast<std::size_t>(k));
    }
    const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    out.how = sig ? "died of signal " + crash::signal_name(sig)
                  : "exited with status " + std::to_string(WEXITSTATUS(status));
    const crash::SanitizerReport report = crash::sanitizer_report(out.log, campaign_frame);
    // the stack the signal handler recorded, else the one the sanitizer printed
    std::string frames;
    for (const std::string& f : shared_->trace.frames > 0
                                    ? crash::name_frames(shared_->trace, campaign_frame)
                                    : report.frames)
      frames += (frames.empty() ? "" : " < ") + f;
    Failure f;
    f.kind = FailureKind::crash;
    f.statement = shared_->statement.load();
    f.oracle = "crash/" + (!report.kind.empty() ? report.kind
                           : sig                ? crash::signal_name(sig)
                                                : "exit " + std::to_string(WEXITSTATUS(status)));
    f.message =
        sig ? std::string(strsignal(sig)) : "exit status " + std::to_string(WEXITSTATUS(status));
    if (!frames.empty()) f.message += " at " + frames;
    const std::string said = !report.kind.empty() ? report.says : last_line(out.log);
    if (!said.empty()) f.message += ": " + said.substr(0, 300);
    out.failure = f;
    return out;
  }

  const CampaignOptions& o_;
  Shared* shared_ = nullptr;
  int log_ = -1;
  pid_t pid_ = -1;
  int sock_ = -1;
};

/// Runs the campaign's sequences and shrinking trials: in the worker, or in this process
/// (not isolated).
class Runner {
 public:
  explicit Runner(const CampaignOptions& o) : o_(o) {
    if (o.isolate) worker_.emplace(o);
  }

  /// One choice list (a shrinking trial).
  Outcome run(const std::vector<Choice>& c, double limit, Clock::time_point deadline,
              const std::function<void()>& tick) {
    if (worker_) return worker_->run(c, limit, deadline, tick);
    Outcome out;
    out.failure = run_checked(c, o_, nullptr);
    return out;
  }

  /// The sequences from `first` on, until one fails, the operator budget is spent
  /// (`operators` done before) or the deadline comes: a batch in the worker, or one sequence
  /// after the other here, the deadline checked between them.
  Outcome search(std::uint64_t first, std::uint64_t operators, double limit,
                 Clock::time_point deadline, const std::function<void()>& tick) {
    if (worker_) return worker_->search(first, operators, limit, deadline, tick);
    Outcome out;
    live_ = {0, 0};
    for (std::uint64_t seq = first;; ++seq) {
      if (o_.max_operators && operators + out.operators >= o_.max_operators) break;
      if (Clock::now() >= deadline) break;
      const auto choices =
          random_choices(sequence_seed(o_.seed, o_.sequence_index(seq)), o_.sequence_length);
      out.failure = run_checked(choices, o_, nullptr);
      out.sequence = seq;
      ++out.sequences;
      out.operators += out.failure ? out.failure->statement + 1 : choices.size();
      if (out.failure) break;
      live_ = {out.sequences, out.operators};
      if (tick) tick();
    }
    live_ = {0, 0};
    return out;
  }

  /// The sequences and operators the search running has completed (for progress).
  std::pair<std::uint64_t, std::uint64_t> live() const {
    return worker_ ? worker_->batch_progress() : live_;
  }

 private:
  const CampaignOptions& o_;
  std::optional<Worker> worker_;
  std::pair<std::uint64_t, std::uint64_t> live_{0, 0};
};

/// A failure and the choice list that made it.
struct Found {
  std::vector<Choice> choices;
  Failure failure;
  std::string log, how;
};

/// Shrinks a failure with trials run by `run`, keeping failures of its kind (an oracle
/// failure: any oracle; a crash: the same signal or sanitizer report; a hang: a hang). Each
/// trial has its own limit: the sequence limit when shrinking a hang, else the trial limit. A
/// crash or a hang met while shrinking a failure of another kind (the first) goes to `aside`.
/// `complete` is false when the deadline or the shrink budget cut it short.
Found shrink_found(Runner& run, const CampaignOptions& o, Found found, double limit,
                   Clock::time_point deadline, const std::function<void()>& tick,
                   std::optional<Found>& aside, bool& complete) {
  found.choices.resize(std::min(found.choices.size(), found.failure.statement + 1));
  const FailureKind kind = found.failure.kind;
  const double trial_limit =
      kind == FailureKind::hang ? limit : std::min(limit, o.trial_timeout_seconds);
  Clock::time_point end = deadline;
  if (o.max_shrink_seconds > 0) end = std::min(end, Clock::now() + span(o.max_shrink_seconds));
  // A candidate is never longer than the failing list, so it needs no more time than that
  // list does: each trial gets 20 times what one run of the failing list takes here (at least
  // a tenth of a second, at most the trial limit). A trial that runs out of it is rejected;
  // one that would be reported as a hang is run again with the whole trial limit first.
  double quick_limit = trial_limit;
  if (kind != FailureKind::hang) {
    const auto t0 = Clock::now();
    const Outcome again = run.run(found.choices, trial_limit, end, tick);
    if (again.failure && again.failure->kind == kind)
      quick_limit = std::min(trial_limit, std::max(0.1, 20 * since(t0)));
  }
  bool cut = false;
  Found best = found;
  const auto fails = [&](const std::vector<Choice>& c) {
    if (cut) return false;
    Outcome r = run.run(c, quick_limit, end, tick);
    if (!r.interrupted && r.failure && r.failure->kind == FailureKind::hang &&
        quick_limit < trial_limit) {
      if (aside) return false;  // too slow to be the failure shrunk, and a hang is set aside
      r = run.run(c, trial_limit, end, tick);
    }
    if (r.interrupted) cut = true;
    if (!r.failure) return false;
    const Failure& f = *r.failure;
    if (f.kind != kind || (kind == FailureKind::crash && f.oracle != found.failure.oracle)) {
      if (!aside && f.kind != kind && f.kind != FailureKind::oracle)
        aside = Found{c, f, r.log, r.how};
      return false;
    }
    best = Found{c, f, std::move(r.log), std::move(r.how)};
    return true;
  };
  shrink(found.choices, fails);  // what it returns is the last list that failed: best
  complete = !cut;
  best.choices.resize(std::min(best.choices.size(), best.failure.statement + 1));
  return best;
}

/// A finding: its reproducer, with the seed and the failure in comments.
CampaignResult::Finding make_finding(const CampaignOptions& o, std::uint64_t seq,
                                     std::uint64_t seed, const Found& f, bool shrunk,
                                     const std::string& note) {
  const bool died = f.failure.kind != FailureKind::oracle;
  const std::vector<Statement> script = decode_choices(f.choices, o, !died);
  const bool composites = std::any_of(script.begin(), script.end(), [](const Statement& st) {
    return st.composite.has_value() || st.compact;
  });
  std::string ops = std::string(composites ? "topofuzz-ops 2" : "topofuzz-ops 1") +
                    "\n# found by topofuzz fuzz --seed " + std::to_string(o.seed) + " (sequence " +
                    std::to_string(seq) + ", sequence seed " + std::to_string(seed) + ")\n# " +
                    f.failure.oracle + ": " + f.failure.message + "\n";
  if (died && !script.empty())
    ops += std::string(f.failure.kind == FailureKind::crash ? "# crash: " : "# hang: ") +
           "the worker " + f.how + " in the last statement (" + to_string(script.back()) +
           "); topofuzz replay runs it in-process\n";
  if (!shrunk) ops += "# shrinking stopped at its time limit: this list may not be minimal\n";
  if (!note.empty()) ops += "# " + note + "\n";
  for (const Statement& st : script) ops += to_string(st) + "\n";
  CampaignResult::Finding out;
  out.sequence = seq;
  out.sequence_seed = seed;
  out.choices = f.choices;
  out.failure = f.failure;
  out.ops = ops;
  out.statements = script.size();
  out.shrunk = shrunk;
  out.log = f.log;
  return out;
}

}  // namespace

namespace {

// A share's report to the parent, one line per record, every text field in hex (no JSON
// library here: the fuzz library also builds in OSS-Fuzz images, which have none).

std::string hex_of(const std::string& s) {
  static const char* const kDigits = "0123456789abcdef";
  std::string out = "x";  // never empty, so fields stay separated
  for (unsigned char c : s) {
    out += kDigits[c >> 4];
    out += kDigits[c & 15];
  }
  return out;
}

std::string text_of_hex(const std::string& h) {
  auto nibble = [](char c) { return c <= '9' ? c - '0' : c - 'a' + 10; };
  std::string out;
  for (std::size_t i = 1; i + 1 < h.size(); i += 2)
    out += static_cast<char>(nibble(h[i]) * 16 + nibble(h[i + 1]));
  return out;
}

std::string finding_line(const CampaignResult::Finding& f) {
  std::string choices = "x";
  for (const Choice& c : f.choices)
    choices += std::to_string(c.kind) + ',' + std::to_string(c.first) + ',' +
               std::to_string(c.how) + ',' + std::to_string(c.steps) + ',' +
               std::to_string(c.second) + ',' + std::to_string(c.invalid) + ';';
  return "F " + std::to_string(f.sequence) + ' ' + std::to_string(f.sequence_seed) + ' ' +
         std::to_string(f.failure.statement) + ' ' +
         std::to_string(static_cast<int>(f.failure.kind)) + ' ' + std::to_string(f.statements) +
         ' ' + (f.shrunk ? '1' : '0') + ' ' + hex_of(f.failure.oracle) + ' ' +
         hex_of(f.failure.message) + ' ' + hex_of(f.ops) + ' ' + hex_of(f.log) + ' ' + choices +
         '\n';
}

CampaignResult::Finding finding_of_line(const std::string& line) {
  std::istringstream in(line.substr(2));
  CampaignResult::Finding f;
  int kind = 0, shrunk = 0;
  std::string oracle, message, ops, log, choices;
  in >> f.sequence >> f.sequence_seed >> f.failure.statement >> kind >> f.statements >> shrunk >>
      oracle >> message >> ops >> log >> choices;
  f.failure.kind = static_cast<FailureKind>(kind);
  f.shrunk = shrunk != 0;
  f.failure.oracle = text_of_hex(oracle);
  f.failure.message = text_of_hex(message);
  f.ops = text_of_hex(ops);
  f.log = text_of_hex(log);
  std::istringstream cs(choices.substr(1));
  for (std::string item; std::getline(cs, item, ';');) {
    unsigned v[6] = {0, 0, 0, 0, 0, 0};
    std::sscanf(item.c_str(), "%u,%u,%u,%u,%u,%u", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5]);
    f.choices.push_back(Choice{static_cast<std::uint8_t>(v[0]), static_cast<std::uint16_t>(v[1]),
                               static_cast<std::uint8_t>(v[2]), static_cast<std::uint8_t>(v[3]),
                               static_cast<std::uint16_t>(v[4]), static_cast<std::uint8_t>(v[5])});
  }
  return f;
}

/// `jobs` campaigns in forked processes, sequence i to process i mod jobs, merged.
CampaignResult run_parallel(const CampaignOptions& o, const Progress& progress) {
  const auto start = Clock::now();
  const unsigned jobs = o.jobs;
  struct Live {
    std::uint64_t sequences = 0, operators = 0, failures = 0;
  };
  std::vector<Live> live(jobs);
  std::vector<bool> finished(jobs, false);
  CampaignResult r;
  auto last = start;
  const std::vector<int> status = shares::run_shares(
      jobs,
      [&](unsigned w, int fd) {
        CampaignOptions mine = o;
        mine.jobs = 1;
        mine.share = w;
        mine.shares = jobs;
        mine.max_operators = shares::part_of(o.max_operators, jobs, w);
        CampaignResult mr;
        if (!o.max_operators || mine.max_operators > 0)
          mr = run_campaign(mine, [&](const CampaignResult& x, bool) {
            shares::write_line(fd, "P " + std::to_string(x.sequences) + ' ' +
                                       std::to_string(x.operators) + ' ' +
                                       std::to_string(x.failures) + '\n');
          });
        for (const auto& f : mr.findings) shares::write_line(fd, finding_line(f));
        shares::write_line(fd, "R " + std::to_string(mr.operators) + ' ' +
                                   std::to_string(mr.sequences) + ' ' +
                                   std::to_string(mr.failures) + ' ' + std::to_string(mr.crashes) +
                                   ' ' + std::to_string(mr.hangs) + '\n');
      },
      [&](unsigned w, const std::string& line) {
        std::istringstream in(line.size() > 2 ? line.substr(2) : std::string());
        if (line.rfind("P ", 0) == 0) {
          in >> live[w].sequences >> live[w].operators >> live[w].failures;
          if (progress && since(last) >= 0.2) {
            last = Clock::now();
            CampaignResult now;
            for (const Live& l : live) {
              now.sequences += l.sequences;
              now.operators += l.operators;
              now.failures += l.failures;
            }
            now.seconds = since(start);
            progress(now, false);
          }
        } else if (line.rfind("F ", 0) == 0) {
          r.findings.push_back(finding_of_line(line));
        } else if (line.rfind("R ", 0) == 0) {
          CampaignResult x;
          in >> x.operators >> x.sequences >> x.failures >> x.crashes >> x.hangs;
          r.operators += x.operators;
          r.sequences += x.sequences;
          r.failures += x.failures;
          r.crashes += x.crashes;
          r.hangs += x.hangs;
          finished[w] = true;
        }
      });
  for (unsigned w = 0; w < jobs; ++w)
    if (!finished[w] || status[w] != 0)
      throw std::runtime_error("fuzz: campaign process " + std::to_string(w) + " of " +
                               std::to_string(jobs) + " died (status " + std::to_string(status[w]) +
                               ")");
  std::stable_sort(r.findings.begin(), r.findings.end(),
                   [](const auto& a, const auto& b) { return a.sequence < b.sequence; });
  r.seconds = since(start);
  if (progress) progress(r, true);
  return r;
}

}  // namespace

CampaignResult run_campaign(const CampaignOptions& o, const Progress& progress) {
  if (o.jobs > 1 && o.isolate && o.shares == 1) return run_parallel(o, progress);
  const auto start = Clock::now();
  auto last = start;
  CampaignResult r;
  auto elapsed = [&] { return since(start); };
  const Clock::time_point deadline =
      o.max_seconds > 0 ? start + span(o.max_seconds) : Clock::time_point::max();
  // a sequence's limit: with a time budget, at most half of it, so that a hang is found
  // and reported within the budget
  double limit = o.timeout_seconds > 0 ? o.timeout_seconds : 1e9;
  if (o.max_seconds > 0) limit = std::min(limit, o.max_seconds / 2);
  Runner runner(o);
  // progress about every 0.2 s, with what the search running has done so far
  const auto show = [&](std::pair<std::uint64_t, std::uint64_t> running) {
    if (!progress || since(last) < 0.2) return;
    last = Clock::now();
    r.seconds = elapsed();
    r.sequences += running.first;
    r.operators += running.second;
    progress(r, false);
    r.sequences -= running.first;
    r.operators -= running.second;
  };
  const std::function<void()> searching = [&] { show(runner.live()); };
  const std::function<void()> shrinking = [&] { show({0, 0}); };
  for (std::uint64_t next = 0;;) {
    if (o.max_operators && r.operators >= o.max_operators) break;
    if (Clock::now() >= deadline) break;
    const Outcome out = runner.search(next, r.operators, limit, deadline, searching);
    r.sequences += out.sequences;
    r.operators += out.operators;
    if (!out.failure) break;  // the operator budget is spent, or the time budget
    const std::uint64_t seq = o.sequence_index(out.sequence), seed = sequence_seed(o.seed, seq);
    next = out.sequence + 1;
    auto record = [&](const Found& f, bool shrunk, const std::string& note) {
      ++r.failures;
      r.crashes += f.failure.kind == FailureKind::crash;
      r.hangs += f.failure.kind == FailureKind::hang;
      r.findings.push_back(make_finding(o, seq, seed, f, shrunk, note));
    };
    std::optional<Found> aside;
    bool complete = true;
    const Found small = shrink_found(
        runner, o, Found{random_choices(seed, o.sequence_length), *out.failure, out.log, out.how},
        limit, deadline, shrinking, aside, complete);
    record(small, complete, "");
    if (aside)
      record(
          *aside, false,
          "met while shrinking the finding before it (" + small.failure.oracle + "); not shrunk");
    if (o.stop_at_first_failure) break;
    show({0, 0});
  }
  r.seconds = elapsed();
  if (progress) progress(r, true);
  return r;
}

}  // namespace topofuzz::gen
