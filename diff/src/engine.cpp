#include "topofuzz/diff/engine.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "topofuzz/diff/compare.hpp"
#include "internal.hpp"
#include "worker.hpp"

namespace topofuzz::diff {

gen::CampaignOptions DiffOptions::generator() const {
  gen::CampaignOptions g;
  g.seed = seed;
  g.max_vertices = max_vertices;
  g.max_edges = max_edges;
  g.sequence_length = sequence_length;
  g.mix = mix;
  g.corners = corners;
  return g;
}

// ---- features ---------------------------------------------------------------------------

namespace {

bool adjacent(const RotationSystem& rs, VertexId a, VertexId b) {
  bool found = false;
  rs.for_each_dart_at(a, [&](Dart d) { found = found || rs.target(d) == b; });
  return found;
}

void note_degree(Features& f, std::size_t degree) {
  if (degree == 1) f.one_gons = true;
  if (degree == 2) f.two_gons = true;
}

}  // namespace

const std::vector<FeatureInfo>& feature_table() {
#define TOPOFUZZ_FEATURE(name, meaning) \
  FeatureInfo { #name, &Features::name, &Capabilities::name, meaning }
  static const std::vector<FeatureInfo> table = {
      TOPOFUZZ_FEATURE(self_loops, "INSERTEDGE makes an edge whose two ends are one vertex"),
      TOPOFUZZ_FEATURE(multi_edges, "INSERTEDGE makes a second edge between two vertices"),
      TOPOFUZZ_FEATURE(one_gons, "the operator leaves a face bounded by one half-edge"),
      TOPOFUZZ_FEATURE(two_gons, "the operator leaves a face bounded by two half-edges"),
      TOPOFUZZ_FEATURE(same_corner, "INSERTEDGE with both ends in one corner"),
      TOPOFUZZ_FEATURE(point_sphere_corner, "INSERTEDGE with an end on a point-sphere"),
      TOPOFUZZ_FEATURE(merge_faces, "INSERTEDGE across two different faces"),
      TOPOFUZZ_FEATURE(handles, "INSERTEDGE across two faces of one component (genus + 1)"),
      TOPOFUZZ_FEATURE(join_components, "INSERTEDGE across two components"),
      TOPOFUZZ_FEATURE(same_face_delete, "DELETEEDGE of an edge with one face on both sides"),
      TOPOFUZZ_FEATURE(delete_bridge, "DELETEEDGE that disconnects its component"),
      TOPOFUZZ_FEATURE(delete_handle, "DELETEEDGE that lowers the genus"),
      TOPOFUZZ_FEATURE(delete_self_loop, "DELETEEDGE of a self-loop"),
      TOPOFUZZ_FEATURE(delete_to_point_sphere, "DELETEEDGE that leaves an end without edges"),
      TOPOFUZZ_FEATURE(delete_vertex, "DELETEVERTEX"),
  };
#undef TOPOFUZZ_FEATURE
  return table;
}

Features classify(const LinearMesh& m, const Op& op) {
  Features f;
  const RotationSystem& rs = m.rotations();
  switch (op.kind) {
    case OpKind::create_vertex: break;
    case OpKind::delete_vertex: f.delete_vertex = true; break;
    case OpKind::insert_edge: {
      const VertexId a = rs.corner_vertex(op.c1), b = rs.corner_vertex(op.c2);
      f.self_loops = a == b;
      f.multi_edges = a != b && adjacent(rs, a, b);
      f.same_corner = op.c1 == op.c2;
      f.point_sphere_corner = op.c1.is_vertex() || op.c2.is_vertex();
      const std::size_t components = count_components(rs);
      LinearMesh after = m;
      const InsertResult r = after.insert_edge(op.c1, op.c2);
      f.merge_faces = r.kind != InsertCase::split_face;
      f.join_components = count_components(after.rotations()) < components;
      f.handles = f.merge_faces && !f.join_components;
      const auto& faces = after.faces();
      note_degree(f, faces.degree(faces.face_of(Dart::plus(r.edge))));
      note_degree(f, faces.degree(faces.face_of(Dart::minus(r.edge))));
      break;
    }
    case OpKind::delete_edge: {
      const Dart p = Dart::plus(op.edge), q = Dart::minus(op.edge);
      f.same_face_delete = m.faces().face_of(p) == m.faces().face_of(q);
      f.delete_self_loop = rs.origin(p) == rs.origin(q);
      const std::size_t components = count_components(rs);
      LinearMesh after = m;
      const DeleteResult r = after.delete_edge(op.edge);
      f.delete_bridge = count_components(after.rotations()) > components;
      f.delete_handle = f.same_face_delete && !f.delete_bridge;
      f.delete_to_point_sphere = r.left_plus.is_vertex() || r.left_minus.is_vertex();
      const auto& faces = after.faces();
      for (Corner c : {r.left_plus, r.left_minus})
        if (!c.is_vertex()) note_degree(f, faces.degree(faces.face_of(after.rotations(), c)));
      break;
    }
  }
  return f;
}

std::string unsupported_feature(const Capabilities& c, const Features& f) {
  for (const FeatureInfo& info : feature_table())
    if (f.*info.feature && !(c.*info.capability)) return info.name;
  return "";
}

Capabilities intersect(const Capabilities& a, const Capabilities& b) {
  Capabilities c;
  for (const FeatureInfo& info : feature_table())
    c.*info.capability = a.*info.capability && b.*info.capability;
  return c;
}

std::vector<std::string> shapes_of(const RotationSystem& rs) {
  std::set<std::string> out;
  LinearMesh m{RotationSystem(rs)};
  for (Index v = 0; v < rs.vertex_id_bound(); ++v) {
    const VertexId x{v};
    if (!rs.has_vertex(x)) continue;
    if (rs.is_isolated(x)) out.insert("point-sphere");
    if (rs.valence(x) == 1) out.insert("vertex of degree 1");
    if (rs.valence(x) == 2) out.insert("vertex of degree 2");
  }
  for (Index e = 0; e < rs.edge_id_bound(); ++e) {
    const EdgeId k{e};
    if (!rs.has_edge(k)) continue;
    const Dart p = Dart::plus(k), q = Dart::minus(k);
    if (rs.origin(p) == rs.target(p))
      out.insert("self-loop");
    else {
      int parallel = 0;
      rs.for_each_dart_at(rs.origin(p), [&](Dart d) { parallel += rs.target(d) == rs.target(p); });
      if (parallel > 1) out.insert("multi-edge");
    }
    if (m.faces().face_of(p) == m.faces().face_of(q))
      out.insert("edge with one face on both sides");
    for (Dart d : {p, q}) {
      const std::size_t s = m.faces().degree(m.faces().face_of(d));
      if (s == 1) out.insert("1-gon");
      if (s == 2) out.insert("2-gon");
    }
  }
  if (const std::size_t g = genus(rs); g > 0) out.insert(fmt::format("genus {}", g));
  if (count_components(rs) > 1) out.insert("several components");
  return {out.begin(), out.end()};
}

// ---- events -----------------------------------------------------------------------------

namespace {

std::string blank_numbers(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size() && out.size() < 120; ++i) {
    if (std::isdigit(static_cast<unsigned char>(s[i]))) {
      while (i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1]))) ++i;
      out += '#';
    } else if (s[i] == '\n') {
      break;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string op_word(const std::string& op) { return op.substr(0, op.find(' ')); }

}  // namespace

std::string Event::signature(const std::string& library) const {
  if (kind == "validator_rejects_valid" || kind == "validator_accepts_invalid")
    return library + "|" + kind + "|" + check + "|" + blank_numbers(actual);
  if (kind == "exception")
    return library + "|" + kind + "|" + check + "|" + op_word(op) + "|" + blank_numbers(actual);
  return library + "|" + kind + "|" + check + "|" + rule + "|" + op_word(op) + "|" + route;
}

Script decode_for(const Capabilities& caps, const std::vector<gen::Choice>& choices,
                  const DiffOptions& o, LockstepStats* stats,
                  std::vector<std::size_t>* choice_of_op) {
  const gen::CampaignOptions g = o.generator();
  const Capabilities domain = intersect(caps, o.domain);
  LinearMesh m;
  Script script;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    const gen::Choice& c = choices[i];
    bool reject = false;
    const Op op = gen::decode(c, m.rotations(), g, &reject);
    if (reject) continue;
    const std::string missing = unsupported_feature(domain, classify(m, op));
    if (!missing.empty()) {
      if (stats) ++stats->unsupported[missing];
      continue;
    }
    apply_op(m, op);
    script.push_back(op);
    if (choice_of_op) choice_of_op->push_back(i);
  }
  return script;
}

