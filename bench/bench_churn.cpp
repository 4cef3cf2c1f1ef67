// Steady state under churn: N insert/delete pairs of a chord across one of 64 quads of a
// closed quad torus of F faces (10^5 by default), on every topofuzz face policy without and
// with compaction, and on CGAL Surface_mesh and OpenMesh PolyMesh through their own
// operators (Euler::split_face + join_face; insert_edge + remove_edge, with
// garbage_collection() whenever as many edges died as the mesh had). Each structure runs in a
// child process of its own, so that its resident set is its own; the child samples, S times
// along the run, the pairs done, the seconds since the start, the resident set (VmRSS) and,
// for topofuzz, the dart id bound. A topofuzz mesh "compact" calls compact() whenever half its
// edge ids are dead (dead >= live: an amortised O(1) per operator).
//
//   topofuzz_bench_churn [--pairs N] [--faces F] [--samples S] [--only NAME] > churn.json
//
// Writes one JSON document: {"pairs", "faces", "samples": {structure: [[pairs, seconds,
// rss_bytes, dart_bound], ...]}, "rss_start": {structure: bytes}}.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cgal_adapter.hpp"
#include "fixtures.hpp"
#include "openmesh_adapter.hpp"
#include "topofuzz/oracles/facing.hpp"
#include "topofuzz/oracles/validity.hpp"

namespace {

using namespace topofuzz;

/// The resident set of this process, in bytes (/proc/self/status, VmRSS).
long long rss_bytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atoll(line.c_str() + 6) * 1024;
  return -1;
}

/// The 1, 5 and 15 minute load averages (/proc/loadavg), as "0.52 0.91 1.20".
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  in >> a >> b >> c;
  std::ostringstream s;
  s << a << " " << b << " " << c;
  return s.str();
}

struct Options {
  long long pairs = 10'000'000;
  Index faces = 100'000;
  int samples = 20;
  std::string only;
};

/// 64 chords, each across a quad of the torus far from the others: the darts x and y two
/// steps apart on the quad (a chord joins origin(x) to origin(y)).
std::vector<std::pair<Dart, Dart>> chords(const RotationSystem& rs) {
  std::vector<std::pair<Dart, Dart>> out;
  const Index step = std::max<Index>(1, rs.edge_count() / 64);
  for (Index e = 0; e < rs.edge_count() && out.size() < 64; e += step) {
    const Dart x = Dart::plus(EdgeId{e});
    out.emplace_back(x, rs.phi(rs.phi(x)));
  }
  return out;
}

/// Runs `round(i)` for pair i, sampling; writes the samples as a JSON array to `out`.
void run_sampled(const Options& o, const std::function<void(long long)>& round,
                 const std::function<long long()>& bound, std::ostream& out) {
  const auto start = std::chrono::steady_clock::now();
  const long long every = std::max<long long>(1, o.pairs / o.samples);
  out << "[";
  for (long long i = 0; i < o.pairs; ++i) {
    round(i);
    if ((i + 1) % every == 0 || i + 1 == o.pairs) {
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      out << (i + 1 == every ? "" : ",") << "[" << i + 1 << "," << s << "," << rss_bytes() << ","
          << bound() << "]";
    }
  }
  out << "]";
}

template <class P>
void churn_policy(const Options& o, const RotationSystem& torus, bool compact, std::ostream& out) {
  Mesh<P> m{RotationSystem(torus)};
  std::vector<std::pair<Corner, Corner>> at;
  for (const auto& [x, y] : chords(torus))
    at.emplace_back(bench::corner_before(torus, x), bench::corner_before(torus, y));
  const std::size_t live = torus.edge_count();
  run_sampled(
      o,
      [&](long long i) {
        const auto& [c1, c2] = at[static_cast<std::size_t>(i) % at.size()];
        m.delete_edge(m.insert_edge(c1, c2).edge);
        if (compact && m.rotations().edge_id_bound() >= 2 * live) (void)m.compact();
      },
      [&] { return static_cast<long long>(m.rotations().dart_id_bound()); }, out);
  // the surface is the torus it started as
  if (check_rotation_system(m.rotations()) || m.rotations().edge_count() != live) std::abort();
}

