/// A shared library that loads but exports no `kleg_register_phases`: the
/// loader must refuse it with a message naming the file (tested in
/// tests/phases/test_plugins.cpp).

extern "C" int kleg_not_a_plugin_marker() { return 0; }