namespace {

/// What the worker is doing, for a crash report: 0 the operator, 1 reading the library's
/// structure, 2 the library's own checkers, 3 after the sequence (the leak check).
volatile int* g_phase_shared = nullptr;
void set_phase(int p) {
  if (g_phase_shared) *g_phase_shared = p;
}
constexpr const char* kPhaseNames[] = {"in the operator", "while reading the library's structure",
                                       "in the library's own checkers", "after the sequence"};
const char* phase_name(int p) { return kPhaseNames[p < 0 || p > 3 ? 0 : p]; }

/// Where a lockstep's operators come from: a fixed script, or choices decoded one at a time
/// against the reference as it is.
struct Source {
  const Script* script = nullptr;
  const std::vector<gen::Choice>* choices = nullptr;
  [[nodiscard]] std::size_t size() const { return script ? script->size() : choices->size(); }
};

/// What happened to each statement of the source, kept in shared memory by a worker so the
/// parent can rebuild the applied script after a crash.
enum Status : unsigned char { kNotReached = 0, kApplied = 1, kDeclined = 2, kSkipped = 3 };

struct Hooks {
  std::function<void(std::size_t, Status)> status;
  std::function<void(const Event&)> on_event;
};

/// The operator statement `i` of `src` makes on `ref`, or nullopt when it is skipped (a choice
/// the decoder rejects, or one with a feature the domain lacks: counted in `stats`).
std::optional<Op> op_at(const Source& src, std::size_t i, const LinearMesh& ref,
                        const gen::CampaignOptions& g, const Capabilities& domain,
                        LockstepStats* stats) {
  if (src.script) return (*src.script)[i];
  bool reject = false;
  const Op op = gen::decode((*src.choices)[i], ref.rotations(), g, &reject);
  if (reject) return std::nullopt;
  const std::string missing = unsupported_feature(domain, classify(ref, op));
  if (!missing.empty()) {
    if (stats) ++stats->unsupported[missing];
    return std::nullopt;
  }
  return op;
}

std::optional<Mismatch> compare_with(const RotationSystem& rs, const Adapter& adapter,
                                     const HoleFlags& holes) {
  if (auto cv = adapter.corner_view()) return compare(rs, *cv, holes);
  return compare(rs, adapter.view(), holes);
}

}  // namespace

