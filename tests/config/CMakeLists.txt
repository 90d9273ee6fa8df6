# Scenario config: strict YAML, overrides, the resolved form (over the fakes).
advat_test(config_test SOURCES config_test.cc LIBS advat_test_fakes)
