#include "topofuzz/diff/engine.hpp"

#include <fmt/format.h>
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
#include "worker.hpp"

namespace topofuzz::diff {

gen::CampaignOptions DiffOptions::generator() const {
  gen::CampaignOptions g;
  g.seed = seed;
  g.max_vertices = max_vertices;
  g.max_edges = max_edges;
  g.sequence_length = sequence_length;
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
  if (degree == 1) f.one_gon = true;
  if (degree == 2) f.two_gon = true;
}

}  // namespace

Features classify(const LinearMesh& m, const Op& op) {
  Features f;
  const RotationSystem& rs = m.rotations();
  LinearMesh after = m;
  switch (op.kind) {
    case OpKind::create_vertex: break;
    case OpKind::delete_vertex: f.delete_vertex = true; break;
    case OpKind::insert_edge: {
      const VertexId a = rs.corner_vertex(op.c1), b = rs.corner_vertex(op.c2);
      f.self_loop = a == b;
      f.multi_edge = a != b && adjacent(rs, a, b);
      const InsertResult r = after.insert_edge(op.c1, op.c2);
      f.merge_faces = r.kind != InsertCase::split_face;
      const auto& faces = after.faces();
      note_degree(f, faces.degree(faces.face_of(Dart::plus(r.edge))));
      note_degree(f, faces.degree(faces.face_of(Dart::minus(r.edge))));
      break;
    }
    case OpKind::delete_edge: {
      f.same_face_delete =
          m.faces().face_of(Dart::plus(op.edge)) == m.faces().face_of(Dart::minus(op.edge));
      const DeleteResult r = after.delete_edge(op.edge);
      const auto& faces = after.faces();
      for (Corner c : {r.left_plus, r.left_minus})
        if (!c.is_vertex()) note_degree(f, faces.degree(faces.face_of(after.rotations(), c)));
      break;
    }
  }
  return f;
}

std::string unsupported_feature(const Capabilities& c, const Features& f) {
  if (f.self_loop && !c.self_loops) return "self_loop";
  if (f.multi_edge && !c.multi_edges) return "multi_edge";
  if (f.one_gon && !c.one_gons) return "one_gon";
  if (f.two_gon && !c.two_gons) return "two_gon";
  if (f.merge_faces && !c.merge_faces) return "merge_faces";
  if (f.same_face_delete && !c.same_face_delete) return "same_face_delete";
  if (f.delete_vertex && !c.delete_vertex) return "delete_vertex";
  return "";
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
  return library + "|" + kind + "|" + check + "|" + op_word(op) + "|" + route;
}

Script decode_for(const Capabilities& caps, const std::vector<gen::Choice>& choices,
                  const DiffOptions& o, LockstepStats* stats,
                  std::vector<std::size_t>* choice_of_op) {
  const gen::CampaignOptions g = o.generator();
  LinearMesh m;
  Script script;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    const gen::Choice& c = choices[i];
    bool reject = false;
    const Op op = gen::decode(c, m.rotations(), g, &reject);
    if (reject) continue;
    const std::string missing = unsupported_feature(caps, classify(m, op));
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
/// structure, 2 the library's own checkers.
int g_phase = 0;
volatile int* g_phase_shared = nullptr;
void set_phase(int p) {
  g_phase = p;
  if (g_phase_shared) *g_phase_shared = p;
}
constexpr const char* kPhaseNames[] = {"in the operator", "while reading the library's structure",
                                       "in the library's own checkers"};

LockstepResult lockstep(Adapter& adapter, const Script& script, const DiffOptions& o,
                        const std::function<void(std::size_t)>& at_statement,
                        const std::function<void(const Event&)>& on_event) {
  LockstepResult r;
  std::set<std::string> seen;
  const std::string lib = adapter.name();
  auto emit = [&](Event e) {
    if (!seen.insert(e.signature(lib)).second && !e.fatal()) return;
    if (on_event) on_event(e);
    r.events.push_back(std::move(e));
  };
  LinearMesh ref;
  adapter.clear();
  for (std::size_t i = 0; i < script.size(); ++i) {
    const Op& op = script[i];
    if (at_statement) at_statement(i);
    Event base;
    base.statement = i;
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
      base.kind = "exception";
      base.check = "operator";
      base.expected = "the operator completes";
      base.actual = ex.what();
      emit(base);
      return r;
    }
    if (!done.done) {
      ++r.stats.unsupported["declined: " + done.reason];
      return r;
    }
    base.route = done.route;
    apply_op(ref, op);  // throws TopologyError on a script that is not valid: an input error
    r.script.push_back(op);
    ++r.stats.operators;
    ++r.stats.routes[done.route];

    std::optional<Mismatch> mm;
    std::vector<LibraryVerdict> verdicts;
    try {
      set_phase(1);
      const HalfEdgeView view = adapter.view();
      mm = compare(ref.rotations(), view);
      set_phase(2);
      if (o.library_verdicts) verdicts = adapter.verdicts();
    } catch (const std::exception& ex) {
      base.kind = "exception";
      base.check = "view";
      base.expected = "the library's structure can be read";
      base.actual = ex.what();
      emit(base);
      return r;
    }
    if (mm) {
      if (mm->check == "structure")
        for (const LibraryVerdict& v : verdicts)
          if (v.valid) {
            Event e = base;
            e.kind = "validator_accepts_invalid";
            e.check = v.check;
            e.expected = "invalid: " + mm->actual;
            e.actual = "valid";
            emit(e);
          }
      Event e = base;
      e.kind = "disagreement";
      e.check = mm->check;
      e.expected = mm->expected;
      e.actual = mm->actual;
      emit(e);
      return r;
    }
    for (const LibraryVerdict& v : verdicts)
      if (!v.valid) {
        Event e = base;
        e.kind = "validator_rejects_valid";
        e.check = v.check;
        e.expected = "valid: the state equals the reference, a valid closed surface";
        e.actual = v.message.empty() ? std::string("invalid") : v.message;
        emit(e);
      }
  }
  return r;
}