std::vector<Event> check_state(const RotationSystem& rs, const Adapter& adapter,
                               const Event& base, bool library_verdicts, const HoleFlags& holes) {
  std::vector<Event> out;
  std::optional<Mismatch> mm;
  std::vector<LibraryVerdict> verdicts;
  try {
    set_phase(1);
    mm = compare_with(rs, adapter, holes);
    set_phase(2);
    if (library_verdicts) verdicts = adapter.verdicts();
  } catch (const std::exception& ex) {
    Event e = base;
    e.kind = "exception";
    e.check = "view";
    e.expected = "the library's structure can be read";
    e.actual = ex.what();
    out.push_back(std::move(e));
    return out;
  }
  if (mm) {
    if (mm->check == "structure" || mm->check == "corners")
      for (const LibraryVerdict& v : verdicts)
        if (v.valid) {
          Event e = base;
          e.kind = "validator_accepts_invalid";
          e.check = v.check;
          e.expected = "invalid: " + mm->actual;
          e.actual = "valid";
          out.push_back(std::move(e));
        }
    Event e = base;
    e.kind = "disagreement";
    e.check = mm->check;
    e.rule = mm->rule;
    e.expected = mm->expected;
    e.actual = mm->actual;
    out.push_back(std::move(e));
    return out;
  }
  for (const LibraryVerdict& v : verdicts)
    if (!v.valid) {
      Event e = base;
      e.kind = "validator_rejects_valid";
      e.check = v.check;
      e.expected = holes.any() ? "valid: the state equals the reference, a valid surface with holes"
                               : "valid: the state equals the reference, a valid closed surface";
      e.actual = v.message.empty() ? std::string("invalid") : v.message;
      out.push_back(std::move(e));
    }
  return out;
}

