# The CSV -> plot / notebook exporter is Python (Debian's python3-matplotlib and
# python3-nbformat); its unittest suite runs under ctest like the C++ tests.
add_test(NAME notebooks_export
         COMMAND /usr/bin/python3 -m unittest -v test_export
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# No __pycache__ in the source tree; MPLBACKEND keeps matplotlib off any display.
set_tests_properties(notebooks_export PROPERTIES TIMEOUT 600
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
