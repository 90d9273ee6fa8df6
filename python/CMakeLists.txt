pybind11_add_module(_advat src/module.cc)
target_link_libraries(_advat PRIVATE advat_core ${CMAKE_DL_LIBS})
advat_link_all_plugins(_advat)
target_include_directories(_advat PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

set_target_properties(_advat PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/advat)
# Installed, the extension finds libadvat.so beside itself (site-packages) or in the prefix's
# lib/ three levels up (lib/advat/python/advat); in the build tree CMake's build RPATH points
# at core/.
set_target_properties(_advat PROPERTIES INSTALL_RPATH "$ORIGIN;$ORIGIN/../../..")

install(TARGETS _advat LIBRARY DESTINATION ${ADVAT_PROGRAM_PYTHON_DIR}/advat)
install(TARGETS _advat LIBRARY DESTINATION ${ADVAT_PYTHON_INSTALL_DIR}/advat COMPONENT python
        EXCLUDE_FROM_ALL)
install(TARGETS advat_core LIBRARY DESTINATION ${ADVAT_PYTHON_INSTALL_DIR}/advat COMPONENT python
        EXCLUDE_FROM_ALL)

if(ADVAT_BUILD_TESTS)
  # Run from the source root (tests read scenarios/ by relative path); ADVAT_BIN is the CLI
  # the trace-equivalence test compares against, ADVAT_SAMPLE_PLUGIN a test plugin
  # (tests/plugin). tests/results runs on its own (python_results, above).
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --ignore=${CMAKE_CURRENT_SOURCE_DIR}/tests/results ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ADVAT_BIN=$<TARGET_FILE:advat>;ADVAT_SAMPLE_PLUGIN=$<TARGET_FILE:advat_sample_plugin>;ADVAT_BUILD_DIR=${PROJECT_BINARY_DIR};ADVAT_PYTHON_INSTALL_DIR=${ADVAT_PYTHON_INSTALL_DIR};PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600)
endif()
