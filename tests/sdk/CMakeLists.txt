# The SDK as a plugin author meets it: install this build into a temporary prefix, build
# examples/plugin against it, run its conformance tests, load it into the installed advat
# both ways and play episodes, and check that a plugin reporting another API version is
# refused. Needs the whole tree built (it installs it); builds things, hence RUN_SERIAL.
add_test(NAME sdk.install_build_load_example
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk_test.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work
                 ${CMAKE_COMMAND} ${CMAKE_CTEST_COMMAND} ${CMAKE_CXX_COMPILER}
                 "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(sdk.install_build_load_example PROPERTIES
                     LABELS sdk RUN_SERIAL TRUE TIMEOUT 600)

# The installed program on its own: from a moved prefix, with the source and build trees out
# of reach, advat experiment and advat export draw their plots with the Python package
# installed beside the program, and a moved experiment directory executes its notebook.
# Exit 77 (skipped) only when jupyter nbconvert is not installed.
add_test(NAME sdk.installed_program_draws_plots
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_plots_test.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_COMMAND})
set_tests_properties(sdk.installed_program_draws_plots PROPERTIES
                     LABELS sdk SKIP_RETURN_CODE 77 TIMEOUT 600)
