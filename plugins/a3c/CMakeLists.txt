# A3C learners (paper 4.3): networks in nn/, the shared-Adam Hogwild learner and the
# `a3c` policy (learning during `advat train`, greedy from a checkpoint in `advat eval`).
add_subdirectory(nn)

# The network specs in nn/specs/ are compiled in, so `network: tracker_2d` works from any
# directory; a path to a YAML file works too.
set(spec_cc ${CMAKE_CURRENT_BINARY_DIR}/builtin_specs.cc)
file(GLOB spec_files ${CMAKE_CURRENT_SOURCE_DIR}/nn/specs/*.yaml)
set(spec_entries "")
foreach(f IN LISTS spec_files)
  get_filename_component(n ${f} NAME_WE)
  file(READ ${f} text)
  string(APPEND spec_entries "    {\"${n}\", R\"ADVATSPEC(${text})ADVATSPEC\"},\n")
endforeach()
file(CONFIGURE OUTPUT ${spec_cc} CONTENT
"// Generated from plugins/a3c/nn/specs/*.yaml by CMake; do not edit.
#include \"a3c/builtin_specs.h\"
namespace advat::a3c {
const std::map<std::string, std::string>& builtin_specs() {
  static const std::map<std::string, std::string> specs = {
@spec_entries@  };
  return specs;
}
}  // namespace advat::a3c
" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${spec_files})

advat_plugin(advat_a3c
  SOURCES shared_adam.cc checkpoint.cc agent.cc learner_common.cc learner.cc ${spec_cc}
  LIBS advat_nn)

advat_test(a3c_test SOURCES a3c_test.cc LIBS advat_a3c advat_gridworld advat_rewards advat_opponents)