void churn_peer(const Options& o, const RotationSystem& torus, const diff::AdapterFactory& make,
                std::ostream& out) {
  auto a = make();
  a->load(torus);
  std::vector<std::function<void()>> rounds;
  for (const auto& [x, y] : chords(torus)) {
    // the library inserts between the targets of two half-edges: those before x and y
    Dart before_x = x, before_y = y;
    while (torus.phi(before_x) != x) before_x = torus.phi(before_x);
    while (torus.phi(before_y) != y) before_y = torus.phi(before_y);
    rounds.push_back(a->native_round("split_join", before_x, before_y));
    if (!rounds.back()) std::abort();
  }
  run_sampled(
      o, [&](long long i) { rounds[static_cast<std::size_t>(i) % rounds.size()](); },
      [] { return -1LL; }, out);
}

/// Runs `body` in a child process and returns what it wrote (its samples), or "null".
std::string in_child(const std::function<void(std::ostream&)>& body, long long* rss_start) {
  int fd[2];
  if (pipe(fd) != 0) return "null";
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    std::ostringstream s;
    s << rss_bytes() << " ";
    body(s);
    const std::string text = s.str();
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t w = write(fd[1], text.data() + done, text.size() - done);
      if (w <= 0) _exit(1);
      done += static_cast<std::size_t>(w);
    }
    _exit(0);
  }
  close(fd[1]);
  std::string text;
  char buf[4096];
  ssize_t r;
  while ((r = read(fd[0], buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(r));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || text.empty()) return "null";
  const std::size_t space = text.find(' ');
  *rss_start = std::atoll(text.substr(0, space).c_str());
  return text.substr(space + 1);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "bench_churn: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--pairs")
      o.pairs = std::atoll(value().c_str());
    else if (a == "--faces")
      o.faces = static_cast<Index>(std::atoll(value().c_str()));
    else if (a == "--samples")
      o.samples = std::atoi(value().c_str());
    else if (a == "--only")
      o.only = value();
    else {
      std::cerr << "usage: topofuzz_bench_churn [--pairs N] [--faces F] [--samples S] [--only NAME]\n";
      return 2;
    }
  }
  if (o.pairs < 1 || o.faces < 64 || o.samples < 1) {
    std::cerr << "bench_churn: --pairs >= 1, --faces >= 64, --samples >= 1\n";
    return 2;
  }
  const std::string load_before = load_average();
  const Index side = static_cast<Index>(std::lround(std::sqrt(static_cast<double>(o.faces))));
  const RotationSystem torus = bench::torus(side, false);
  using Run = std::function<void(std::ostream&)>;
  const std::vector<std::pair<std::string, Run>> structures = {
      {"implicit", [&](std::ostream& s) { churn_policy<ImplicitFaces>(o, torus, false, s); }},
      {"implicit+compact", [&](std::ostream& s) { churn_policy<ImplicitFaces>(o, torus, true, s); }},
      {"linear", [&](std::ostream& s) { churn_policy<LinearFaces>(o, torus, false, s); }},
      {"linear+compact", [&](std::ostream& s) { churn_policy<LinearFaces>(o, torus, true, s); }},
      {"balanced", [&](std::ostream& s) { churn_policy<BalancedFaces>(o, torus, false, s); }},
      {"balanced+compact", [&](std::ostream& s) { churn_policy<BalancedFaces>(o, torus, true, s); }},
      {"hybrid", [&](std::ostream& s) { churn_policy<HybridFaces>(o, torus, false, s); }},
      {"hybrid+compact", [&](std::ostream& s) { churn_policy<HybridFaces>(o, torus, true, s); }},
      {"cgal", [&](std::ostream& s) { churn_peer(o, torus, [] { return cgal::make_adapter(); }, s); }},
      {"openmesh",
       [&](std::ostream& s) { churn_peer(o, torus, [] { return openmesh::make_adapter(); }, s); }},
  };
  std::ostringstream samples, starts;
  bool first = true;
  for (const auto& [name, run] : structures) {
    if (!o.only.empty() && name != o.only) continue;
    long long start = -1;
    const std::string s = in_child(run, &start);
    samples << (first ? "" : ",") << "\n    \"" << name << "\": " << s;
    starts << (first ? "" : ",") << "\"" << name << "\": " << start;
    first = false;
    std::cerr << "bench_churn: " << name << (s == "null" ? " failed" : " done") << "\n";
  }
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  std::cout << "{\n  \"date\": \"" << date << "\",\n  \"load_before\": \"" << load_before
            << "\",\n  \"load_after\": \"" << load_average() << "\",\n  \"pairs\": " << o.pairs
            << ",\n  \"faces\": " << side * side
            << ",\n  \"rss_start\": {" << starts.str() << "},\n  \"samples\": {" << samples.str()
            << "\n  }\n}\n";
  return 0;
}
