# The Python package `advat` (docs/python.md). Its pure-Python half, with advat.results (the
# plots and notebooks of run directories, which need no compiled code), is always built and
# installed: the advat program draws its plots with it. With ADVAT_BUILD_PYTHON the pybind11
# extension _advat, linked with the core and every in-tree plugin, joins it. Both go to
# ${PROJECT_BINARY_DIR}/python (PYTHONPATH=build/python imports it; the advat program in the
# build tree finds it there) and, installed, to <prefix>/lib/advat/python (the installed
# program finds it there, cli/exporter.cc) and with `--component python` to site-packages.
set(python_sources advat/__init__.py advat/spaces.py advat/envs.py advat/lab.py
                   advat/results/__init__.py
                   advat/results/sweep.py advat/results/population.py advat/results/psro.py
                   advat/results/export.py)
foreach(f ${python_sources})
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/${f} COPYONLY)
endforeach()
# The shipped scenarios travel with the package: advat.make("grid_block_nav") and
# gymnasium.make("advat/grid_block_nav-v0") find them there.
file(GLOB advat_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(f ${advat_scenarios})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/advat/scenarios/${n} COPYONLY)
endforeach()

# Beside the program, in the default installation: a prefix is complete and can be moved.
set(ADVAT_PROGRAM_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/advat/python)
foreach(f ${python_sources})
  get_filename_component(d ${f} DIRECTORY)
  install(FILES ${f} DESTINATION ${ADVAT_PROGRAM_PYTHON_DIR}/${d})
endforeach()
install(FILES ${advat_scenarios} DESTINATION ${ADVAT_PROGRAM_PYTHON_DIR}/advat/scenarios)

# Default of --component python: where pip would install for this Python (Debian:
# /usr/local/lib/python3.X/dist-packages, on sys.path), else its site-packages; when that is
# not writable (an ordinary user), the user's site-packages (~/.local/lib/python3.X/
# site-packages, on the user's sys.path), as pip falls back to --user.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c [=[
import os, site, sysconfig
platlib = sysconfig.get_path("platlib")
parent = platlib
while not os.path.exists(parent):
    parent = os.path.dirname(parent)
print(platlib if os.access(parent, os.W_OK) else site.getusersitepackages())]=]
  OUTPUT_VARIABLE advat_platlib OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR advat_platlib STREQUAL "")
  set(advat_platlib "${Python3_SITEARCH}")
endif()
set(ADVAT_PYTHON_INSTALL_DIR "${advat_platlib}" CACHE PATH
    "where `cmake --install --component python` puts the advat Python package (directory on the Python's sys.path)")
# Only with --component python: a plain `cmake --install build --prefix P` writes into P alone.
foreach(f ${python_sources})
  get_filename_component(d ${f} DIRECTORY)
  install(FILES ${f} DESTINATION ${ADVAT_PYTHON_INSTALL_DIR}/${d} COMPONENT python
          EXCLUDE_FROM_ALL)
endforeach()
install(FILES ${advat_scenarios} DESTINATION ${ADVAT_PYTHON_INSTALL_DIR}/advat/scenarios
        COMPONENT python EXCLUDE_FROM_ALL)

if(ADVAT_BUILD_TESTS)
  # The plots with the source tree's pure-Python package alone: no extension on the path.
  add_test(NAME python_results
           COMMAND ${Python3_EXECUTABLE} -m unittest discover -s
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests/results -t ${CMAKE_CURRENT_SOURCE_DIR}/tests/results
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # No __pycache__ in the source tree; MPLBACKEND keeps matplotlib off any display.
  set_tests_properties(python_results PROPERTIES TIMEOUT 600
                       ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;ADVAT_BIN=$<TARGET_FILE:advat>")
endif()

if(NOT ADVAT_BUILD_PYTHON)
  return()
endif()

pybind11_add_module(_advat src/module.cc src/lab.cc)
target_link_libraries(_advat PRIVATE advat_core advat_lab ${CMAKE_DL_LIBS})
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
install(TARGETS advat_core advat_lab LIBRARY DESTINATION ${ADVAT_PYTHON_INSTALL_DIR}/advat
        COMPONENT python EXCLUDE_FROM_ALL)

if(ADVAT_BUILD_TESTS)
  # Run from the source root (tests read scenarios/ by relative path); ADVAT_BIN is the CLI
  # the trace-equivalence test compares against, ADVAT_SAMPLE_PLUGIN a test plugin
  # (tests/plugin). tests/results runs on its own (python_results, above).
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --ignore=${CMAKE_CURRENT_SOURCE_DIR}/tests/results ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # A TSan-built extension needs its runtime loaded before the (uninstrumented) interpreter
  # starts ("cannot allocate memory in static TLS block" otherwise).
  set(advat_python_preload "")
  if(ADVAT_SANITIZE MATCHES "thread")
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libtsan.so
                    OUTPUT_VARIABLE advat_libtsan OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(advat_python_preload "LD_PRELOAD=${advat_libtsan};")
  endif()
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "${advat_python_preload}PYTHONPATH=${PROJECT_BINARY_DIR}/python;ADVAT_BIN=$<TARGET_FILE:advat>;ADVAT_SAMPLE_PLUGIN=$<TARGET_FILE:advat_sample_plugin>;ADVAT_BUILD_DIR=${PROJECT_BINARY_DIR};ADVAT_PYTHON_INSTALL_DIR=${ADVAT_PYTHON_INSTALL_DIR};PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600)
  if(ADVAT_SANITIZE MATCHES "thread")
    # The vector env from Python under ThreadSanitizer (.ci/run's TSan step): its pool's
    # threads, and four Python threads calling step() on one env while it releases the GIL
    # (the double free its call lock fixed: without that lock TSan reports the race in
    # VectorEnv::step). Its own TSAN_OPTIONS, so that a race fails it whatever the caller set.
    add_test(NAME python_vector_env_threads
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_vector_env.py
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_vector_env_threads PROPERTIES
      ENVIRONMENT "${advat_python_preload}TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=${PROJECT_SOURCE_DIR}/.ci/tsan.supp;PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1"
      TIMEOUT 600)
  endif()
endif()
