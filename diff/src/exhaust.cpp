#include "topofuzz/diff/exhaust.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "internal.hpp"
#include "topofuzz/fuzz/shares.hpp"

namespace topofuzz::diff {

namespace {

using Clock = std::chrono::steady_clock;

/// What one case gave: its events and statistics (or, for the load check, its events).
struct CaseResult {
  std::size_t index = 0;  ///< into the cases
  bool load = false;      ///< the load check of the map whose first case this is
  LockstepResult run;
};

/// The state every case of a map starts from is the map's build: the first case of a map is an
/// instance on the map alone, so its script minus the last statement.
Script map_build(const exhaust::Case& first) {
  return Script(first.script.begin(), first.script.end() - 1);
}

/// Loads the map into the adapter and compares: the conversion topofuzz → library.
std::vector<Event> load_check(Adapter& adapter, const Script& build, bool verdicts) {
  LinearMesh ref;
  apply_script(ref, build);
  Event base;
  base.statement = build.empty() ? 0 : build.size() - 1;
  base.op = "load";
  base.route = "Adapter::load";
  try {
    adapter.clear();
    adapter.load(ref.rotations());
  } catch (const std::exception& ex) {
    base.kind = "exception";
    base.check = "load";
    base.expected = "the library holds the state";
    base.actual = ex.what();
    return {base};
  }
  return check_state(ref.rotations(), adapter, base, verdicts);
}

nlohmann::json result_json(const CaseResult& c) {
  nlohmann::json events = nlohmann::json::array();
  for (const Event& e : c.run.events) events.push_back(to_json(e));
  return {{"index", c.index},
          {"load", c.load},
          {"events", events},
          {"operators", c.run.stats.operators},
          {"declined", c.run.stats.declined},
          {"routes", c.run.stats.routes}};
}

CaseResult result_of(const nlohmann::json& j) {
  CaseResult c;
  c.index = j.at("index");
  c.load = j.at("load");
  for (const auto& e : j.at("events")) c.run.events.push_back(event_of(e));
  c.run.stats.operators = j.at("operators");
  c.run.stats.declined = j.at("declined").get<std::map<std::string, std::uint64_t>>();
  c.run.stats.routes = j.at("routes").get<std::map<std::string, std::uint64_t>>();
  return c;
}

/// Runs the cases `idx` of one map (the load check first) on a fresh adapter: in-process, or
/// in forked workers that go on after the case a worker died in.
std::vector<CaseResult> run_map(const AdapterFactory& make, const std::vector<exhaust::Case>& cases,
                                const std::vector<std::size_t>& idx, const Script& build,
                                const DiffOptions& o) {
  std::vector<CaseResult> out;
  // Runs steps `from` … (0 the load check, k + 1 the case idx[k]).
  auto work = [&](Adapter& adapter, std::size_t from,
                  const std::function<void(const CaseResult&)>& emit,
                  volatile std::size_t* current) {
    if (from == 0) {
      CaseResult c;
      c.load = true;
      c.index = idx.empty() ? 0 : idx.front();
      if (current) *current = 0;
      c.run.events = load_check(adapter, build, o.library_verdicts);
      emit(c);
    }
    for (std::size_t k = from == 0 ? 0 : from - 1; k < idx.size(); ++k) {
      if (current) *current = k + 1;
      CaseResult c;
      c.index = idx[k];
      c.run = run_lockstep(adapter, cases[idx[k]].script, o);
      emit(c);
    }
  };
  if (!o.isolate) {
    auto adapter = make();
    work(
        *adapter, 0, [&](const CaseResult& c) { out.push_back(c); }, nullptr);
    return out;
  }
  // Shared: the step in progress (0 the load check, k + 1 the case idx[k]).
  void* shared = ::mmap(nullptr, sizeof(std::size_t), PROT_READ | PROT_WRITE,
                        MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) throw std::runtime_error("mmap failed");
  auto* current = static_cast<volatile std::size_t*>(shared);
  std::size_t from = 0;  // in steps: 0 the load check, k + 1 the case idx[k]
  while (from <= idx.size()) {
    *current = from;
    // A map's cases share one alarm: generous, so only a case that hangs trips it.
    const auto timeout = static_cast<unsigned>(o.timeout_seconds + 2 * (idx.size() + 1 - from));
    const WorkerExit w = run_worker(
        [&](int fd) {
          auto adapter = make();
          work(
              *adapter, from,
              [&](const CaseResult& c) { write_all(fd, result_json(c).dump() + "\n"); }, current);
          write_all(fd, "{\"done\":true}\n");
        },
        timeout, o.leak_check);
    bool done = false;
    std::size_t pos = 0;
    while (pos < w.output.size()) {
      const std::size_t eol = w.output.find('\n', pos);
      if (eol == std::string::npos) break;
      const auto j = nlohmann::json::parse(w.output.substr(pos, eol - pos));
      pos = eol + 1;
      if (j.contains("done"))
        done = true;
      else
        out.push_back(result_of(j));
    }
    if (done && w.signal == 0 && w.exit_status == 0) break;
    // It died in step `at`: that step alone again, for its event (a lone worker names the
    // statement), then the rest in a new worker.
    const std::size_t at = *current;
    CaseResult c;
    if (at == 0) {
      c.load = true;
      c.index = idx.empty() ? 0 : idx.front();
      Event e = death_event(w, timeout, "while loading the state");
      e.op = "load";
      e.route = "Adapter::load";
      e.statement = build.empty() ? 0 : build.size() - 1;
      c.run.events.push_back(e);
    } else {
      c.index = idx[at - 1];
      c.run = run_lockstep_isolated(make, cases[c.index].script, o);
    }
    out.push_back(std::move(c));
    from = at + 1;
  }
  ::munmap(shared, sizeof(std::size_t));
  return out;
}

const Event* find_event(const LockstepResult& r, const std::string& library,
                        const std::string& sig) {
  for (const Event& e : r.events)
    if (e.signature(library) == sig) return &e;
  return nullptr;
}

}  // namespace

namespace {

/// The maps m with m % shares == share (all of them with one share).
ExhaustDiffResult run_share(
    const std::vector<AdapterFactory>& adapters, const std::vector<exhaust::Case>& cases,
    const DiffOptions& o,
    const std::function<void(std::size_t, std::size_t, std::size_t)>& progress, unsigned share,
    unsigned shares) {
  const auto start = Clock::now();
  ExhaustDiffResult r;
  std::set<std::string> signatures;
  // The cases of each map, in order.
  std::vector<std::pair<std::size_t, std::size_t>> maps;  // [begin, end) into cases
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (i == 0 || cases[i].map != cases[i - 1].map)
      maps.emplace_back(i, i + 1);
    else
      maps.back().second = i + 1;
  for (std::size_t a = 0; a < adapters.size(); ++a) {
    AdapterStats st;
    Capabilities caps;
    {
      auto probe = adapters[a]();
      st.name = probe->name();
      st.version = probe->version();
      caps = intersect(probe->capabilities(), o.domain);
    }
    const auto t0 = Clock::now();
    for (std::size_t m = 0; m < maps.size(); ++m) {
      if (m % shares != share) continue;
      std::vector<std::size_t> idx;
      for (std::size_t i = maps[m].first; i < maps[m].second; ++i) {
        LinearMesh ref;
        std::string missing;
        for (const Op& op : cases[i].script) {
          missing = unsupported_feature(caps, classify(ref, op));
          if (!missing.empty()) break;
          apply_op(ref, op);
        }
        if (missing.empty())
          idx.push_back(i);
        else
          ++st.unsupported[missing];
      }
      const Script build = map_build(cases[maps[m].first]);
      bool build_ok = true;
      {
        LinearMesh ref;
        for (const Op& op : build) {
          if (!unsupported_feature(caps, classify(ref, op)).empty()) build_ok = false;
          apply_op(ref, op);
        }
      }
      if (!build_ok && idx.empty()) {
        if (progress) progress(a, m + 1, maps.size());
        continue;
      }
      for (CaseResult& c : run_map(adapters[a], cases, idx, build, o)) {
        if (!c.load) {
          ++st.sequences;
          st.operators += c.run.stats.operators;
          for (const auto& [k, n] : c.run.stats.declined) st.declined[k] += n;
          for (const auto& [k, n] : c.run.stats.routes) st.routes[k] += n;
        }
        for (const Event& e : c.run.events) {
          const std::string sig = e.signature(st.name);
          if (!signatures.insert(sig).second) continue;
          const Script& script = c.load ? build : cases[c.index].script;
          Script body(script.begin(), script.begin() + static_cast<std::ptrdiff_t>(std::min(
                                                           e.statement + 1, script.size())));
          Event event = e;
          if (!c.load && o.shrink_operators && body.size() > 1) {
            DiffOptions trial = o;
            if (e.kind != "hang") trial.timeout_seconds = std::min(o.timeout_seconds, 2u);
            const auto fails = [&](const Script& s) {
              return find_event(run_lockstep_isolated(adapters[a], s, trial), st.name, sig) !=
                     nullptr;
            };
            if (fails(body)) {
              body = shrink_script(body, fails);
              const LockstepResult last = run_lockstep_isolated(adapters[a], body, trial);
              if (const Event* x = find_event(last, st.name, sig)) {
                event = *x;
                body.resize(std::min(body.size(), x->statement + 1));
              }
            }
          }
          Finding f;
          f.sequence = c.index;
          f.original_statements = e.statement + 1;
          f.seconds_to_find = std::chrono::duration<double>(Clock::now() - start).count();
          f.sequences_to_find = st.sequences;
          complete_finding(f, event, body, st, o);
          if (c.load)
            f.replay =
                "load the state of THIS_FILE into the library (Adapter::load): topofuzz "
                "exhaust --against " +
                st.name + " --max-edges " +
                std::to_string(
                    std::count_if(build.begin(), build.end(),
                                  [](const Op& x) { return x.kind == OpKind::insert_edge; })) +
                " does";
          r.findings.push_back(std::move(f));
        }
      }
      if (progress) progress(a, m + 1, maps.size());
    }
    st.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    r.adapters.push_back(std::move(st));
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

}  // namespace

ExhaustDiffResult run_exhaustive_diff(
    const std::vector<AdapterFactory>& adapters, const std::vector<exhaust::Case>& cases,
    const DiffOptions& o, unsigned jobs,
    const std::function<void(std::size_t, std::size_t, std::size_t)>& progress) {
  if (jobs <= 1 || !o.isolate) {
    ExhaustDiffResult r = run_share(adapters, cases, o, progress, 0, 1);
    order_findings(r.findings, r.adapters);
    return r;
  }
  // Forked shares, map m to share m mod jobs: each sends its statistics and findings as JSON
  // lines; a signature found by several keeps the finding of the earliest case (the smallest
  // maps come first), so the result does not depend on the number of jobs.
  const auto start = Clock::now();
  ExhaustDiffResult r;
  ShareResults merged(adapters.size(), jobs);
  std::vector<std::size_t> maps_done(adapters.size(), 0);
  std::size_t map_count = 0;
  for (std::size_t i = 0; i < cases.size(); ++i)
    map_count += i == 0 || cases[i].map != cases[i - 1].map;
  const std::vector<int> status = shares::run_shares(
      jobs,
      [&](unsigned w, int fd) {
        const ExhaustDiffResult mine = run_share(
            adapters, cases, o,
            [&](std::size_t a, std::size_t, std::size_t) {
              shares::write_line(fd, nlohmann::json{{"progress", a}}.dump() + "\n");
            },
            w, jobs);
        send_share_result(fd, mine.adapters, mine.findings);
      },
      [&](unsigned w, const std::string& line) {
        const auto j = nlohmann::json::parse(line);
        if (merged.take(w, j) || !j.contains("progress")) return;
        const std::size_t a = j["progress"];
        if (progress) progress(a, ++maps_done[a], map_count);
      });
  merged.check(status, "exhaust: libraries' share");
  r.adapters = merged.adapters;
  r.findings = merged.findings();
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

}  // namespace topofuzz::diff
