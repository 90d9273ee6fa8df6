# Shared-library plugin loading (core/src/plugin.cc): a sample plugin and the broken variants
# the loader must refuse, built from one source.
advat_test_plugin(advat_sample_plugin SOURCES sample_plugin.cc)
advat_test_plugin(advat_wrong_api_plugin SOURCES sample_plugin.cc
                  DEFINES "ADVAT_PLUGIN_API_VERSION=(::advat::kPluginApiVersion+1)")
advat_test_plugin(advat_wrong_size_plugin SOURCES sample_plugin.cc
                  DEFINES ADVAT_TEST_WRONG_SIZE=world_entry_size)
advat_test_plugin(advat_wrong_learner_size_plugin SOURCES sample_plugin.cc
                  DEFINES ADVAT_TEST_WRONG_SIZE=learner_entry_size)
advat_test_plugin(advat_duplicate_plugin SOURCES sample_plugin.cc DEFINES ADVAT_TEST_DUPLICATE)
advat_test_plugin(advat_no_entry_plugin SOURCES no_entry_plugin.cc)

advat_test(plugin_test SOURCES plugin_test.cc LIBS advat_test_fakes)
if(TARGET plugin_test)
  set(test_plugins advat_sample_plugin advat_wrong_api_plugin advat_wrong_size_plugin
                   advat_wrong_learner_size_plugin advat_duplicate_plugin advat_no_entry_plugin)
  add_dependencies(plugin_test ${test_plugins})
  target_compile_definitions(plugin_test PRIVATE
      SAMPLE_PLUGIN="$<TARGET_FILE:advat_sample_plugin>"
      WRONG_API_PLUGIN="$<TARGET_FILE:advat_wrong_api_plugin>"
      WRONG_SIZE_PLUGIN="$<TARGET_FILE:advat_wrong_size_plugin>"
      WRONG_LEARNER_SIZE_PLUGIN="$<TARGET_FILE:advat_wrong_learner_size_plugin>"
      DUPLICATE_PLUGIN="$<TARGET_FILE:advat_duplicate_plugin>"
      NO_ENTRY_PLUGIN="$<TARGET_FILE:advat_no_entry_plugin>")
endif()
