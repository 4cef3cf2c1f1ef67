// Adapter plugins: an adapter built as a shared object (a CMake MODULE library) that
// `topofuzz diff --adapter PATH[:OPTIONS]` loads at run time, so a library's adapter needs no
// topofuzz rebuild and no campaign driver of its own.
//
// A plugin is one translation unit that defines its adapter class (adapter.hpp) and says
//
//   TOPOFUZZ_ADAPTER_PLUGIN("tinymesh", "tinymesh 1.0, a small half-edge mesh",
//                           std::make_unique<TinyMeshAdapter>(options == "plant-bug"));
//
// and links topofuzz::diff from the installed package (find_package(topofuzz CONFIG)). The
// macro defines the C entry point topofuzz_adapter_plugin(), which returns an AdapterPlugin:
// the adapter ABI and the build signature the plugin was compiled with, its name, and a
// factory. The host (load_adapter_plugin()) refuses a plugin whose ABI or build signature
// differs from its own, since the Adapter interface is C++ and crosses the boundary as is.
//
// The ABI rule: bump kAdapterAbi on any change to the layout or the virtual functions of
// Adapter, HalfEdgeView, Capabilities, Applied, LibraryVerdict, RawJudgement (and CornerView)
// or of the types they use (RotationSystem, the handles of kernel/handles.hpp), and on any change
// to AdapterPlugin after its first three members (which stay as they are forever, so that a
// mismatch can always be reported).
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

#include "topofuzz/diff/adapter.hpp"

#ifndef TOPOFUZZ_VERSION
#error "TOPOFUZZ_VERSION is not defined: link the topofuzz::diff target (find_package(topofuzz))"
#endif

namespace topofuzz::diff {

/// The version of the adapter interface (see the ABI rule above).
inline constexpr int kAdapterAbi = 6;  // 6: Adapter::surface_problem (native starts)

/// A short text, computed at compile time, of what must match between a host and a plugin
/// beyond the ABI number: the standard library's string ABI and the sizes of the structures
/// that cross the boundary by value.
struct BuildSignature {
  char text[128] = {};
  [[nodiscard]] constexpr const char* c_str() const { return text; }
};

namespace plugin_detail {
constexpr void append(BuildSignature& s, std::size_t& at, const char* text) {
  while (*text != '\0' && at + 1 < sizeof s.text) s.text[at++] = *text++;
}
constexpr void append(BuildSignature& s, std::size_t& at, std::size_t number) {
  char digits[24] = {};
  std::size_t n = 0;
  do {
    digits[n++] = static_cast<char>('0' + number % 10);
    number /= 10;
  } while (number != 0);
  while (n > 0 && at + 1 < sizeof s.text) s.text[at++] = digits[--n];
}
}  // namespace plugin_detail

/// The build signature of the translation unit that calls it, e.g.
/// "cxx11-abi=1 string=32 HalfEdgeView=200 Capabilities=7 Applied=72". Host and plugin both
/// call it (the plugin through TOPOFUZZ_ADAPTER_PLUGIN) and compare the texts.
constexpr BuildSignature adapter_build_signature() {
  BuildSignature s;
  std::size_t at = 0;
  using plugin_detail::append;
#if defined(_LIBCPP_VERSION)
  append(s, at, "libc++");
#elif defined(_GLIBCXX_USE_CXX11_ABI)
  append(s, at, "cxx11-abi=");
  append(s, at, std::size_t{_GLIBCXX_USE_CXX11_ABI});
#else
  append(s, at, "cxx11-abi=unknown");
#endif
  append(s, at, " string=");
  append(s, at, sizeof(std::string));
  append(s, at, " HalfEdgeView=");
  append(s, at, sizeof(HalfEdgeView));
  append(s, at, " Capabilities=");
  append(s, at, sizeof(Capabilities));
  append(s, at, " Applied=");
  append(s, at, sizeof(Applied));
  return s;
}

/// What a plugin's entry point returns. Static data of the plugin: never freed.
struct AdapterPlugin {
  int abi;                       ///< kAdapterAbi of the topofuzz it was compiled against
  const char* topofuzz_version;  ///< TOPOFUZZ_VERSION of that topofuzz, e.g. "0.1.0"
  const char* build;             ///< adapter_build_signature() in the plugin
  const char* name;              ///< the adapter's name(): "tinymesh"
  const char* description;       ///< one line for humans
  /// A new adapter for `options` (the text after ':' in `--adapter PATH:OPTIONS`, "" if
  /// none), owned by the caller (delete it through Adapter's virtual destructor). Never
  /// throws: on an error it returns nullptr and last_error() says why.
  Adapter* (*make)(const char* options);
  /// Why the last make() on this thread returned nullptr.
  const char* (*last_error)();
};

/// The type of topofuzz_adapter_plugin().
using AdapterPluginEntry = const AdapterPlugin* (*)();

/// An adapter plugin, loaded.
struct LoadedAdapter {
  std::string name;         ///< the adapter's name()
  std::string description;  ///< the plugin's description
  std::string path;         ///< absolute path of the shared object
  std::string options;      ///< what its make() is given ("" if none)
  AdapterFactory make;      ///< a fresh adapter per call (one per forked worker)
};

/// Loads `PATH[:OPTIONS]` (split at the last ':' only when the text before it is an existing
/// file, so paths with ':' still work) with dlopen(RTLD_NOW | RTLD_LOCAL), never unloaded.
/// Checks the ABI and the build signature, and makes one adapter to try the options. Throws
/// std::runtime_error naming the file and the reason: missing file, not a shared object, no
/// entry point, ABI or build mismatch, make() failing (with the plugin's message).
LoadedAdapter load_adapter_plugin(const std::string& path_with_options);

}  // namespace topofuzz::diff

