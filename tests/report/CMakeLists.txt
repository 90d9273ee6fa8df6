# report.html in headless Chromium (Debian chromium, .ci/install-deps): every picture and
# video of the page loads, and a screenshot to look at is left in the build tree
# (report_screenshots/). The experiment case trains the short ablation (a few minutes).
if(TARGET advat AND Python3_EXECUTABLE)
  foreach(case experiment videos broken)
    add_test(NAME report.browser_${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
                     $<TARGET_FILE:advat> ${PROJECT_SOURCE_DIR}
                     ${PROJECT_BINARY_DIR}/report_screenshots --case ${case})
  endforeach()
  set_tests_properties(report.browser_experiment report.browser_videos report.browser_broken
                       PROPERTIES LABELS report SKIP_RETURN_CODE 77 TIMEOUT 1500)
endif()
