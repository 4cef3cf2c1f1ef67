// The host side of adapter plugins (plugin.hpp): dlopen, the entry point, the checks.
#include "topofuzz/diff/plugin.hpp"

#include <dlfcn.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace topofuzz::diff {

namespace {

bool is_file(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && !S_ISDIR(info.st_mode);
}

std::string text_or(const char* text, const char* fallback) {
  return text != nullptr ? text : fallback;
}

/// Calls the plugin's make(); throws with its message when it returns nullptr.
std::unique_ptr<Adapter> make_from(const AdapterPlugin& plugin, const std::string& path,
                                   const std::string& options) {
  Adapter* made = plugin.make(options.c_str());
  if (made != nullptr) return std::unique_ptr<Adapter>(made);
  const std::string why =
      plugin.last_error != nullptr ? text_or(plugin.last_error(), "") : std::string();
  throw std::runtime_error(path + ": the plugin could not make its adapter" +
                           (options.empty() ? "" : " with options '" + options + "'") + ": " +
                           (why.empty() ? "no reason given" : why));
}

}  // namespace

LoadedAdapter load_adapter_plugin(const std::string& path_with_options) {
  std::string path = path_with_options, options;
  if (const auto colon = path_with_options.rfind(':');
      colon != std::string::npos && !is_file(path_with_options) &&
      is_file(path_with_options.substr(0, colon))) {
    path = path_with_options.substr(0, colon);
    options = path_with_options.substr(colon + 1);
  }
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0)
    throw std::runtime_error(path + ": cannot open adapter plugin: " + std::strerror(errno));
  // An absolute path: dlopen searches the library path for a name without a '/'.
  path = std::filesystem::absolute(path).lexically_normal().string();

  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // never dlclose()d
  if (handle == nullptr)
    throw std::runtime_error(
        path + ": cannot load adapter plugin: " + text_or(::dlerror(), "unknown dlopen error"));
  void* symbol = ::dlsym(handle, "topofuzz_adapter_plugin");
  if (symbol == nullptr)
    throw std::runtime_error(path +
                             ": not a topofuzz adapter plugin: it has no topofuzz_adapter_plugin() "
                             "entry point; see diff/README.md, \"Adapter plugins\"");
  const auto entry = reinterpret_cast<AdapterPluginEntry>(symbol);
  const AdapterPlugin* plugin = entry();
  if (plugin == nullptr)
    throw std::runtime_error(path + ": topofuzz_adapter_plugin() returned no description");

  // abi, topofuzz_version and build are the members every ABI keeps in place.
  const std::string host_build = adapter_build_signature().c_str();
  const std::string plugin_version = text_or(plugin->topofuzz_version, "?");
  const std::string plugin_build = text_or(plugin->build, "?");
  const auto mismatch = [&](const std::string& what) {
    return std::runtime_error(
        path + ": " + what + ": built against adapter ABI " + std::to_string(plugin->abi) +
        " (topofuzz " + plugin_version + ", build " + plugin_build + "); this topofuzz has ABI " +
        std::to_string(kAdapterAbi) + " (topofuzz " TOPOFUZZ_VERSION ", build " + host_build +
        "); rebuild the plugin against this topofuzz's installed package");
  };
  if (plugin->abi != kAdapterAbi) throw mismatch("adapter ABI mismatch");
  if (plugin_build != host_build) throw mismatch("build signature mismatch");
  if (plugin->make == nullptr || plugin->name == nullptr || *plugin->name == '\0')
    throw std::runtime_error(path + ": the plugin has no name or no make()");

  LoadedAdapter loaded;
  loaded.name = plugin->name;
  loaded.description = text_or(plugin->description, "");
  loaded.path = path;
  loaded.options = options;
  // One adapter now, so that bad options are an error here and not in every worker.
  const std::string made_name = make_from(*plugin, path, options)->name();
  if (made_name != loaded.name)
    throw std::runtime_error(path + ": the plugin is named '" + loaded.name +
                             "' but its adapter's name() is '" + made_name + "'");
  loaded.make = [plugin, path, options] { return make_from(*plugin, path, options); };
  return loaded;
}

}  // namespace topofuzz::diff
