# Test-only registry entries (fakes.h) for the tests of scenarios, evaluation and plugin
# loading, so that they depend on no in-tree plugin. An object library: the registrations
# are static initialisers that an archive would let the linker drop.
add_library(advat_test_fakes OBJECT fakes.cc)
target_link_libraries(advat_test_fakes PUBLIC advat_core GTest::gtest)
target_include_directories(advat_test_fakes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
