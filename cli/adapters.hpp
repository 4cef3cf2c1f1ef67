// The adapters compiled into this topofuzz (CGAL and OpenMesh), for `diff` and `native`.
#pragma once

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "topofuzz/diff/adapter.hpp"
#include "topofuzz/diff/plugin.hpp"
#ifdef TOPOFUZZ_HAVE_ADAPTERS
#include "cgal_adapter.hpp"
#include "lcc_adapter.hpp"
#include "openmesh_adapter.hpp"
#include "polyhedron_adapter.hpp"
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
/// only native operators (CGAL's Polyhedron_3, which holds no isolated vertex, with its own
/// operators and with CGAL::Euler; OpenMesh's TriMesh, whose minimal operators would make faces
/// that are no triangles; CGAL's combinatorial map, where a vertex is an orbit of darts).
inline NamedAdapters native_adapter_registry(bool workarounds) {
  NamedAdapters r = adapter_registry(workarounds);
#ifdef TOPOFUZZ_HAVE_ADAPTERS
  r.emplace_back("cgal-polyhedron",
                 [workarounds] { return cgal_polyhedron::make_adapter(workarounds); });
  r.emplace_back("cgal-polyhedron-euler",
                 [workarounds] { return cgal_polyhedron::make_euler_adapter(workarounds); });
  r.emplace_back("openmesh-tri", [workarounds] { return openmesh::make_tri_adapter(workarounds); });
  r.emplace_back("cgal-lcc", [workarounds] { return cgal_lcc::make_adapter(workarounds); });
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

/// Shell-quotes `text` when it holds anything but plain path characters.
inline std::string shell_word(const std::string& text) {
  if (!text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_./:+=,@%-") == std::string::npos)
    return text;
  std::string quoted = "'";
  for (char ch : text) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return quoted + "'";
}

/// Loads each adapter plugin of `specs` (`--adapter PATH[:OPTIONS]`, diff/plugin.hpp), adds it to
/// `chosen` and its replay arguments ("--adapter PATH[:OPTIONS]") to `replay_args`. False, with
/// a message naming `command` on stderr, when one does not load or its name is taken.
inline bool add_adapter_plugins(const std::vector<std::string>& specs, const char* command,
                                NamedAdapters& chosen,
                                std::map<std::string, std::string>& replay_args) {
  for (const std::string& spec : specs) {
    diff::LoadedAdapter plugin;
    try {
      plugin = diff::load_adapter_plugin(spec);
    } catch (const std::exception& e) {
      std::cerr << command << ": " << e.what() << "\n";
      return false;
    }
    if (std::any_of(chosen.begin(), chosen.end(),
                    [&](const auto& x) { return x.first == plugin.name; })) {
      std::cerr << fmt::format("{}: two adapters are named '{}' ({} and an earlier one)\n", command,
                               plugin.name, plugin.path);
      return false;
    }
    replay_args[plugin.name] =
        "--adapter " +
        shell_word(plugin.path + (plugin.options.empty() ? "" : ":" + plugin.options));
    chosen.emplace_back(plugin.name, plugin.make);
  }
  return true;
}

}  // namespace topofuzz::cli
