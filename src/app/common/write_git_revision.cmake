# Run at every build (src/app/common/CMakeLists.txt): writes OUTPUT, a header defining
# VFC_GIT_REVISION as `git rev-parse HEAD`, with "-dirty" when tracked files differ from it, or
# "unknown" outside a git checkout. The file is rewritten only when that changes, so a build
# without a new commit recompiles nothing.
set(revision "unknown")
if(GIT_EXECUTABLE)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                    OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
    if(rc EQUAL 0 AND NOT head STREQUAL "")
        set(revision "${head}")
        # --no-optional-locks: a build must not take the index lock from a git command run meanwhile.
        execute_process(COMMAND ${GIT_EXECUTABLE} --no-optional-locks status --porcelain --untracked-files=no
                        WORKING_DIRECTORY ${SOURCE_DIR}
                        OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
        if(rc EQUAL 0 AND NOT changes STREQUAL "")
            set(revision "${revision}-dirty")
        endif()
    endif()
endif()
set(content "// Written by write_git_revision.cmake at build time.\n#define VFC_GIT_REVISION \"${revision}\"\n")
if(EXISTS "${OUTPUT}")
    file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL content)
    file(WRITE "${OUTPUT}" "${content}")
endif()
