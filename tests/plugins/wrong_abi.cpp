// A plugin built for another adapter ABI (kAdapterAbi + 1), or, with
// TOPOFUZZ_TEST_WRONG_BUILD, for the same ABI with another build signature (the old string
// ABI): `topofuzz diff --adapter` must refuse it before touching anything but its first three
// members (tests/plugin_check.py).
#include "topofuzz/diff/plugin.hpp"

namespace {

topofuzz::diff::Adapter* make_nothing(const char*) { return nullptr; }
const char* no_error() { return "this plugin makes no adapter"; }

#ifdef TOPOFUZZ_TEST_WRONG_BUILD
constexpr int abi = topofuzz::diff::kAdapterAbi;
constexpr const char* build = "cxx11-abi=0 string=8 HalfEdgeView=1 Capabilities=1 Applied=1";
#else
constexpr int abi = topofuzz::diff::kAdapterAbi + 1;
constexpr topofuzz::diff::BuildSignature signature = topofuzz::diff::adapter_build_signature();
constexpr const char* build = signature.c_str();
#endif
const topofuzz::diff::AdapterPlugin wrong_plugin{
    abi,           TOPOFUZZ_VERSION, build, "wrong", "an adapter plugin this topofuzz cannot use",
    &make_nothing, &no_error};

}  // namespace

extern "C" TOPOFUZZ_PLUGIN_EXPORT const topofuzz::diff::AdapterPlugin* topofuzz_adapter_plugin() {
  return &wrong_plugin;
}
