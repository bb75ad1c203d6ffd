# Writes OUT (a header defining SENSEPATH_CODE_VERSION) from `git describe --always --dirty` of
# SOURCE, or "unknown" outside a git checkout. Run at every build; the file is rewritten only
# when the version changes, so an unchanged tree rebuilds nothing.
execute_process(COMMAND git describe --always --dirty
                WORKING_DIRECTORY ${SOURCE}
                OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR version STREQUAL "")
  set(version "unknown")
endif()
set(text "#pragma once\n// Generated at build time by experiments/cmake/version.cmake.\n#define SENSEPATH_CODE_VERSION \"${version}\"\n")
set(old "")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
