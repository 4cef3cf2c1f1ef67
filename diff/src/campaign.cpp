#include "topofuzz/diff/campaign.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>

#include "internal.hpp"
#include "topofuzz/diff/compare.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/formats/output.hpp"
#include "topofuzz/fuzz/shares.hpp"
#include "topofuzz/oracles/known_meshes.hpp"
#include "worker.hpp"

namespace topofuzz::diff {

namespace {

using Clock = std::chrono::steady_clock;

const Event* find_event(const LockstepResult& r, const std::string& library,
                        const std::string& signature) {
  for (const Event& e : r.events)
    if (e.signature(library) == signature) return &e;
  return nullptr;
}

std::string replay_args(const DiffOptions& o, const std::string& library) {
  const auto it = o.replay_args.find(library);
  return it != o.replay_args.end() ? it->second : "--against " + library;
}

/// `s` on one comment line: a library's multi-line message would end the comment.
std::string comment_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

std::string reproducer_text(const Finding& f, const Script& body,
                            const RotationSystem& final_state) {
  Event e = f.event;
  for (std::string* field : {&e.kind, &e.check, &e.rule, &e.op, &e.route, &e.expected, &e.actual})
    *field = comment_line(*field);
  std::string head = fmt::format(
      "# finding {} ({})\n# library: {} (adapter {})\n# kind: {}; check: {}\n# at operator {} "
      "({}){}\n"
      "# expected: {}\n# actual:   {}\n# shapes: {}\n# replay: {}\n",
      f.id, f.classification, f.version, f.library, e.kind,
      e.check + (e.rule.empty() ? "" : " (" + e.rule + ")"), e.statement, e.op,
      e.route.empty() ? "" : ", done by " + e.route, e.expected, e.actual,
      fmt::join(f.shapes, ", "), f.replay);
  std::string text = write_ops(body, expectation_of(final_state));
  const auto eol = text.find('\n');
  return text.substr(0, eol + 1) + head + text.substr(eol + 1);
}

}  // namespace

// ---- the campaign -----------------------------------------------------------------------

void complete_finding(Finding& f, const Event& event, const Script& body, const AdapterStats& st,
                      const DiffOptions& o) {
  f.signature = event.signature(st.name);
  f.library = st.name;
  f.version = st.version;
  f.event = event;
  f.id = fmt::format("{}-{}-{}", st.name, f.event.kind, hex8(f.signature));
  LinearMesh state;
  apply_script(state, body);
  f.shapes = shapes_of(state.rotations());
  f.statements = body.size();
  f.replay = "topofuzz diff " + replay_args(o, st.name) + " --replay THIS_FILE";
  classify_finding(f, o.policy);
  f.ops = reproducer_text(f, body, state.rotations());
}

LockstepResult replay(const AdapterFactory& make, const Script& script, const DiffOptions& o) {
  {
    LinearMesh check;  // an invalid script is an input error, not a finding
    apply_script(check, script);
  }
  return run_lockstep_isolated(make, script, o);
}

std::uint64_t AdapterStats::declined_total() const {
  std::uint64_t n = 0;
  for (const auto& [k, v] : declined) n += v;
  return n;
}

bool AdapterStats::declines_dominate() const {
  const std::uint64_t d = declined_total();
  return d > 0 && 4 * d > operators + d;
}

namespace {

DiffResult run_parallel(const std::vector<AdapterFactory>& adapters, const DiffOptions& o,
                        const DiffProgress& progress) {
  const auto start = Clock::now();
  const unsigned jobs = o.jobs;
  DiffResult r;
  r.seed = o.seed;
  ShareResults merged(adapters.size(), jobs);
  std::vector<std::vector<std::uint64_t>> live(jobs,
                                               std::vector<std::uint64_t>(adapters.size(), 0));
  auto last = start;
  const std::vector<int> status = shares::run_shares(
      jobs,
      [&](unsigned w, int fd) {
        DiffOptions mine = o;
        mine.jobs = 1;
        mine.share = w;
        mine.shares = jobs;
        mine.max_operators = shares::part_of(o.max_operators, jobs, w);
        DiffResult mr;
        if (!o.max_operators || mine.max_operators > 0)
          mr = run_diff_campaign(adapters, mine, [&](const DiffResult& x, bool) {
            nlohmann::json ops = nlohmann::json::array();
            for (const AdapterStats& a : x.adapters) ops.push_back(a.operators);
            shares::write_line(fd, nlohmann::json{{"progress", ops}}.dump() + "\n");
          });
        send_share_result(fd, mr.adapters, mr.findings);
      },
      [&](unsigned w, const std::string& line) {
        const auto j = nlohmann::json::parse(line);
        if (merged.take(w, j) || !j.contains("progress")) return;
        live[w] = j["progress"].get<std::vector<std::uint64_t>>();
        live[w].resize(adapters.size(), 0);
        if (progress && std::chrono::duration<double>(Clock::now() - last).count() >= 0.25) {
          last = Clock::now();
          DiffResult now = r;
          now.adapters = merged.adapters;
          for (std::size_t a = 0; a < adapters.size(); ++a)
            for (const auto& l : live) now.adapters[a].operators += l[a];
          now.seconds = std::chrono::duration<double>(Clock::now() - start).count();
          for (auto& a : now.adapters) a.seconds = now.seconds;
          progress(now, false);
        }
      });
  merged.check(status, "diff: campaign process");
  r.adapters = merged.adapters;
  r.findings = merged.findings();
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (progress) progress(r, true);
  return r;
}

}  // namespace

DiffResult run_diff_campaign(const std::vector<AdapterFactory>& adapters, const DiffOptions& o,
                             const DiffProgress& progress) {
  if (o.jobs > 1 && o.isolate && o.shares == 1) return run_parallel(adapters, o, progress);
  DiffResult r;
  r.seed = o.seed;
  for (const auto& make : adapters) {
    auto a = make();
    AdapterStats st;
    st.name = a->name();
    st.version = a->version();
    r.adapters.push_back(st);
  }
  std::set<std::string> signatures;
  const auto start = Clock::now();
  auto last = start;
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  for (std::uint64_t seq = 0;; ++seq) {
    if (o.max_seconds > 0 && elapsed() >= o.max_seconds) break;
    if (o.max_operators &&
        std::all_of(r.adapters.begin(), r.adapters.end(),
                    [&](const AdapterStats& s) { return s.operators >= o.max_operators; }))
      break;
    const auto choices =
        gen::random_choices(gen::sequence_seed(o.seed, seq * o.shares + o.share),
                            o.sequence_length * DiffOptions::kDrawsPerOperator, false);
    for (std::size_t a = 0; a < adapters.size(); ++a) {
      AdapterStats& st = r.adapters[a];
      if (o.max_operators && st.operators >= o.max_operators) continue;
      const auto t0 = Clock::now();
      const LockstepResult res = run_lockstep_choices_isolated(adapters[a], choices, o);
      st.seconds +=
          std::chrono::duration<double>(Clock::now() - t0).count();  // shrinking not counted
      ++st.sequences;
      st.operators += res.stats.operators;
      for (const auto& [k, n] : res.stats.unsupported) st.unsupported[k] += n;
      for (const auto& [k, n] : res.stats.declined) st.declined[k] += n;
      for (const auto& [k, n] : res.stats.routes) st.routes[k] += n;
      for (const Event& e : res.events) {
        const std::string sig = e.signature(st.name);
        if (!signatures.insert(sig).second) continue;
        Finding f;
        f.seconds_to_find = elapsed();
        f.sequences_to_find = st.sequences;
        const auto t_shrink = Clock::now();
        // A trial that hangs does not reproduce anything but a hang: unless the finding is
        // one, trials get a short alarm (a corrupted structure often loops).
        DiffOptions trial = o;
        if (e.kind != "hang") trial.timeout_seconds = std::min(o.timeout_seconds, 2u);
        // 1. Choices: the prefix up to the event, then delta debugging over the choice list.
        std::vector<gen::Choice> prefix = choices;
        if (e.statement < res.source.size()) prefix.resize(res.source[e.statement] + 1);
        const auto fails = [&](const std::vector<gen::Choice>& c) {
          return find_event(run_lockstep_choices_isolated(adapters[a], c, trial), st.name, sig) !=
                 nullptr;
        };
        const auto small = fails(prefix) ? gen::shrink(prefix, fails) : prefix;
        const LockstepResult again = run_lockstep_choices_isolated(adapters[a], small, trial);
        const Event* ev = find_event(again, st.name, sig);
        const Script& source = ev ? again.script : res.script;
        const std::size_t upto = (ev ? ev->statement : e.statement) + 1;
        Script body(source.begin(),
                    source.begin() + static_cast<std::ptrdiff_t>(std::min(upto, source.size())));
        Event event = ev ? *ev : e;
        // 2. Operators: statements, unrelated components, ids and corners.
        if (o.shrink_operators) {
          const auto script_fails = [&](const Script& s) {
            return find_event(run_lockstep_isolated(adapters[a], s, trial), st.name, sig) !=
                   nullptr;
          };
          if (script_fails(body)) {
            body = shrink_script(body, script_fails);
            const LockstepResult last_run = run_lockstep_isolated(adapters[a], body, trial);
            if (const Event* x = find_event(last_run, st.name, sig)) {
              event = *x;
              body.resize(std::min(body.size(), x->statement + 1));
            }
          }
        }
        f.seconds_to_shrink = std::chrono::duration<double>(Clock::now() - t_shrink).count();
        f.sequence = seq * o.shares + o.share;
        f.original_statements = e.statement + 1;
        complete_finding(f, event, body, st, o);
        r.findings.push_back(std::move(f));
        if (o.stop_at_first_finding) break;
      }
    }
    if (o.stop_at_first_finding && !r.findings.empty()) break;
    if (progress && std::chrono::duration<double>(Clock::now() - last).count() >= 0.25) {
      last = Clock::now();
      r.seconds = elapsed();
      progress(r, false);
    }
  }
  r.seconds = elapsed();
  if (progress) progress(r, true);
  return r;
}

nlohmann::json finding_json(const Finding& f) {
  return {{"id", f.id},
          {"signature", f.signature},
          {"library", f.library},
          {"version", f.version},
          {"event", to_json(f.event)},
          {"log", f.event.log},
          {"shapes", f.shapes},
          {"ops", f.ops},
          {"statements", f.statements},
          {"original_statements", f.original_statements},
          {"sequence", f.sequence},
          {"seconds_to_find", f.seconds_to_find},
          {"sequences_to_find", f.sequences_to_find},
          {"seconds_to_shrink", f.seconds_to_shrink},
          {"replay", f.replay},
          {"classification", f.classification},
          {"explanation", f.explanation}};
}

Finding finding_of(const nlohmann::json& j) {
  Finding f;
  f.id = j.at("id");
  f.signature = j.at("signature");
  f.library = j.at("library");
  f.version = j.at("version");
  f.event = event_of(j.at("event"));
  f.event.log = j.at("log");
  f.shapes = j.at("shapes").get<std::vector<std::string>>();
  f.ops = j.at("ops");
  f.statements = j.at("statements");
  f.original_statements = j.at("original_statements");
  f.sequence = j.at("sequence");
  f.seconds_to_find = j.at("seconds_to_find");
  f.sequences_to_find = j.at("sequences_to_find");
  f.seconds_to_shrink = j.at("seconds_to_shrink");
  f.replay = j.at("replay");
  f.classification = j.at("classification");
  f.explanation = j.at("explanation");
  return f;
}

nlohmann::json stats_json(const AdapterStats& a) {
  return {{"name", a.name},           {"version", a.version}, {"operators", a.operators},
          {"sequences", a.sequences}, {"seconds", a.seconds}, {"unsupported", a.unsupported},
          {"declined", a.declined},   {"routes", a.routes}};
}

void add_stats(AdapterStats& into, const nlohmann::json& j) {
  into.name = j.at("name");
  into.version = j.at("version");
  into.operators += j.at("operators").get<std::uint64_t>();
  into.sequences += j.at("sequences").get<std::uint64_t>();
  into.seconds += j.at("seconds").get<double>();
  for (const auto* key : {"unsupported", "declined", "routes"}) {
    auto& m = std::string(key) == "unsupported" ? into.unsupported
              : std::string(key) == "declined"  ? into.declined
                                                : into.routes;
    for (const auto& [k, n] : j.at(key).get<std::map<std::string, std::uint64_t>>()) m[k] += n;
  }
}

bool ShareResults::take(unsigned share, const nlohmann::json& j) {
  if (j.contains("stats")) {
    add_stats(adapters.at(stats_seen.at(share)++), j["stats"]);
  } else if (j.contains("finding")) {
    Finding f = finding_of(j["finding"]);
    auto it = by_signature.find(f.signature);
    if (it == by_signature.end())
      by_signature.emplace(f.signature, std::move(f));
    else if (f.sequence < it->second.sequence)
      it->second = std::move(f);
  } else if (j.contains("done")) {
    finished.at(share) = true;
  } else {
    return false;
  }
  return true;
}

void ShareResults::check(const std::vector<int>& status, const std::string& what) const {
  for (std::size_t w = 0; w < finished.size(); ++w)
    if (!finished[w] || status.at(w) != 0)
      throw std::runtime_error(what + " " + std::to_string(w) + " of " +
                               std::to_string(finished.size()) + " died (status " +
                               std::to_string(status.at(w)) + ")");
}

std::vector<Finding> ShareResults::findings() const {
  std::vector<Finding> out;
  for (const auto& [sig, f] : by_signature) out.push_back(f);
  order_findings(out, adapters);
  return out;
}

void send_share_result(int fd, const std::vector<AdapterStats>& adapters,
                       const std::vector<Finding>& findings) {
  for (const AdapterStats& a : adapters)
    shares::write_line(fd, nlohmann::json{{"stats", stats_json(a)}}.dump() + "\n");
  for (const Finding& f : findings)
    shares::write_line(fd, nlohmann::json{{"finding", finding_json(f)}}.dump() + "\n");
  shares::write_line(fd, "{\"done\":true}\n");
}

void order_findings(std::vector<Finding>& findings, const std::vector<AdapterStats>& adapters) {
  std::vector<std::string> order;
  for (const AdapterStats& a : adapters) order.push_back(a.name);
  auto rank = [&](const Finding& f) {
    return std::find(order.begin(), order.end(), f.library) - order.begin();
  };
  std::stable_sort(findings.begin(), findings.end(), [&](const Finding& a, const Finding& b) {
    return std::make_tuple(rank(a), a.sequence, a.id) < std::make_tuple(rank(b), b.sequence, b.id);
  });
}

// ---- what is known about the libraries ----------------------------------------------------

const std::vector<FindingRule>& builtin_rules() {
  struct Known {
    const char* library;
    const char* kind;
    const char* check;
    const char* contains;
    const char* route;
    const char* classification;
    const char* explanation;
  };
  static const Known table[] = {
#include "known_findings.inc"
  };
  static const std::vector<FindingRule> rules = [] {
    std::vector<FindingRule> out;
    for (const Known& k : table) {
      FindingRule rule;
      rule.library = k.library;
      rule.kind = k.kind;
      rule.check = k.check;
      rule.contains = k.contains;
      rule.route = k.route;
      rule.classification = k.classification;
      rule.explanation = k.explanation;
      out.push_back(std::move(rule));
    }
    return out;
  }();
  return rules;
}

namespace {

bool matches(const FindingRule& k, const Finding& f) {
  if (!k.id.empty() && f.id != k.id) return false;
  if (!k.library.empty() && f.library != k.library) return false;
  if (!k.kind.empty() && f.event.kind != k.kind) return false;
  if (f.event.check.rfind(k.check, 0) != 0) return false;
  if (!k.rule.empty() && f.event.rule != k.rule) return false;
  if (f.event.actual.find(k.contains) == std::string::npos) return false;
  const std::string where = f.event.route.empty() ? f.event.op : f.event.route;
  return where.find(k.route) != std::string::npos;
}

constexpr const char* kClassifications[] = {"bug",      "limitation",     "convention",
                                            "expected", "outside_domain", "unclassified"};
constexpr const char* kRuleKeys[] = {"id",       "library", "kind",           "check",      "rule",
                                     "contains", "route",   "classification", "explanation"};

std::string FindingRule::*rule_field(std::string_view key) {
  if (key == "id") return &FindingRule::id;
  if (key == "library") return &FindingRule::library;
  if (key == "kind") return &FindingRule::kind;
  if (key == "check") return &FindingRule::check;
  if (key == "rule") return &FindingRule::rule;
  if (key == "contains") return &FindingRule::contains;
  if (key == "route") return &FindingRule::route;
  if (key == "classification") return &FindingRule::classification;
  if (key == "explanation") return &FindingRule::explanation;
  return nullptr;
}

}  // namespace

void classify_finding(Finding& f, const std::vector<FindingRule>& policy) {
  for (const auto* rules : {&policy, &builtin_rules()})
    for (const FindingRule& k : *rules)
      if (matches(k, f)) {
        f.classification = k.classification;
        f.explanation = k.explanation;
        return;
      }
  f.classification = "unclassified";
  f.explanation =
      "Not yet analysed: read the reproducer and add a rule to your findings policy file "
      "(topofuzz diff --policy FILE; docs/findings-policy.md).";
}

std::vector<FindingRule> read_policy(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path + ":0: cannot open the findings policy: " + std::strerror(errno));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t byte = std::min<std::size_t>(e.byte, text.size());
    const auto line =
        1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n');
    throw std::runtime_error(fmt::format("{}:{}: not JSON: {}", path, line, e.what()));
  }
  auto fail = [&](const std::string& why) { return std::runtime_error(path + ":0: " + why); };
  if (!j.is_object() || !j.contains("rules") || !j["rules"].is_array())
    throw fail("a findings policy is an object with a \"rules\" array");
  std::vector<FindingRule> out;
  for (std::size_t i = 0; i < j["rules"].size(); ++i) {
    const auto& r = j["rules"][i];
    if (!r.is_object()) throw fail(fmt::format("rule {} is not an object", i));
    FindingRule rule;
    for (const auto& [key, value] : r.items()) {
      auto field = rule_field(key);
      if (!field)
        throw fail(fmt::format("rule {}: unknown key \"{}\" (known: {})", i, key,
                               fmt::join(kRuleKeys, ", ")));
      if (!value.is_string()) throw fail(fmt::format("rule {}: \"{}\" must be a string", i, key));
      rule.*field = value.get<std::string>();
    }
    if (std::find(std::begin(kClassifications), std::end(kClassifications), rule.classification) ==
        std::end(kClassifications))
      throw fail(fmt::format("rule {}: classification \"{}\" is not one of {}", i,
                             rule.classification, fmt::join(kClassifications, ", ")));
    if (rule.explanation.empty()) throw fail(fmt::format("rule {}: an explanation is required", i));
    out.push_back(std::move(rule));
  }
  return out;
}

