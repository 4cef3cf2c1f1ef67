// ptrmesh's adapter as a plugin, to run it the way a third-party author does:
//   topofuzz diff --adapter build/release/tests/libptrmesh_adapter.so:stale-corner
#include "topofuzz/diff/plugin.hpp"

#include "ptrmesh_adapter.hpp"

TOPOFUZZ_ADAPTER_PLUGIN(
    "ptrmesh", "ptrmesh 1.0, a node-based mesh with plantable bugs",
    std::make_unique<ptrmesh::Adapter>(ptrmesh::AdapterOptions::parse(options)));