nlohmann::json to_json(const Event& e) {
  return {{"kind", e.kind},   {"check", e.check},       {"statement", e.statement}, {"op", e.op},
          {"route", e.route}, {"expected", e.expected}, {"actual", e.actual}};
}
Event event_of(const nlohmann::json& j) {
  Event e;
  e.kind = j.at("kind");
  e.check = j.at("check");
  e.statement = j.at("statement");
  e.op = j.at("op");
  e.route = j.at("route");
  e.expected = j.at("expected");
  e.actual = j.at("actual");
  return e;
}

}  // namespace

LockstepResult run_lockstep(Adapter& adapter, const Script& script, const DiffOptions& o,
                            const std::function<void(std::size_t)>& at_statement) {
  return lockstep(adapter, script, o, at_statement, {});
}

LockstepResult run_lockstep_isolated(const AdapterFactory& make, const Script& script,
                                     const DiffOptions& o) {
  if (!o.isolate) {
    auto adapter = make();
    return run_lockstep(*adapter, script, o);
  }
  // The worker writes one JSON line per event and a last line with its statistics; the
  // index of the operator in progress sits in shared memory, so a crash can name it.
  struct Shared {
    std::size_t statement;
    int phase;
  };
  void* shared =
      ::mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) throw std::runtime_error("mmap failed");
  auto* state = static_cast<volatile Shared*>(shared);
  state->statement = 0;
  state->phase = 0;
  volatile std::size_t* current = &state->statement;
  const WorkerExit w = run_worker(
      [&](int fd) {
        g_phase_shared = &state->phase;
        auto adapter = make();
        const LockstepResult r = lockstep(
            *adapter, script, o, [&](std::size_t i) { *current = i; },
            [&](const Event& e) { write_all(fd, to_json(e).dump() + "\n"); });
        nlohmann::json stats = {{"operators", r.stats.operators},
                                {"unsupported", r.stats.unsupported},
                                {"routes", r.stats.routes},
                                {"applied", r.script.size()}};
        write_all(fd, nlohmann::json{{"stats", stats}}.dump() + "\n");
      },
      o.timeout_seconds);
  const std::string& out = w.output;
  const std::size_t at = *current;
  const int phase = state->phase;
  ::munmap(shared, sizeof(Shared));

  LockstepResult r;
  bool finished = false;
  std::size_t applied = 0;
  std::size_t line_start = 0;
  while (line_start < out.size()) {
    const std::size_t end = out.find('\n', line_start);
    if (end == std::string::npos) break;
    const auto j = nlohmann::json::parse(out.substr(line_start, end - line_start));
    line_start = end + 1;
    if (j.contains("stats")) {
      const auto& s = j["stats"];
      r.stats.operators = s["operators"];
      r.stats.unsupported = s["unsupported"].get<std::map<std::string, std::uint64_t>>();
      r.stats.routes = s["routes"].get<std::map<std::string, std::uint64_t>>();
      applied = s["applied"];
      finished = true;
    } else {
      r.events.push_back(event_of(j));
    }
  }
  if (finished && w.signal == 0 && w.exit_status == 0) {
    r.script.assign(script.begin(), script.begin() + static_cast<std::ptrdiff_t>(applied));
    return r;
  }
  // The worker died in operator `at`.
  Event e;
  e.statement = at;
  e.op = at < script.size() ? to_string(script[at]) : std::string("(after the last operator)");
  if (w.signal) {
    e.kind = w.signal == SIGALRM ? "hang" : "crash";
    e.check = w.signal == SIGALRM ? fmt::format("no answer within {} s", o.timeout_seconds)
                                  : std::string(strsignal(w.signal));
  } else {
    e.kind = "crash";
    e.check = fmt::format("exit status {}", w.exit_status);
  }
  e.expected = "the operator and the comparison complete";
  e.actual = e.check + " " + kPhaseNames[phase < 0 || phase > 2 ? 0 : phase];
  e.route = kPhaseNames[phase < 0 || phase > 2 ? 0 : phase];
  r.events.push_back(e);
  r.stats.operators = at;
  r.script.assign(script.begin(),
                  script.begin() + static_cast<std::ptrdiff_t>(std::min(at + 1, script.size())));
  return r;
}

}  // namespace topofuzz::diff
