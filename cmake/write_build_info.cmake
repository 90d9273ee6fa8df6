# Script mode (cmake -P), run at every build: writes OUT, a header defining ADVAT_GIT_COMMIT
# as `git describe --always --dirty` of SRC_DIR ("unknown" outside a git checkout). The file
# is rewritten only when its text changes, so a build with nothing new recompiles nothing.
set(commit "unknown")
find_program(ADVAT_GIT git)
if(ADVAT_GIT)
  execute_process(COMMAND ${ADVAT_GIT} -C ${SRC_DIR} describe --always --dirty --abbrev=12
                  OUTPUT_VARIABLE described RESULT_VARIABLE rc ERROR_QUIET
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(rc EQUAL 0 AND described)
    set(commit ${described})
  endif()
endif()
set(text "// Generated at build time by cmake/write_build_info.cmake.\n#define ADVAT_GIT_COMMIT \"${commit}\"\n")
set(old "")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
