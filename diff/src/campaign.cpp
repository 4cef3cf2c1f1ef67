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
#include <nlohmann/json.hpp>

#include "topofuzz/diff/compare.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/oracles/known_meshes.hpp"
#include "worker.hpp"

namespace topofuzz::diff {

namespace {

using Clock = std::chrono::steady_clock;

std::string hex8(const std::string& s) {
  std::uint32_t h = 2166136261u;  // FNV-1a
  for (unsigned char c : s) h = (h ^ c) * 16777619u;
  return fmt::format("{:08x}", h);
}

const Event* find_event(const LockstepResult& r, const std::string& library,
                        const std::string& signature) {
  for (const Event& e : r.events)
    if (e.signature(library) == signature) return &e;
  return nullptr;
}

std::string reproducer_text(const Finding& f, const Script& body,
                            const RotationSystem& final_state) {
  const Event& e = f.event;
  std::string head = fmt::format(
      "# finding {} ({})\n# library: {} (adapter {})\n# kind: {}; check: {}\n# at operator {} "
      "({}){}\n"
      "# expected: {}\n# actual:   {}\n# shapes: {}\n# replay: topofuzz diff --against {} --replay "
      "THIS_FILE\n",
      f.id, f.classification, f.version, f.library, e.kind, e.check, e.statement, e.op,
      e.route.empty() ? "" : ", done by " + e.route, e.expected, e.actual,
      fmt::join(f.shapes, ", "), f.library);
  std::string text = write_ops(body, expectation_of(final_state));
  const auto eol = text.find('\n');
  return text.substr(0, eol + 1) + head + text.substr(eol + 1);
}

}  // namespace

// ---- the campaign -----------------------------------------------------------------------

LockstepResult replay(const AdapterFactory& make, const Script& script, const DiffOptions& o) {
  {
    LinearMesh check;  // an invalid script is an input error, not a finding
    apply_script(check, script);
  }
  return run_lockstep_isolated(make, script, o);
}

DiffResult run_diff_campaign(const std::vector<AdapterFactory>& adapters, const DiffOptions& o,
                             const DiffProgress& progress) {
  DiffResult r;
  r.seed = o.seed;
  std::vector<Capabilities> caps;
  for (const auto& make : adapters) {
    auto a = make();
    r.adapters.push_back(AdapterStats{a->name(), a->version(), 0, 0, 0, {}, {}});
    caps.push_back(a->capabilities());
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
        gen::random_choices(gen::sequence_seed(o.seed, seq), o.sequence_length, false);
    for (std::size_t a = 0; a < adapters.size(); ++a) {
      AdapterStats& st = r.adapters[a];
      if (o.max_operators && st.operators >= o.max_operators) continue;
      const auto t0 = Clock::now();
      LockstepStats ds;
      const Script script = decode_for(caps[a], choices, o, &ds);
      const LockstepResult res = run_lockstep_isolated(adapters[a], script, o);
      st.seconds +=
          std::chrono::duration<double>(Clock::now() - t0).count();  // shrinking not counted
      ++st.sequences;
      st.operators += res.stats.operators;
      for (const auto& [k, n] : ds.unsupported) st.unsupported[k] += n;
      for (const auto& [k, n] : res.stats.unsupported) st.unsupported[k] += n;
      for (const auto& [k, n] : res.stats.routes) st.routes[k] += n;
      for (const Event& e : res.events) {
        const std::string sig = e.signature(st.name);
        if (!signatures.insert(sig).second) continue;
        // Shrink: the prefix of choices up to the event, then delta debugging.
        std::vector<std::size_t> index;
        decode_for(caps[a], choices, o, nullptr, &index);
        std::vector<gen::Choice> prefix(
            choices.begin(),
            choices.begin() + static_cast<std::ptrdiff_t>(e.statement < index.size()
                                                              ? index[e.statement] + 1
                                                              : choices.size()));
        const auto fails = [&](const std::vector<gen::Choice>& c) {
          return find_event(run_lockstep_isolated(adapters[a], decode_for(caps[a], c, o), o),
                            st.name, sig) != nullptr;
        };
        const auto small = fails(prefix) ? gen::shrink(prefix, fails) : prefix;
        const Script body_all = decode_for(caps[a], small, o);
        const LockstepResult again = run_lockstep_isolated(adapters[a], body_all, o);
        const Event* ev = find_event(again, st.name, sig);
        Finding f;
        f.signature = sig;
        f.library = st.name;
        f.version = st.version;
        f.event = ev ? *ev : e;
        f.id = fmt::format("{}-{}-{}", st.name, f.event.kind, hex8(sig));
        f.sequence = seq;
        f.original_statements = e.statement + 1;
        const Script& source = ev ? body_all : script;
        const Script body(source.begin(),
                          source.begin() + static_cast<std::ptrdiff_t>(
                                               std::min(f.event.statement + 1, source.size())));
        LinearMesh state;
        apply_script(state, body);
        f.shapes = shapes_of(state.rotations());
        f.statements = body.size();
        classify_finding(f);
        f.ops = reproducer_text(f, body, state.rotations());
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

// ---- what is known about the libraries ----------------------------------------------------

void classify_finding(Finding& f) {
  struct Known {
    const char* library;
    const char* kind;
    const char* check;     // prefix of the check
    const char* contains;  // substring of the actual result ("" = any)
    const char* route;     // prefix of the route, or of the corrupted structure's name ("" = any)
    const char* classification;
    const char* explanation;
  };
  static const Known table[] = {
#include "known_findings.inc"
  };
  for (const Known& k : table) {
    if (f.library != k.library || f.event.kind != k.kind) continue;
    if (f.event.check.rfind(k.check, 0) != 0) continue;
    if (f.event.actual.find(k.contains) == std::string::npos) continue;
    const std::string where = f.event.route.empty() ? f.event.op : f.event.route;
    if (where.find(k.route) == std::string::npos) continue;
    f.classification = k.classification;
    f.explanation = k.explanation;
    return;
  }
  f.classification = "unclassified";
  f.explanation =
      "Not yet analysed: read the reproducer and add an entry to diff/src/known_findings.inc.";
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
         {"routes", a.routes}});
  index["findings"] = nlohmann::json::array();
  for (Finding& f : r.findings) {
    fs::create_directories(fs::path(dir) / f.library);
    const bool is_ops = f.ops.rfind("topofuzz-ops", 0) == 0;
    f.reproducer = f.library + "/" + f.id + (is_ops ? ".ops" : ".json");
    std::ofstream(fs::path(dir) / f.reproducer) << f.ops;
    const fs::path standalone = fs::path(dir) / "standalone" / (f.id + ".cpp");
    if (fs::exists(standalone)) f.standalone = "standalone/" + f.id + ".cpp";
    index["findings"].push_back({{"id", f.id},
                                 {"signature", f.signature},
                                 {"library", f.library},
                                 {"version", f.version},
                                 {"kind", f.event.kind},
                                 {"check", f.event.check},
                                 {"operator_index", f.event.statement},
                                 {"operator", f.event.op},
                                 {"route", f.event.route},
                                 {"expected", f.event.expected},
                                 {"actual", f.event.actual},
                                 {"shapes", f.shapes},
                                 {"statements", f.statements},
                                 {"original_statements", f.original_statements},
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
  std::ofstream(fs::path(dir) / "index.json") << index.dump(2) << "\n";

  // findings.md
  std::string md = "# Differential findings\n\n";
  md += fmt::format(
      "Written by `{}` (seed {}, {:.0f} s). Each finding is shrunk to a minimal reproducer; "
      "`index.json` holds the same data for tools.\n\n",
      command_line, r.seed, r.seconds);
  md +=
      "| adapter | library | operators | sequences | operators/s | unsupported (skipped) "
      "|\n|---|---|---|---|---|---|\n";
  for (const auto& a : r.adapters) {
    std::string un;
    for (const auto& [k, n] : a.unsupported)
      un += fmt::format("{}{} {}", un.empty() ? "" : ", ", k, n);
    md += fmt::format("| {} | {} | {} | {} | {:.0f} | {} |\n", a.name, a.version, a.operators,
                      a.sequences, a.seconds > 0 ? a.operators / a.seconds : 0.0,
                      un.empty() ? "none" : un);
  }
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
  std::ofstream(fs::path(dir) / "findings.md") << md;
}

}  // namespace topofuzz::diff
