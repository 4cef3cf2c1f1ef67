// The adapters compiled into this topofuzz (CGAL and OpenMesh), for `diff` and `native`.
#pragma once

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "topofuzz/diff/adapter.hpp"
#ifdef TOPOFUZZ_HAVE_ADAPTERS
#include "cgal_adapter.hpp"
#include "openmesh_adapter.hpp"
#endif

namespace topofuzz::cli {

using NamedAdapters = std::vector<std::pair<std::string, diff::AdapterFactory>>;

/// Every compiled-in adapter, by name; `workarounds` avoids the calls of known library bugs.
inline NamedAdapters adapter_registry(bool workarounds) {
  NamedAdapters r;
#ifdef TOPOFUZZ_HAVE_ADAPTERS
  r.emplace_back("cgal", [workarounds] { return cgal::make_adapter(workarounds); });
  r.emplace_back("openmesh", [workarounds] { return openmesh::make_adapter(workarounds); });
#else
  (void)workarounds;
#endif
  return r;
}

/// The adapters of `topofuzz native`: every one of adapter_registry(), and those that drive
/// only native operators (OpenMesh's TriMesh, whose minimal operators would make faces that
/// are no triangles).
inline NamedAdapters native_adapter_registry(bool workarounds) {
  NamedAdapters r = adapter_registry(workarounds);
#ifdef TOPOFUZZ_HAVE_ADAPTERS
  r.emplace_back("openmesh-tri", [workarounds] { return openmesh::make_tri_adapter(workarounds); });
#endif
  return r;
}

/// Appends to `chosen` the adapters of `all` that `wanted` names ("all" or a name), each once.
/// False (with a message naming `command` on stderr) when a name is unknown.
inline bool choose_adapters(const NamedAdapters& all, const std::vector<std::string>& wanted,
                            const char* command, NamedAdapters& chosen) {
  for (const std::string& want : wanted) {
    bool found = false;
    for (const auto& a : all)
      if (want == "all" || want == a.first) {
        found = true;
        if (std::none_of(chosen.begin(), chosen.end(),
                         [&](const auto& x) { return x.first == a.first; }))
          chosen.push_back(a);
      }
    if (!found) {
      std::vector<std::string> names;
      for (const auto& a : all) names.push_back(a.first);
      std::cerr << fmt::format("{}: unknown adapter '{}' (all, {})\n", command, want,
                               fmt::join(names, ", "));
      return false;
    }
  }
  return true;
}

}  // namespace topofuzz::cli
