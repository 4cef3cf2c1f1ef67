// The OpenMesh adapter as a plugin (libtopofuzz_adapter_openmesh.so):
//   topofuzz diff --adapter libtopofuzz_adapter_openmesh.so[:workarounds]
// The option "workarounds" is make_adapter(true); no option, make_adapter(false).
#include "topofuzz/diff/plugin.hpp"

#include <stdexcept>

#include "openmesh_adapter.hpp"

namespace {

std::unique_ptr<topofuzz::diff::Adapter> make_openmesh(const std::string& options) {
  if (!options.empty() && options != "workarounds")
    throw std::invalid_argument("unknown option '" + options +
                                "' of the openmesh adapter (it knows: workarounds)");
  return topofuzz::openmesh::make_adapter(options == "workarounds");
}

}  // namespace

TOPOFUZZ_ADAPTER_PLUGIN("openmesh", "OpenMesh 9.0 PolyMesh (PolyConnectivity, ArrayKernel calls)",
                        make_openmesh(options));
