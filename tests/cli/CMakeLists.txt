# Every numeric option of every subcommand, walked from the app itself, refuses a bad value
# with the project's one-line message.
advat_test(cli_options_test SOURCES options_test.cc LIBS advat_cli)
if(TARGET cli_options_test)
  add_dependencies(cli_options_test advat)
  target_compile_definitions(cli_options_test PRIVATE ADVAT_BIN="$<TARGET_FILE:advat>")
endif()
