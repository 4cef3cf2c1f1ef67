// The CGAL adapter as a plugin (libtopofuzz_adapter_cgal.so):
//   topofuzz diff --adapter libtopofuzz_adapter_cgal.so[:workarounds]
// The option "workarounds" is make_adapter(true); no option, make_adapter(false).
#include "topofuzz/diff/plugin.hpp"

#include <stdexcept>

#include "cgal_adapter.hpp"

namespace {

std::unique_ptr<topofuzz::diff::Adapter> make_cgal(const std::string& options) {
  if (!options.empty() && options != "workarounds")
    throw std::invalid_argument("unknown option '" + options +
                                "' of the cgal adapter (it knows: workarounds)");
  return topofuzz::cgal::make_adapter(options == "workarounds");
}

}  // namespace

TOPOFUZZ_ADAPTER_PLUGIN("cgal", "CGAL 5.5 Surface_mesh (Euler operators, low-level calls)",
                        make_cgal(options));