std::string policy_json(const std::vector<FindingRule>& rules) {
  nlohmann::json j = {{"rules", nlohmann::json::array()}};
  for (const FindingRule& r : rules) {
    nlohmann::json o = nlohmann::json::object();
    for (const char* key : kRuleKeys)
      if (!(r.*rule_field(key)).empty()) o[key] = r.*rule_field(key);
    j["rules"].push_back(std::move(o));
  }
  return j.dump(2) + "\n";
}

// ---- validators on corrupted structures ---------------------------------------------------

namespace {

/// Runs `work` in a forked worker; its output, or "crash: <signal>" / "hang".
std::string in_worker(const std::function<std::string()>& work, unsigned timeout) {
  const WorkerExit w = run_worker(
      [&](int fd) {
        std::string out;
        try {
          out = "ok:" + work();
        } catch (const std::exception& e) {
          out = std::string("exception: ") + e.what();
        }
        write_all(fd, out);
      },
      timeout);
  if (w.signal)
    return w.signal == SIGALRM ? std::string("hang") : std::string("crash: ") + strsignal(w.signal);
  return w.output;
}

nlohmann::json view_json(const HalfEdgeView& v) {
  return {{"origin", v.origin},
          {"next", v.next},
          {"twin", v.twin},
          {"face", v.face},
          {"vertex_out", v.vertex_out},
          {"face_halfedge", v.face_halfedge}};
}

}  // namespace

