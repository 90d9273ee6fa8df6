add_executable(advat main.cc run_commands.cc render_frames.cc list_command.cc train_command.cc experiment_command.cc
               nash_command.cc crossplay_command.cc)
target_link_libraries(advat PRIVATE advat_core advat_analysis CLI11::CLI11)
advat_link_all_plugins(advat)
set_target_properties(advat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
