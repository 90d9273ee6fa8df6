# The advat executable as a user meets it: exit codes, one-line errors, the files it writes.
# A learner that is not compiled into advat: train, eval and experiment must work for it.
advat_test_plugin(advat_bandit_learner SOURCES bandit_learner.cc)
advat_test(cli_test SOURCES cli_test.cc)
if(TARGET cli_test)
  add_dependencies(cli_test advat advat_bandit_learner advat_sample_plugin advat_wrong_api_plugin advat_no_entry_plugin)
  target_compile_definitions(cli_test PRIVATE
      ADVAT_BIN="$<TARGET_FILE:advat>"
      SAMPLE_PLUGIN="$<TARGET_FILE:advat_sample_plugin>"
      BANDIT_PLUGIN="$<TARGET_FILE:advat_bandit_learner>"
      WRONG_API_PLUGIN="$<TARGET_FILE:advat_wrong_api_plugin>"
      NO_ENTRY_PLUGIN="$<TARGET_FILE:advat_no_entry_plugin>")
endif()
target_link_libraries(advat_bandit_learner PRIVATE advat_core)
