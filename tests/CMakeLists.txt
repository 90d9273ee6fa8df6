# Shared test support: the world conformance harness every world must pass and the
# allocation counter. Installed as advat::conformance (cmake/sdk.cmake), so an
# out-of-tree world is checked by the same code as the built-in ones.
add_library(advat_conformance STATIC world_conformance.cc allocation_counter.cc)
target_link_libraries(advat_conformance PUBLIC advat_core GTest::gtest)
target_include_directories(advat_conformance
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/advat/testing>)
set_target_properties(advat_conformance PROPERTIES EXPORT_NAME conformance)
add_library(advat::conformance ALIAS advat_conformance)

# Each subfolder (core, config, e2e, ...) declares its own tests.
file(GLOB advat_test_dirs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(f IN LISTS advat_test_dirs)
  get_filename_component(d ${f} DIRECTORY)
  add_subdirectory(${d})
endforeach()

# Who may include whom (layering_test.sh's opening comment), on the source tree; and the
# script shown to fail on fake trees with violations, a missing folder and a failing grep.
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh
                               ${PROJECT_SOURCE_DIR})
add_test(NAME layering_catches_violations
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_selftest.sh violations)
add_test(NAME layering_fails_on_errors
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_selftest.sh errors)

# The random-kill harness, short form (docs/testing.md has the long one): SIGKILLs of train,
# experiment, crossplay and exploit at seeded moments, reruns, outputs against one sitting.
if(TARGET advat)
  add_test(NAME kill_harness
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_harness.py
                   --advat $<TARGET_FILE:advat> --kills 2 --seed 1
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(kill_harness PROPERTIES LABELS kill TIMEOUT 900)
  # Full disk and read-only --out (docs/testing.md): mounts tmpfs, skipped (77) without root.
  add_test(NAME full_disk
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/full_disk_test.py
                   --advat $<TARGET_FILE:advat>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(full_disk PROPERTIES LABELS disk TIMEOUT 600 SKIP_RETURN_CODE 77)
  # docs/slurm/submit.sh on a one-node Slurm cluster the test starts (docs/cluster.md): needs
  # root, slurm-wlm and munge, else skipped (77).
  add_test(NAME slurm
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.py
                   --advat $<TARGET_FILE:advat>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm PROPERTIES LABELS slurm TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
# bench/soak.py runs and writes what it should (a few seconds of each mode; the soak itself is
# a benchmark, docs/testing.md "Memory over a long run").
if(TARGET advat AND TARGET _advat)
  add_test(NAME soak_smoke
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/soak_smoke_test.py
                   --advat $<TARGET_FILE:advat> --python-path ${PROJECT_BINARY_DIR}/python)
  set_tests_properties(soak_smoke PROPERTIES TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()
