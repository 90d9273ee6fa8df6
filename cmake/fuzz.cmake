# ADVAT_FUZZ=ON: the libFuzzer targets in tests/fuzz (docs/testing.md "Fuzzing"). Clang only
# (Debian clang-15 and libfuzzer-15-dev): every target is compiled with fuzzer coverage,
# ASan and UBSan (-O1 -g, no LTO, as cmake/sanitize.cmake does), and only the fuzz programs
# link libFuzzer's main. Configure with -DCMAKE_C_COMPILER=clang-15
# -DCMAKE_CXX_COMPILER=clang++-15 and build only the *_fuzz targets you want.
option(ADVAT_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
if(ADVAT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ADVAT_FUZZ=ON needs clang (libFuzzer), this is "
                        "${CMAKE_CXX_COMPILER_ID}; configure with -DCMAKE_C_COMPILER=clang-15 "
                        "-DCMAKE_CXX_COMPILER=clang++-15")
  endif()
  if(NOT ADVAT_SANITIZE STREQUAL "")
    message(FATAL_ERROR "ADVAT_FUZZ=ON brings its own sanitizers (address,undefined); "
                        "leave ADVAT_SANITIZE empty")
  endif()
  # A finding is a crash libFuzzer saves, not a line in a log.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=address,undefined)
  advat_instrumented_build_flags()  # cmake/sanitize.cmake
  message(STATUS "advat: libFuzzer targets (fuzzer-no-link,address,undefined; -O1 -g)")
endif()