/// Exported from the plugin even when it is compiled with -fvisibility=hidden.
#define TOPOFUZZ_PLUGIN_EXPORT __attribute__((visibility("default")))

/// The entry point every plugin defines (with TOPOFUZZ_ADAPTER_PLUGIN).
extern "C" TOPOFUZZ_PLUGIN_EXPORT const topofuzz::diff::AdapterPlugin* topofuzz_adapter_plugin();

/// Defines topofuzz_adapter_plugin() for the adapter called NAME (a string, equal to its
/// name()). MAKE_EXPR is an expression with `options` (a std::string) in scope that returns a
/// std::unique_ptr<topofuzz::diff::Adapter>; for options it does not understand it should
/// throw std::invalid_argument with a clear message, which the host prints. Use it once, at
/// namespace scope, followed by a semicolon.
#define TOPOFUZZ_ADAPTER_PLUGIN(NAME, DESCRIPTION, MAKE_EXPR)                                      \
  namespace {                                                                                      \
  thread_local std::string topofuzz_plugin_error_text;                                             \
  ::topofuzz::diff::Adapter* topofuzz_plugin_make(const char* options_text) noexcept {             \
    try {                                                                                          \
      const std::string options = options_text != nullptr ? options_text : "";                     \
      (void)options;                                                                               \
      std::unique_ptr<::topofuzz::diff::Adapter> made = (MAKE_EXPR);                               \
      if (!made) throw std::runtime_error("the plugin's factory returned no adapter");             \
      return made.release();                                                                       \
    } catch (const std::exception& error) {                                                        \
      topofuzz_plugin_error_text = error.what();                                                   \
    } catch (...) {                                                                                \
      topofuzz_plugin_error_text = "the plugin's factory threw a non-standard exception";          \
    }                                                                                              \
    return nullptr;                                                                                \
  }                                                                                                \
  const char* topofuzz_plugin_last_error() noexcept { return topofuzz_plugin_error_text.c_str(); } \
  constexpr ::topofuzz::diff::BuildSignature topofuzz_plugin_build =                               \
      ::topofuzz::diff::adapter_build_signature();                                                 \
  const ::topofuzz::diff::AdapterPlugin topofuzz_plugin_description{                               \
      .abi = ::topofuzz::diff::kAdapterAbi,                                                        \
      .topofuzz_version = TOPOFUZZ_VERSION,                                                        \
      .build = topofuzz_plugin_build.c_str(),                                                      \
      .name = NAME,                                                                                \
      .description = DESCRIPTION,                                                                  \
      .make = &topofuzz_plugin_make,                                                               \
      .last_error = &topofuzz_plugin_last_error};                                                  \
  }                                                                                                \
  extern "C" TOPOFUZZ_PLUGIN_EXPORT const ::topofuzz::diff::AdapterPlugin*                         \
  topofuzz_adapter_plugin() {                                                                      \
    return &topofuzz_plugin_description;                                                           \
  }                                                                                                \
  static_assert(true, "TOPOFUZZ_ADAPTER_PLUGIN is followed by a semicolon")
