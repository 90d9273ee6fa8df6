# docs/results.md tied to docs/data/: every table names its data or says it has none, every
# number equals its CSV, and the CSVs are remade by advat combine/paired (docs/data/README.md);
# and the check shown to catch a changed number, bold, marker, episode and part.
if(Python3_EXECUTABLE)
  add_test(NAME results.text_matches_data
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_results.py
                   $<TARGET_FILE:advat> ${PROJECT_SOURCE_DIR})
  add_test(NAME results.check_catches_drift
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/drift_selftest.sh
                   $<TARGET_FILE:advat> ${PROJECT_SOURCE_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(results.text_matches_data results.check_catches_drift
                       PROPERTIES LABELS results TIMEOUT 300)
endif()
