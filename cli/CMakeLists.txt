# The argument parsing and printing of `advat`, as objects that the program and the option
# test (tests/cli) share: the test walks the very app main() parses with.
add_library(advat_cli OBJECT program.cc run_commands.cc list_command.cc
            eval_command.cc render_command.cc train_command.cc experiment_command.cc
            paired_command.cc combine_command.cc tune_command.cc exploit_command.cc psro_command.cc
            nash_command.cc crossplay_command.cc population_command.cc export_command.cc
            report_command.cc exporter.cc)
target_link_libraries(advat_cli PUBLIC advat_core advat_lab CLI11::CLI11)
target_include_directories(advat_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Plots are drawn by the Python package advat.results installed beside the program
# (python/CMakeLists.txt): found from the program's own path (exporter.cc), relative, so that
# a moved prefix works and no source path is compiled in.
file(RELATIVE_PATH advat_bin_to_python ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/advat/python)
target_compile_definitions(advat_cli PRIVATE ADVAT_PYTHON_FROM_BIN="${advat_bin_to_python}")
add_executable(advat main.cc)
target_link_libraries(advat PRIVATE advat_cli)
advat_link_all_plugins(advat)
set_target_properties(advat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
