add_executable(advat exploit_command.cc main.cc run_commands.cc render_frames.cc list_command.cc train_command.cc experiment_command.cc
               sweep.cc sweep_report.cc paired_command.cc mpi_session.cc tune_command.cc
               nash_command.cc crossplay_command.cc population_command.cc exporter.cc)
target_link_libraries(advat PRIVATE advat_core advat_analysis CLI11::CLI11)
advat_link_all_plugins(advat)
set_target_properties(advat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# MPI is optional: with it, `mpirun -n N advat experiment` splits a sweep over the ranks.
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  target_link_libraries(advat PRIVATE MPI::MPI_C)
  target_compile_definitions(advat PRIVATE ADVAT_HAVE_MPI)
endif()
# Plots are drawn by the Python package advat.results installed beside the program
# (python/CMakeLists.txt): found from the program's own path (exporter.cc), relative, so that
# a moved prefix works and no source path is compiled in.
file(RELATIVE_PATH advat_bin_to_python ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/advat/python)
target_compile_definitions(advat PRIVATE ADVAT_PYTHON_FROM_BIN="${advat_bin_to_python}")
