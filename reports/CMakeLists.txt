# The verification report: `cmake --build build --target report` renders
# build/verification-report.pdf (and build/verification-report.json, the manifest of its
# sections and figures) from the studies in build/studies (written by `ctest -L nightly`),
# the case runs in build/runs-ctest and bench/results.json if present. When no study has been
# run yet it first runs the coarse set (reports/coarse/*.toml, about a minute) into
# build/studies-coarse, so that the report is never empty. See reports/report.cmake.
set(NAPPE_REPORT_ARGS
    -DNAPPE=$<TARGET_FILE:nappe> -DPYTHON=${NAPPE_PYTHON} -DSOURCE=${CMAKE_SOURCE_DIR}
    -DBUILD=${CMAKE_BINARY_DIR})
add_custom_target(report
  COMMAND ${CMAKE_COMMAND} ${NAPPE_REPORT_ARGS} -DSTUDIES=${CMAKE_BINARY_DIR}/studies
          -DOUT=${CMAKE_BINARY_DIR}/verification-report.pdf -P ${CMAKE_CURRENT_SOURCE_DIR}/report.cmake
  DEPENDS nappe
  USES_TERMINAL
  COMMENT "Rendering verification-report.pdf")
