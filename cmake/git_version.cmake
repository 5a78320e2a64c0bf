# Run at every build (not at configure time), so that the version a program
# records in its outputs is the source it was built from:
#   cmake -DSOURCE_DIR=... -DOUT=.../grainlog_version.h -DVERSION=x.y.z -P git_version.cmake
# Writes OUT only when the text changes (no needless rebuilds).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY "${SOURCE_DIR}"
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT revision)
  set(revision "unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY "${SOURCE_DIR}"
                  OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes)
    string(APPEND revision "-dirty")
  endif()
endif()
# GRAINLOG_VERSION is what every output records; --version prints the
# number and the revision apart.
string(CONCAT text "// Generated at build time by cmake/git_version.cmake.\n#define GRAINLOG_VERSION \"${VERSION}-${revision}\"\n"
         "#define GRAINLOG_VERSION_NUMBER \"${VERSION}\"\n#define GRAINLOG_REVISION \"${revision}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
