# ADVAT_ISA: the x86-64 micro-architecture level the whole build targets.
#   auto (default): x86-64-v4 (AVX-512 F/BW/CD/DQ/VL) if the compiler supports it and the
#                   configuring machine's CPU has it, else x86-64-v3 (AVX2, FMA, BMI2) if the
#                   CPU has that, else baseline x86-64.
#   x86-64-v4, x86-64-v3, x86-64-v2, x86-64: pinned (e.g. to build for machines without
#                   AVX-512 on one that has it; CI builds and tests a pinned x86-64-v3 too).
# The level changes floating-point results (wider vectors sum in another order), so it is
# part of what "same build" means for reproducibility; `advat --version` prints it.
set(ADVAT_ISA "auto" CACHE STRING "x86-64 level: auto, x86-64-v4, x86-64-v3, x86-64-v2, x86-64")
set_property(CACHE ADVAT_ISA PROPERTY STRINGS auto x86-64-v4 x86-64-v3 x86-64-v2 x86-64)

include(CheckCXXCompilerFlag)
set(advat_isa_level "")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(ADVAT_ISA STREQUAL "auto")
    set(cpu_flags "")
    if(EXISTS /proc/cpuinfo)
      file(STRINGS /proc/cpuinfo cpu_flags REGEX "^flags" LIMIT_COUNT 1)
    endif()
    set(has_v4 TRUE)
    foreach(f avx512f avx512bw avx512cd avx512dq avx512vl)
      if(NOT cpu_flags MATCHES " ${f}( |$)")
        set(has_v4 FALSE)
      endif()
    endforeach()
    set(has_v3 TRUE)
    foreach(f avx2 fma bmi2)
      if(NOT cpu_flags MATCHES " ${f}( |$)")
        set(has_v3 FALSE)
      endif()
    endforeach()
    check_cxx_compiler_flag(-march=x86-64-v4 advat_compiler_has_v4)
    if(has_v4 AND advat_compiler_has_v4)
      set(advat_isa_level x86-64-v4)
    elseif(has_v3)
      set(advat_isa_level x86-64-v3)
    else()
      set(advat_isa_level x86-64)
    endif()
  elseif(ADVAT_ISA MATCHES "^x86-64(-v[234])?$")
    set(advat_isa_level ${ADVAT_ISA})
  else()
    message(FATAL_ERROR "ADVAT_ISA='${ADVAT_ISA}': expected auto, x86-64-v4, x86-64-v3, "
                        "x86-64-v2 or x86-64")
  endif()
  add_compile_options(-march=${advat_isa_level})
  # GCC 12's avx512fintrin.h initialises a variable with itself, so every inlined use of
  # Eigen's AVX-512 reductions raises a false -Wmaybe-uninitialized (hundreds per build;
  # GCC bug 105593, fixed in GCC 13).
  if(advat_isa_level STREQUAL "x86-64-v4" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
else()
  set(advat_isa_level ${CMAKE_SYSTEM_PROCESSOR})
endif()
add_compile_definitions(ADVAT_ISA_LEVEL="${advat_isa_level}")
message(STATUS "advat: instruction set ${advat_isa_level} (ADVAT_ISA=${ADVAT_ISA})")
