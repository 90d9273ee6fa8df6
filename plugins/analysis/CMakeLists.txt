# Game-theoretic analysis of a population of trackers and targets: meta-game payoff tables,
# Nash equilibria (NLopt), bootstrap intervals. A plain library (it registers nothing),
# linked into the `advat` program for `advat nash`.
add_library(advat_analysis STATIC meta_game.cc nash.cc bootstrap.cc population.cc)
target_link_libraries(advat_analysis PUBLIC advat_core PkgConfig::NLOPT)
target_include_directories(advat_analysis PUBLIC ${PROJECT_SOURCE_DIR}/plugins)

# Known-answer games and the certification checks every solver answer must pass, shared by
# the library test here and the `advat nash` end-to-end test in tests/e2e.
if(ADVAT_BUILD_TESTS)
  add_library(advat_analysis_testing STATIC analysis_testing.cc)
  target_link_libraries(advat_analysis_testing PUBLIC advat_analysis GTest::gtest)
endif()
advat_test(analysis_test SOURCES analysis_test.cc LIBS advat_analysis_testing)
advat_bench(nash_bench SOURCES ${PROJECT_SOURCE_DIR}/bench/nash_bench.cc LIBS advat_analysis)
advat_test(population_test SOURCES population_test.cc LIBS advat_analysis)
