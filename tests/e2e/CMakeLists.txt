# The advat executable as a user meets it: exit codes, one-line errors, the files it writes.
advat_test(cli_test SOURCES cli_test.cc)
if(TARGET cli_test)
  add_dependencies(cli_test advat advat_sample_plugin advat_wrong_api_plugin advat_no_entry_plugin)
  target_compile_definitions(cli_test PRIVATE
      ADVAT_BIN="$<TARGET_FILE:advat>"
      SAMPLE_PLUGIN="$<TARGET_FILE:advat_sample_plugin>"
      WRONG_API_PLUGIN="$<TARGET_FILE:advat_wrong_api_plugin>"
      NO_ENTRY_PLUGIN="$<TARGET_FILE:advat_no_entry_plugin>")
endif()

# `advat nash` on the known-answer games of plugins/analysis, and `advat crossplay`, through
# the program.
advat_test(analysis_cli_test SOURCES analysis_cli_test.cc LIBS advat_analysis_testing)
if(TARGET analysis_cli_test)
  add_dependencies(analysis_cli_test advat)
  target_compile_definitions(analysis_cli_test PRIVATE ADVAT_BIN="$<TARGET_FILE:advat>")
endif()