namespace {

LockstepResult lockstep(Adapter& adapter, const Source& src, const DiffOptions& o,
                        const Hooks& hooks) {
  LockstepResult r;
  std::set<std::string> seen;
  const std::string lib = adapter.name();
  const gen::CampaignOptions g = o.generator();
  const Capabilities domain = intersect(adapter.capabilities(), o.domain);
  auto emit = [&](Event e) {
    if (!seen.insert(e.signature(lib)).second && !e.fatal()) return;
    if (hooks.on_event) hooks.on_event(e);
    r.events.push_back(std::move(e));
  };
  auto status = [&](std::size_t i, Status st) {
    if (hooks.status) hooks.status(i, st);
  };
  LinearMesh ref;
  adapter.clear();
  for (std::size_t i = 0; i < src.size(); ++i) {
    if (src.choices && r.stats.operators >= o.sequence_length) break;
    const std::optional<Op> next = op_at(src, i, ref, g, domain, &r.stats);
    if (!next) {
      status(i, kSkipped);
      continue;
    }
    const Op& op = *next;
    status(i, kApplied);
    Event base;
    base.statement = r.script.size();
    base.op = to_string(op);
    const RotationSystem& rs = ref.rotations();
    Applied done;
    set_phase(0);
    try {
      switch (op.kind) {
        case OpKind::create_vertex:
          done = adapter.create_vertex(VertexId{rs.vertex_id_bound()});
          break;
        case OpKind::delete_vertex: done = adapter.delete_vertex(op.vertex); break;
        case OpKind::insert_edge:
          done = adapter.insert_edge(EdgeId{rs.edge_id_bound()}, op.c1, op.c2);
          break;
        case OpKind::delete_edge: done = adapter.delete_edge(op.edge); break;
      }
    } catch (const std::exception& ex) {
      r.script.push_back(op);
      r.source.push_back(i);
      base.kind = "exception";
      base.check = "operator";
      base.expected = "the operator completes";
      base.actual = ex.what();
      emit(base);
      return r;
    }
    if (!done.done) {
      // The reference skips it too. A script stops here: what follows may name its ids.
      status(i, kDeclined);
      ++r.stats.declined[done.reason.empty() ? std::string("(no reason given)") : done.reason];
      if (src.script) {
        r.declined_at = i;
        r.declined_reason = done.reason;
        return r;
      }
      continue;
    }
    base.route = done.route;
    apply_op(ref, op);  // throws TopologyError on a script that is not valid: an input error
    r.script.push_back(op);
    r.source.push_back(i);
    ++r.stats.operators;
    ++r.stats.routes[done.route];
    if (!done.then.empty()) ++r.stats.routes[done.then];

    std::vector<Event> found = check_state(ref.rotations(), adapter, base, o.library_verdicts);
    const bool fatal = !found.empty() && found.back().fatal();
    for (Event& e : found) emit(std::move(e));
    if (fatal) return r;
  }
  set_phase(3);
  return r;
}

}  // namespace

