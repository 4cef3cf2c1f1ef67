// libFuzzer target: the bytes decode to a choice list (8 bytes a statement), which runs in
// lockstep through the reference kernel and the CGAL and OpenMesh adapters (with the
// workarounds for the library bugs already reported in reports/findings, and without the
// libraries' own checkers, whose disagreements are known conventions). Any new disagreement
// aborts with the .ops reproducer on stderr; a crash in a library is caught by libFuzzer
// itself. Under AFL++ and OSS-Fuzz it is the same function.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "cgal_adapter.hpp"
#include "openmesh_adapter.hpp"
#include "topofuzz/diff/engine.hpp"

using namespace topofuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<gen::Choice> choices;
  for (std::size_t i = 0; i + 8 <= size && choices.size() < 64; i += 8) {
    const std::uint8_t* b = data + i;
    choices.push_back(gen::Choice{b[0], static_cast<std::uint16_t>(b[1] | b[2] << 8), b[3], b[4],
                                  static_cast<std::uint16_t>(b[5] | b[6] << 8), 0});
  }
  diff::DiffOptions o;
  o.library_verdicts = false;
  static const std::unique_ptr<diff::Adapter> adapters[] = {cgal::make_adapter(true),
                                                            openmesh::make_adapter(true)};
  for (const auto& a : adapters) {
    const Script script = diff::decode_for(a->capabilities(), choices, o);
    const diff::LockstepResult r = diff::run_lockstep(*a, script, o);
    for (const diff::Event& e : r.events) {
      std::fprintf(stderr,
                   "diff_fuzzer: %s %s (%s) after operator %zu `%s` done by %s\n  expected: %s\n  "
                   "actual:   %s\n",
                   a->name().c_str(), e.kind.c_str(), e.check.c_str(), e.statement, e.op.c_str(),
                   e.route.c_str(), e.expected.c_str(), e.actual.c_str());
      std::fprintf(stderr, "reproducer:\ntopofuzz-ops 1\n");
      for (std::size_t i = 0; i <= e.statement && i < r.script.size(); ++i)
        std::fprintf(stderr, "%s\n", to_string(r.script[i]).c_str());
      std::abort();
    }
  }
  return 0;
}