std::vector<std::pair<std::string, RotationSystem>> corruption_meshes() {
  std::vector<std::pair<std::string, RotationSystem>> out;
  for (const KnownMesh& k : known_meshes()) {
    if (k.name == "point-sphere" || k.name.find("genus") != std::string::npos) continue;
    ImplicitMesh m;
    apply_script(m, k.script);
    out.emplace_back(k.name, m.rotations());
  }
  {  // a point-sphere beside a triangle
    ImplicitMesh m;
    for (int i = 0; i < 4; ++i) m.create_vertex();
    const auto e0 =
        m.insert_edge(Corner::at_vertex(VertexId{0}), Corner::at_vertex(VertexId{1})).edge;
    const auto e1 =
        m.insert_edge(Corner::after(Dart::minus(e0)), Corner::at_vertex(VertexId{2})).edge;
    m.insert_edge(Corner::after(Dart::minus(e1)), Corner::after(Dart::plus(e0)));
    out.emplace_back("triangle beside a point-sphere", m.rotations());
  }
  return out;
}

std::vector<JudgeRow> judge_corruptions(
    const std::vector<AdapterFactory>& adapters,
    const std::vector<std::pair<std::string, RotationSystem>>& meshes, unsigned timeout,
    std::vector<Finding>* findings) {
  std::vector<JudgeRow> rows;
  std::set<std::string> seen;
  std::vector<std::pair<std::string, std::string>> names;
  for (const auto& make : adapters) {
    auto a = make();
    names.emplace_back(a->name(), a->version());
  }
  std::set<std::pair<std::size_t, Corruption>>
      hung;  // a checker that hung once is not run again on that corruption
  for (const auto& [mesh, rs] : meshes) {
    const HalfEdgeView valid = reference_view(rs);
    for (Corruption c : kCorruptions) {
      const auto bad = corrupt(valid, c, 0x5eed ^ valid.next.size());
      if (!bad) continue;
      JudgeRow row;
      row.mesh = mesh;
      row.corruption = std::string(to_string(c));
      const Verdict tv = validate_half_edge(to_structure(*bad));
      row.topofuzz = tv ? "rejects: " + tv->rule : std::string("accepts");
      for (std::size_t i = 0; i < adapters.size(); ++i) {
        if (hung.count({i, c})) {
          row.libraries.emplace_back(names[i].first, "not run: hung on an earlier mesh");
          continue;
        }
        const std::string out = in_worker(
            [&] {
              const RawJudgement j = adapters[i]()->judge(*bad);
              nlohmann::json v = nlohmann::json::array();
              for (const auto& x : j.verdicts)
                v.push_back({{"check", x.check}, {"valid", x.valid}, {"message", x.message}});
              return nlohmann::json{
                  {"representable", j.representable}, {"why_not", j.why_not}, {"verdicts", v}}
                  .dump();
            },
            timeout);
        if (out.rfind("ok:", 0) != 0) {
          row.libraries.emplace_back(names[i].first, out);
          if (out == "hang") hung.insert({i, c});
          if (findings && (out == "hang" || out.rfind("crash", 0) == 0)) {
            Finding f;
            f.library = names[i].first;
            f.version = names[i].second;
            f.event.kind = out == "hang" ? "validator_hang" : "validator_crash";
            f.event.check = "the library's checkers on a corrupted structure";
            f.event.op = "(a corrupted " + row.corruption + " structure)";
            f.event.expected = "a verdict (the structure is invalid: " +
                               (tv ? tv->to_string() : std::string("?")) + ")";
            f.event.actual = out == "hang" ? fmt::format("no verdict within {} s", timeout) : out;
            f.signature = f.library + "|" + f.event.kind + "|" + row.corruption;
            if (seen.insert(f.signature).second) {
              f.id = fmt::format("{}-{}-{}", f.library, f.event.kind, hex8(f.signature));
              f.shapes = {"corruption " + row.corruption + " of " + mesh};
              classify_finding(f);
              f.ops = view_json(*bad).dump(1) + "\n";
              findings->push_back(std::move(f));
            }
          }
          continue;
        }
        const auto j = nlohmann::json::parse(out.substr(3));
        if (!j["representable"].get<bool>()) {
          row.libraries.emplace_back(names[i].first,
                                     "not representable: " + j["why_not"].get<std::string>());
          continue;
        }
        for (const auto& v : j["verdicts"]) {
          const bool ok = v["valid"];
          row.libraries.emplace_back(v["check"].get<std::string>(), ok ? "accepts" : "rejects");
          if (ok && tv && findings) {
            Finding f;
            f.library = names[i].first;
            f.version = names[i].second;
            f.event.kind = "validator_accepts_invalid";
            f.event.check = v["check"];
            f.event.op = "(a corrupted " + row.corruption + " structure)";
            f.event.expected = "invalid: " + tv->to_string();
            f.event.actual = "valid";
            f.signature =
                f.library + "|validator_accepts_invalid|" + f.event.check + "|" + row.corruption;
            if (!seen.insert(f.signature).second) continue;
            f.id = fmt::format("{}-validator_accepts_invalid-{}", f.library, hex8(f.signature));
            f.shapes = {"corruption " + row.corruption + " of " + mesh};
            classify_finding(f);
            f.ops = view_json(*bad).dump(1) + "\n";  // the structure itself is the reproducer
            findings->push_back(std::move(f));
          }
        }
      }
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

// ---- the report ---------------------------------------------------------------------------

namespace {

std::string replay_line(const Finding& f, const std::string& dir) {
  if (f.replay.empty() || f.reproducer.empty()) return "";
  std::string line = f.replay;
  const std::string path = (std::filesystem::path(dir) / f.reproducer).string();
  const auto at = line.find("THIS_FILE");
  if (at != std::string::npos) line.replace(at, 9, path);
  return line;
}

std::string counts_text(const std::map<std::string, std::uint64_t>& m) {
  std::string out;
  for (const auto& [k, n] : m) out += fmt::format("{}{} {}", out.empty() ? "" : ", ", k, n);
  return out.empty() ? "none" : out;
}

}  // namespace

std::set<std::string> read_baseline(const std::string& path) {
  std::set<std::string> out;
  std::ifstream in(path);
  if (!in) return out;
  try {
    const auto j = nlohmann::json::parse(in);
    for (const auto& f : j.at("findings")) out.insert(f.at("signature").get<std::string>());
  } catch (const std::exception&) {
    throw std::runtime_error(
        path + ": not a findings index (expected {\"findings\": [{\"signature\": …}]})");
  }
  return out;
}

void write_findings(const std::string& dir, DiffResult& r, const std::vector<JudgeRow>& judged,
                    const std::string& command_line) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  for (const auto& a : r.adapters) {  // stale reproducers of earlier runs go
    const fs::path sub = fs::path(dir) / a.name;
    if (fs::exists(sub))
      for (const auto& p : fs::directory_iterator(sub))
        if (p.path().extension() == ".ops" || p.path().extension() == ".json") fs::remove(p.path());
  }
  std::sort(r.findings.begin(), r.findings.end(),
            [](const Finding& a, const Finding& b) { return a.id < b.id; });
  nlohmann::json index;
  index["generated_by"] = command_line;
  index["seed"] = r.seed;
  index["seconds"] = r.seconds;
  for (const auto& a : r.adapters)
    index["adapters"].push_back(
        {{"name", a.name},
         {"version", a.version},
         {"operators", a.operators},
         {"sequences", a.sequences},
         {"seconds", a.seconds},
         {"operators_per_second", a.seconds > 0 ? a.operators / a.seconds : 0.0},
         {"unsupported", a.unsupported},
         {"declined", a.declined},
         {"declines_dominate", a.declines_dominate()},
         {"routes", a.routes}});
  index["findings"] = nlohmann::json::array();
  for (Finding& f : r.findings) {
    fs::create_directories(fs::path(dir) / f.library);
    const bool is_ops = f.ops.rfind("topofuzz-ops", 0) == 0;
    f.reproducer = f.library + "/" + f.id + (is_ops ? ".ops" : ".json");
    write_file_atomically((fs::path(dir) / f.reproducer).string(), f.ops);
    const fs::path standalone = fs::path(dir) / "standalone" / (f.id + ".cpp");
    if (fs::exists(standalone)) f.standalone = "standalone/" + f.id + ".cpp";
    index["findings"].push_back({{"id", f.id},
                                 {"signature", f.signature},
                                 {"library", f.library},
                                 {"version", f.version},
                                 {"kind", f.event.kind},
                                 {"check", f.event.check},
                                 {"rule", f.event.rule},
                                 {"operator_index", f.event.statement},
                                 {"operator", f.event.op},
                                 {"route", f.event.route},
                                 {"expected", f.event.expected},
                                 {"actual", f.event.actual},
                                 {"shapes", f.shapes},
                                 {"statements", f.statements},
                                 {"original_statements", f.original_statements},
                                 {"seconds_to_find", f.seconds_to_find},
                                 {"sequences_to_find", f.sequences_to_find},
                                 {"seconds_to_shrink", f.seconds_to_shrink},
                                 {"replay", replay_line(f, dir)},
                                 {"log", f.event.log.substr(0, 4096)},
                                 {"classification", f.classification},
                                 {"explanation", f.explanation},
                                 {"known", f.known},
                                 {"reproducer", f.reproducer},
                                 {"standalone", f.standalone}});
  }
  index["validators"] = nlohmann::json::array();
  for (const JudgeRow& row : judged) {
    nlohmann::json libs = nlohmann::json::object();
    for (const auto& [k, v] : row.libraries) libs[k] = v;
    index["validators"].push_back({{"mesh", row.mesh},
                                   {"corruption", row.corruption},
                                   {"topofuzz", row.topofuzz},
                                   {"libraries", libs}});
  }
  write_file_atomically((fs::path(dir) / "index.json").string(), index.dump(2) + "\n");

  // findings.md
  std::string md = "# Differential findings\n\n";
  md += fmt::format(
      "Written by `{}` (seed {}, {:.0f} s). Each finding is shrunk to a minimal reproducer; "
      "`index.json` holds the same data for tools.\n\n",
      command_line, r.seed, r.seconds);
  md +=
      "| adapter | library | operators | sequences | operators/s | not drawn (undeclared) | "
      "declined by the adapter |\n|---|---|---|---|---|---|---|\n";
  for (const auto& a : r.adapters)
    md += fmt::format("| {} | {} | {} | {} | {:.0f} | {} | {} |\n", a.name, a.version, a.operators,
                      a.sequences, a.seconds > 0 ? a.operators / a.seconds : 0.0,
                      counts_text(a.unsupported), counts_text(a.declined));
  for (const auto& a : r.adapters)
    if (a.declines_dominate())
      md += fmt::format(
          "\n**Warning:** {} declined {} of the {} operator instances drawn for it. Declared "
          "capabilities (Capabilities) keep the generator inside the domain at no cost; "
          "declines only skip.\n",
          a.name, a.declined_total(), a.declined_total() + a.operators);
  md += "\nHow the adapters did the operators:\n\n";
  for (const auto& a : r.adapters)
    for (const auto& [route, n] : a.routes) md += fmt::format("- {}: {} × {}\n", a.name, n, route);
  md += fmt::format("\n## Findings ({})\n\n", r.findings.size());
  if (r.findings.empty()) md += "None: every adapter agreed with the reference on every state.\n";
  md += "| id | kind | check | classification | reproducer |\n|---|---|---|---|---|\n";
  for (const Finding& f : r.findings)
    md += fmt::format("| [{}](#{}) | {} | {} | {} | [{}]({}) |\n", f.id, f.id, f.event.kind,
                      f.event.check, f.classification, f.reproducer, f.reproducer);
  for (const Finding& f : r.findings) {
    md += fmt::format("\n### {}\n\n", f.id);
    md += fmt::format("- library: {} (adapter `{}`)\n- kind: {}; check: `{}`\n", f.version,
                      f.library, f.event.kind, f.event.check);
    md += fmt::format("- at operator {}: `{}`{}\n", f.event.statement, f.event.op,
                      f.event.route.empty() ? "" : " (done by " + f.event.route + ")");
    md += fmt::format("- expected: {}\n- actual: {}\n", f.event.expected, f.event.actual);
    if (!f.shapes.empty()) md += fmt::format("- state: {}\n", fmt::join(f.shapes, ", "));
    if (f.original_statements)
      md += fmt::format("- reproducer: [{}]({}), {} operators (shrunk from {})\n", f.reproducer,
                        f.reproducer, f.statements, f.original_statements);
    else
      md += fmt::format("- reproducer: [{}]({}) (the corrupted structure)\n", f.reproducer,
                        f.reproducer);
    if (f.original_statements)
      md +=
          fmt::format("- found after {:.2f} s, in sequence {} of its adapter; shrunk in {:.2f} s\n",
                      f.seconds_to_find, f.sequences_to_find, f.seconds_to_shrink);
    if (const std::string line = replay_line(f, dir); !line.empty() && f.original_statements)
      md += fmt::format("- replay: `{}`\n", line);
    if (!f.event.rule.empty()) md += fmt::format("- rule: `{}`\n", f.event.rule);
    if (!f.event.log.empty()) {
      std::string head;
      std::size_t lines = 0;
      for (std::size_t i = 0; i < f.event.log.size() && lines < 30; ++i) {
        head += f.event.log[i];
        lines += f.event.log[i] == '\n';
      }
      md += "- what the worker printed:\n\n```\n" + head + (head.ends_with('\n') ? "" : "\n") +
            "```\n";
    }
    if (!f.standalone.empty())
      md += fmt::format("- standalone program: [{}]({})\n", f.standalone, f.standalone);
    md += fmt::format("\n**{}.** {}\n", f.classification, f.explanation);
  }
  if (!judged.empty()) {
    md +=
        "\n## Validators on corrupted structures\n\n"
        "Each row is a valid mesh with one small pointer mutation. Every checker should reject "
        "it.\n\n";
    std::vector<std::string> cols;
    for (const auto& [k, v] : judged.front().libraries) cols.push_back(k);
    for (const JudgeRow& row : judged)
      for (const auto& [k, v] : row.libraries)
        if (std::find(cols.begin(), cols.end(), k) == cols.end()) cols.push_back(k);
    md += "| mesh | corruption | topofuzz |";
    for (const auto& c : cols) md += " " + c + " |";
    md += "\n|---|---|---|";
    for (std::size_t i = 0; i < cols.size(); ++i) md += "---|";
    md += "\n";
    for (const JudgeRow& row : judged) {
      md += fmt::format("| {} | {} | {} |", row.mesh, row.corruption, row.topofuzz);
      for (const auto& c : cols) {
        std::string cell = "";
        for (const auto& [k, v] : row.libraries)
          if (k == c) cell = v;
        md += " " + cell + " |";
      }
      md += "\n";
    }
  }
  write_file_atomically((fs::path(dir) / "findings.md").string(), md);
}

}  // namespace topofuzz::diff
