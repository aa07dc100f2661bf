# Writes OUTPUT, a header defining ASPECTLAB_BUILT_GIT_VERSION as `git describe` of SOURCE_DIR
# says now. Run at every build (the aspectlab_git_version target), so the version logged with
# each trial is the checkout's, not the one the build was configured at; the file is rewritten
# only when the version changed, so an unchanged checkout recompiles nothing.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT version)
  set(version "unknown")
endif()
set(content "#pragma once\n#define ASPECTLAB_BUILT_GIT_VERSION \"${version}\"\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL content)
  file(WRITE ${OUTPUT} "${content}")
endif()
