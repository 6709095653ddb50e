# cmake -DSRC=<source tree> -DIN=<version.cpp.in> -DOUT=<version.cpp> -DVERSION=<x.y.z> -P version.cmake
# Writes OUT with the commit SRC is at (git rev-parse --short HEAD, "-dirty" when tracked files
# differ from it, "unknown" outside git). Run at every build (target nappe_version), so that the
# binary names the commit it was built from: the commit is part of every run's inputs hash
# (docs/cases.md). configure_file rewrites OUT only when its text changes: an unchanged tree
# recompiles nothing.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${SRC} RESULT_VARIABLE _rc
                OUTPUT_VARIABLE NAPPE_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT _rc EQUAL 0 OR NOT NAPPE_GIT_COMMIT)
  set(NAPPE_GIT_COMMIT "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD -- WORKING_DIRECTORY ${SRC} RESULT_VARIABLE _dirty ERROR_QUIET)
  if(NOT _dirty EQUAL 0)
    string(APPEND NAPPE_GIT_COMMIT "-dirty")
  endif()
endif()
configure_file(${IN} ${OUT} @ONLY)
