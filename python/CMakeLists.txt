# The Python package `advat` (docs/python.md): the pybind11 extension _advat, linked with the
# core and every in-tree plugin, next to the pure-Python half, in ${PROJECT_BINARY_DIR}/python
# so that PYTHONPATH=build/python imports it; `cmake --install` puts both into site-packages.
pybind11_add_module(_advat src/module.cc)
target_link_libraries(_advat PRIVATE advat_core ${CMAKE_DL_LIBS})
advat_link_all_plugins(_advat)
target_include_directories(_advat PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

set(ADVAT_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/advat)
set_target_properties(_advat PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ADVAT_PYTHON_PACKAGE_DIR})
# Installed, the extension finds libadvat.so beside itself; in the build tree CMake's build
# RPATH points at core/.
set_target_properties(_advat PROPERTIES INSTALL_RPATH "$ORIGIN")

set(python_sources advat/__init__.py advat/spaces.py advat/envs.py)
foreach(f ${python_sources})
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/${f} COPYONLY)
endforeach()

# Default: where pip would install for this Python (Debian: /usr/local/lib/python3.X/
# dist-packages, on sys.path), else its site-packages.
execute_process(COMMAND ${Python3_EXECUTABLE} -c
                        "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE advat_platlib OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR advat_platlib STREQUAL "")
  set(advat_platlib "${Python3_SITEARCH}")
endif()
set(ADVAT_PYTHON_INSTALL_DIR "${advat_platlib}" CACHE PATH
    "where `cmake --install` puts the advat Python package (directory on the Python's sys.path)")
install(TARGETS _advat LIBRARY DESTINATION ${ADVAT_PYTHON_INSTALL_DIR}/advat COMPONENT python)
install(TARGETS advat_core LIBRARY DESTINATION ${ADVAT_PYTHON_INSTALL_DIR}/advat COMPONENT python)
foreach(f ${python_sources})
  install(FILES ${f} DESTINATION ${ADVAT_PYTHON_INSTALL_DIR}/advat COMPONENT python)
endforeach()

if(ADVAT_BUILD_TESTS)
  # Run from the source root (tests read scenarios/ by relative path); ADVAT_BIN is the CLI
  # the trace-equivalence test compares against, ADVAT_SAMPLE_PLUGIN a test plugin
  # (tests/config).
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ADVAT_BIN=$<TARGET_FILE:advat>;ADVAT_SAMPLE_PLUGIN=$<TARGET_FILE:advat_sample_plugin>;ADVAT_BUILD_DIR=${PROJECT_BINARY_DIR};ADVAT_PYTHON_INSTALL_DIR=${ADVAT_PYTHON_INSTALL_DIR};PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600)
endif()
