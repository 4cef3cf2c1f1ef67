// libFuzzer target: the libraries' own composite operators (the native lockstep,
// diff/native.hpp) driven by the input. Byte 0 picks the adapter (CGAL Surface_mesh, OpenMesh
// PolyMesh and TriMesh, Polyhedron_3 with its own operators and with CGAL::Euler, the
// combinatorial map), byte 1 the start mesh, and each following 8 bytes seed one step's draws
// (so a mutation changes one step and what follows it). The adapters run with the workarounds
// of the library bugs already reported (reports/native) and without the libraries' own
// checkers (their known conventions); any new disagreement aborts with the .ops v2 reproducer
// on stderr (`topofuzz native --against NAME --replay FILE --shrink` shrinks it); a crash in a
// library is caught by libFuzzer itself. Under AFL++ and OSS-Fuzz it is the same function.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "cgal_adapter.hpp"
#include "lcc_adapter.hpp"
#include "openmesh_adapter.hpp"
#include "polyhedron_adapter.hpp"
#include "topofuzz/diff/native.hpp"

using namespace topofuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  static const std::unique_ptr<diff::Adapter> adapters[] = {
      cgal::make_adapter(true),
      openmesh::make_adapter(true),
      openmesh::make_tri_adapter(true),
      cgal_polyhedron::make_adapter(true),
      cgal_polyhedron::make_euler_adapter(true),
      cgal_lcc::make_adapter(true)};
  diff::Adapter& adapter = *adapters[data[0] % std::size(adapters)];
  std::vector<std::uint64_t> seeds;
  for (std::size_t i = 2; i + 8 <= size && seeds.size() < 16; i += 8) {
    std::uint64_t s = 0;
    std::memcpy(&s, data + i, 8);
    seeds.push_back(s);
  }
  diff::NativeOptions o;
  o.library_verdicts = false;
  o.isolate = false;
  const diff::NativeRun r = diff::run_native_seeded(adapter, data[1], seeds, o);
  if (const diff::Event* e = r.fatal()) {
    std::fprintf(stderr,
                 "native_fuzzer: %s %s %s %s at step %zu `%s` (route %s)\n  expected: %s\n  "
                 "actual:   %s\nreproducer (topofuzz native --against %s --replay FILE):\n%s",
                 adapter.name().c_str(), e->kind.c_str(), e->check.c_str(), e->rule.c_str(),
                 e->statement + 1, e->op.c_str(), e->route.c_str(), e->expected.c_str(),
                 e->actual.c_str(), adapter.name().c_str(),
                 diff::native_ops(r.start, r.start_holes, r.steps).c_str());
    std::abort();
  }
  return 0;
}
