# ADVAT_SANITIZE: a comma-separated list of GCC/Clang sanitizers compiled into every target.
#   ""                 (default) none.
#   address,undefined  ASan + UBSan (either alone too): memory errors and undefined behaviour.
#   thread             TSan: data races. Cannot be combined with address.
# A sanitizer build is -O1 -g with frame pointers (readable stacks, tolerable speed) whatever
# CMAKE_BUILD_TYPE says, and never LTO. .ci/run builds and runs two of them (build-asan,
# build-tsan) on a subset of the tests; the runtime options it uses are in .ci/run.
# An instrumented build (sanitizers, fuzzing) is -O1 -g whatever CMAKE_BUILD_TYPE says, and
# never LTO: the build type's -O3 is replaced (the last -O on the command line wins, and
# add_compile_options comes before the type's flags). NDEBUG stays as the build type has it,
# so that the code under test is the released code. A macro: it sets the caller's variables.
macro(advat_instrumented_build_flags)
  foreach(type RELEASE RELWITHDEBINFO MINSIZEREL)
    set(CMAKE_CXX_FLAGS_${type} "-O1 -g -DNDEBUG")
    set(CMAKE_C_FLAGS_${type} "-O1 -g -DNDEBUG")
  endforeach()
  set(CMAKE_CXX_FLAGS_DEBUG "-O1 -g")
  set(CMAKE_C_FLAGS_DEBUG "-O1 -g")
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
endmacro()

set(ADVAT_SANITIZE "" CACHE STRING "Sanitizers: empty, or a comma list of address, undefined, thread")
if(NOT ADVAT_SANITIZE STREQUAL "")
  string(REPLACE "," ";" advat_sanitizers "${ADVAT_SANITIZE}")
  foreach(s IN LISTS advat_sanitizers)
    if(NOT s MATCHES "^(address|undefined|thread)$")
      message(FATAL_ERROR "ADVAT_SANITIZE='${ADVAT_SANITIZE}': unknown sanitizer '${s}'; expected "
                          "a comma list of address, undefined, thread")
    endif()
  endforeach()
  if("thread" IN_LIST advat_sanitizers AND "address" IN_LIST advat_sanitizers)
    message(FATAL_ERROR "ADVAT_SANITIZE='${ADVAT_SANITIZE}': thread and address cannot be combined")
  endif()
  set(advat_sanitize_flags -fsanitize=${ADVAT_SANITIZE} -fno-omit-frame-pointer)
  if("undefined" IN_LIST advat_sanitizers)
    # A finding is an error that fails the test, not a line in a log nobody reads.
    list(APPEND advat_sanitize_flags -fno-sanitize-recover=undefined)
  endif()
  add_compile_options(${advat_sanitize_flags} -O1 -g)
  add_link_options(-fsanitize=${ADVAT_SANITIZE})
  advat_instrumented_build_flags()
  message(STATUS "advat: sanitizers ${ADVAT_SANITIZE} (-O1 -g, no LTO)")
endif()