nlohmann::json to_json(const Event& e) {
  return {{"kind", e.kind},           {"check", e.check},  {"rule", e.rule},
          {"statement", e.statement}, {"op", e.op},        {"route", e.route},
          {"expected", e.expected},   {"actual", e.actual}};
}
Event event_of(const nlohmann::json& j) {
  Event e;
  e.kind = j.at("kind");
  e.check = j.at("check");
  e.rule = j.at("rule");
  e.statement = j.at("statement");
  e.op = j.at("op");
  e.route = j.at("route");
  e.expected = j.at("expected");
  e.actual = j.at("actual");
  return e;
}

namespace {

/// The operators a source made, given what happened to each statement (a worker's record).
void rebuild_script(const Source& src, const unsigned char* statuses, std::size_t upto,
                    const DiffOptions& o, LockstepResult& r) {
  const gen::CampaignOptions g = o.generator();
  LinearMesh ref;
  for (std::size_t i = 0; i < upto && i < src.size(); ++i) {
    if (statuses[i] != kApplied) continue;
    const std::optional<Op> op = op_at(src, i, ref, g, Capabilities{}, nullptr);
    if (!op) continue;
    r.script.push_back(*op);
    r.source.push_back(i);
    try {
      apply_op(ref, *op);
    } catch (const TopologyError&) {
      return;  // the statement it crashed in
    }
  }
}

}  // namespace

Event death_event(const WorkerExit& w, unsigned timeout_seconds, const std::string& phase) {
  Event e;
  e.log = w.log;
  const SanitizerReport san = sanitizer_report(w.log);
  const std::string frames = fmt::format("{}", fmt::join(w.frames, " < "));
  if (w.leaked) {
    e.kind = "leak";
    e.check = san.kind.empty() ? "LeakSanitizer: memory leak" : san.kind;
    e.rule = san.place;
  } else if (w.signal == SIGALRM) {
    e.kind = "hang";
    e.check = fmt::format("no answer within {} s", timeout_seconds);
  } else {
    e.kind = "crash";
    if (!san.kind.empty()) {
      e.check = san.kind;
      e.rule = san.place.empty() ? frames : san.place;
    } else {
      e.check = w.signal ? std::string(strsignal(w.signal))
                         : fmt::format("exit status {}", w.exit_status);
      e.rule = frames;
    }
  }
  e.route = phase;
  e.expected = "the operator and the comparison complete";
  e.actual = e.check + (e.rule.empty() ? "" : " at " + e.rule) + " " + phase;
  return e;
}

namespace {

LockstepResult isolated(const AdapterFactory& make, const Source& src, const DiffOptions& o) {
  if (!o.isolate) {
    auto adapter = make();
    return lockstep(*adapter, src, o, {});
  }
  // The worker writes one JSON line per event and a last line with its statistics; the
  // phase and what happened to each statement sit in shared memory, so a crash can name
  // its operator and the parent can rebuild the script up to it.
  struct Shared {
    int phase;
    std::size_t reached;  ///< statements reached (the one in progress included)
  };
  const std::size_t bytes = sizeof(Shared) + src.size() + 1;
  void* shared = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) throw std::runtime_error("mmap failed");
  auto* state = static_cast<volatile Shared*>(shared);
  auto* statuses = static_cast<unsigned char*>(shared) + sizeof(Shared);
  state->phase = 0;
  state->reached = 0;
  const WorkerExit w = run_worker(
      [&](int fd) {
        g_phase_shared = &state->phase;
        LockstepStats stats;
        std::string declined_reason;
        {
          auto adapter = make();
          Hooks hooks;
          hooks.status = [&](std::size_t i, Status st) {
            statuses[i] = st;
            state->reached = i + 1;
          };
          hooks.on_event = [&](const Event& e) { write_all(fd, to_json(e).dump() + "\n"); };
          const LockstepResult done = lockstep(*adapter, src, o, hooks);
          stats = done.stats;
          declined_reason = done.declined_reason;
        }
        set_phase(3);
        const nlohmann::json j = {{"operators", stats.operators},
                                  {"unsupported", stats.unsupported},
                                  {"declined", stats.declined},
                                  {"declined_reason", declined_reason},
                                  {"routes", stats.routes}};
        write_all(fd, nlohmann::json{{"stats", j}}.dump() + "\n");
      },
      o.timeout_seconds, o.leak_check);
  const std::string& out = w.output;
  const int phase = state->phase;
  const std::size_t reached = state->reached;

