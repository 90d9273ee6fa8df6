// A shared library that is not an advat plugin: it has no advat_plugin_entry.
extern "C" __attribute__((visibility("default"))) int advat_test_not_a_plugin() { return 42; }
