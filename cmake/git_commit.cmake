# Run by the cdpr_git_commit target at every build (CMakeLists.txt), so that summary.json names
# the commit the binary was built from, not the one CMake was configured at. Writes OUT, and
# touches it only when the text changes, so an unchanged commit rebuilds nothing.
#   cmake -DSOURCE_DIR=... -DGIT_EXECUTABLE=... -DOUT=... -P git_commit.cmake
set(commit "unknown")
if(GIT_EXECUTABLE AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --short=12 HEAD
                  WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE head RESULT_VARIABLE rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rc EQUAL 0 AND head)
    set(commit "${head}")
    # Tracked files changed since that commit: say so, the binary is not that commit's.
    execute_process(COMMAND "${GIT_EXECUTABLE}" status --porcelain --untracked-files=no
                    WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE changes ERROR_QUIET)
    if(changes)
      string(APPEND commit "-dirty")
    endif()
  endif()
endif()
set(text "#pragma once\n// Generated at build time by cmake/git_commit.cmake.\nnamespace cdpr::build_info {\ninline constexpr const char* kGitCommit = \"${commit}\";\n}  // namespace cdpr::build_info\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE "${OUT}" "${text}")
endif()