  LockstepResult r;
  bool finished = false;
  std::size_t line_start = 0;
  while (line_start < out.size()) {
    const std::size_t end = out.find('\n', line_start);
    if (end == std::string::npos) break;
    const auto j = nlohmann::json::parse(out.substr(line_start, end - line_start));
    line_start = end + 1;
    if (j.contains("stats")) {
      const auto& st = j["stats"];
      r.stats.operators = st["operators"];
      r.stats.unsupported = st["unsupported"].get<std::map<std::string, std::uint64_t>>();
      r.stats.declined = st["declined"].get<std::map<std::string, std::uint64_t>>();
      r.stats.routes = st["routes"].get<std::map<std::string, std::uint64_t>>();
      r.declined_reason = st["declined_reason"];
      finished = true;
    } else {
      r.events.push_back(event_of(j));
    }
  }
  rebuild_script(src, statuses, reached, o, r);
  if (src.script && reached > 0 && statuses[reached - 1] == kDeclined) r.declined_at = reached - 1;
  ::munmap(shared, bytes);
  if (finished && w.signal == 0 && w.exit_status == 0) return r;

  // The worker died (or leaked) in operator `at` of the applied script.
  const std::size_t at = r.script.empty() ? 0 : r.script.size() - 1;
  Event e = death_event(w, o.timeout_seconds, phase_name(phase));
  e.statement = at;
  e.op = r.script.empty() ? std::string("(before the first operator)") : to_string(r.script[at]);
  r.events.push_back(e);
  r.stats.operators = r.script.size();
  return r;
}

}  // namespace

LockstepResult run_lockstep(Adapter& adapter, const Script& script, const DiffOptions& o,
                            const std::function<void(std::size_t)>& at_statement) {
  Source src;
  src.script = &script;
  Hooks hooks;
  if (at_statement)
    hooks.status = [&](std::size_t i, Status st) {
      if (st == kApplied) at_statement(i);
    };
  return lockstep(adapter, src, o, hooks);
}

LockstepResult run_lockstep_choices(Adapter& adapter, const std::vector<gen::Choice>& choices,
                                    const DiffOptions& o) {
  Source src;
  src.choices = &choices;
  return lockstep(adapter, src, o, {});
}

LockstepResult run_lockstep_isolated(const AdapterFactory& make, const Script& script,
                                     const DiffOptions& o) {
  Source src;
  src.script = &script;
  return isolated(make, src, o);
}

LockstepResult run_lockstep_choices_isolated(const AdapterFactory& make,
                                             const std::vector<gen::Choice>& choices,
                                             const DiffOptions& o) {
  Source src;
  src.choices = &choices;
  return isolated(make, src, o);
}

void Adapter::load_with_holes(const RotationSystem& rs, const HoleFlags& holes) {
  if (holes.count(rs) != 0)
    throw std::invalid_argument(name() + ": this adapter loads closed surfaces only (no holes)");
  load(rs);
}

HalfEdgeView Adapter::view() const {
  if (auto cv = corner_view()) return half_edge_view(*cv);
  throw std::logic_error(name() + ": the adapter implements neither view() nor corner_view()");
}

}  // namespace topofuzz::diff
