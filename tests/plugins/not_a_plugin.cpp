// A shared object without topofuzz_adapter_plugin(): `topofuzz diff --adapter` must say it is
// not a topofuzz adapter plugin (tests/plugin_check.py).
extern "C" __attribute__((visibility("default"))) int not_a_topofuzz_plugin() { return 42; }
