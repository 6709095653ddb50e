# The V&V harness (solver/harness, `nappe study`) and the report (reports/).
#
# fast;report  report_smoke: runs the coarse set (reports/coarse/*.toml: elliptical drop
#              R/dx = 5, 10, 20; tank H/dx = 12 to 0.2 s per wall x density; critical CFL per
#              integrator; one coarse run of each dam break and of the weir; two coarse heads of
#              the steady weir), runs one study a second time (every run must be reused), renders
#              the report and checks that every
#              section and figure is there and not empty (check_report.py), with the weir's
#              SPH-against-FV figures from the FV pipeline test's run where OpenFOAM is installed.
# nightly      one test per study file next to a case (verification/*/study*.toml,
#              validation/*/study*.toml) into build/studies, sharing one run pool (runs with the
#              same inputs run once); a study whose case does not exist yet is skipped. The
#              studies never run at the same time (they take both cores). Then nightly.report
#              renders build/verification-report.pdf from them. Costs: see each study file;
#              the nightly set (31 tests) took 35 min on the two cores on 2026-12-22 (two
#              sittings, bench/results.json "nightly"; the longest: the fuzzer 13 min, the
#              convergence and coarse rating studies 8 and 7 min). The long poles (over ~10
#              minutes: the rating at h0/dx = 20, the tank at H/dx = 120, the three FV runs)
#              carry `# ctest-label: weekly` or the weekly label and run in `ctest -L weekly`.
add_test(NAME report_smoke
         COMMAND ${CMAKE_COMMAND} -DNAPPE=$<TARGET_FILE:nappe> -DPYTHON=${NAPPE_PYTHON}
                 -DSOURCE=${CMAKE_SOURCE_DIR} -DBUILD=${CMAKE_BINARY_DIR}
                 -DOUT_DIR=${CMAKE_BINARY_DIR}/report-smoke -P ${CMAKE_CURRENT_LIST_DIR}/report_smoke.cmake)
set_tests_properties(report_smoke PROPERTIES LABELS "fast;report" TIMEOUT 900 DEPENDS fv.weir_pipeline
                     ENVIRONMENT "OMP_WAIT_POLICY=passive")

file(GLOB NAPPE_STUDY_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/*/study*.toml
     ${CMAKE_SOURCE_DIR}/validation/*/study*.toml)
set(_nappe_nightly_studies)
set(_nappe_weekly_studies)
foreach(f ${NAPPE_STUDY_FILES})
  get_filename_component(_dir ${f} DIRECTORY)
  get_filename_component(_case ${_dir} NAME)
  get_filename_component(_stem ${f} NAME_WE)
  # A study over ~10 minutes on the two cores is a long pole: `# ctest-label: weekly` in its file
  # moves it to the weekly set (ctest -L weekly), named weekly.<case>.<study>.
  set(_label nightly)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})  # its label and timeout lines
  file(STRINGS ${f} _label_line REGEX "^# ctest-label: (nightly|weekly)$")
  if(_label_line)
    string(REGEX REPLACE "^# ctest-label: " "" _label "${_label_line}")
  endif()
  set(_name ${_label}.${_case}.${_stem})
  add_test(NAME ${_name}
           COMMAND $<TARGET_FILE:nappe> study ${f} --out ${CMAKE_BINARY_DIR}/studies/${_case}_${_stem}
                   --pool ${CMAKE_BINARY_DIR}/studies/pool --adopt ${CMAKE_BINARY_DIR}/runs-ctest --jobs 2
                   --skip-missing)
  # After the case's own ctest entry (nappe_case_test NAME = case folder), whose run folder in
  # build/runs-ctest is then adopted instead of being run again (--adopt).
  # A study that needs longer than 1.5 h says so in a comment line `# ctest-timeout: SECONDS`.
  set(_timeout 5400)
  file(STRINGS ${f} _timeout_line REGEX "^# ctest-timeout: [0-9]+$")
  if(_timeout_line)
    string(REGEX REPLACE "^# ctest-timeout: " "" _timeout "${_timeout_line}")
  endif()
  set_tests_properties(${_name} PROPERTIES LABELS "${_label};study" TIMEOUT ${_timeout} SKIP_RETURN_CODE 77
                       DEPENDS ${_case} RESOURCE_LOCK nappe_cores ENVIRONMENT "OMP_WAIT_POLICY=passive")
  list(APPEND _nappe_${_label}_studies ${_name})
endforeach()
# Each set ends with the report, nightly.report and weekly.report, rendered from every study
# folder in build/studies (the weekly's from the nightly's and its own).
foreach(_set nightly weekly)
  add_test(NAME ${_set}.report
           COMMAND ${CMAKE_COMMAND} -DNAPPE=$<TARGET_FILE:nappe> -DPYTHON=${NAPPE_PYTHON}
                   -DSOURCE=${CMAKE_SOURCE_DIR} -DBUILD=${CMAKE_BINARY_DIR} -DSTUDIES=${CMAKE_BINARY_DIR}/studies
                   -DOUT=${CMAKE_BINARY_DIR}/verification-report.pdf -P ${CMAKE_SOURCE_DIR}/reports/report.cmake)
  set_tests_properties(${_set}.report PROPERTIES LABELS "${_set}" TIMEOUT 900 DEPENDS "${_nappe_${_set}_studies}"
                       RESOURCE_LOCK nappe_cores ENVIRONMENT "OMP_WAIT_POLICY=passive")
endforeach()

# fast;study  map_fast: the small stability map (map_fast.toml: 2 walls x 2 impact speeds,
#             4 runs, seconds), then check_map.py on its study folder (outcomes, first sightings,
#             cells = the runs' verdicts, the report's grid and table). The full maps are the
#             nightly study_map_*.toml beside the cases.
add_test(NAME map_fast.run
         COMMAND $<TARGET_FILE:nappe> study ${CMAKE_CURRENT_LIST_DIR}/map_fast.toml --out ${CMAKE_BINARY_DIR}/map-fast
                 --jobs 2 --force)
set_tests_properties(map_fast.run PROPERTIES LABELS "fast;study" TIMEOUT 300 FIXTURES_SETUP map_fast
                     ENVIRONMENT "OMP_WAIT_POLICY=passive")
add_test(NAME map_fast.check COMMAND ${NAPPE_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_map.py ${CMAKE_BINARY_DIR}/map-fast)
set_tests_properties(map_fast.check PROPERTIES LABELS "fast;study" TIMEOUT 120 FIXTURES_REQUIRED map_fast
                     ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/reports")

# The commit the binary names is the one it was built from (cmake/version.cmake at every build).
add_test(NAME harness.version_commit
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/version_commit.sh ${CMAKE_COMMAND} ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE:nappe> ${CMAKE_BINARY_DIR}/runs-ctest/version_commit)
set_tests_properties(harness.version_commit PROPERTIES LABELS "fast;harness" TIMEOUT 60 SKIP_RETURN_CODE 77)

# The runs the report's summary reads its two lists from: the targets from the case's own dx and
# t_end, the coarse checks from the fast test's run, not from a study's run nearer the case's dx.
add_test(NAME report.summary_runs COMMAND ${NAPPE_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_summary_runs.py)
set_tests_properties(report.summary_runs PROPERTIES LABELS "fast;report" TIMEOUT 60
                     ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/reports")

# fast;report  report.user_*: `nappe report` on a scene no bundled case has (check_user_report.py
#              writes a little tank of its own: a gauge and [[check]] tables): its run, a study of
#              it over three dx, and the bad inputs (a folder with no runs, a truncated or list
#              summary.json: exit 2; a run of another version, a study with half its runs
#              missing: exit 0, each skipped one named; a string where a number goes, a ragged
#              probes.csv, a broken .vtp: that part not readable, the rest drawn; a `$` in a
#              label; no Python, a Python without matplotlib). Seconds each.
foreach(_what run study bad)
  add_test(NAME report.user_${_what}
           COMMAND ${NAPPE_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_user_report.py $<TARGET_FILE:nappe>
                   ${CMAKE_BINARY_DIR}/report-user ${_what})
  set_tests_properties(report.user_${_what} PROPERTIES LABELS "fast;report" TIMEOUT 120
                       ENVIRONMENT "OMP_WAIT_POLICY=passive")
endforeach()
set_tests_properties(report.user_run PROPERTIES FIXTURES_SETUP user_report_run)
set_tests_properties(report.user_study PROPERTIES FIXTURES_SETUP user_report_study)
set_tests_properties(report.user_bad PROPERTIES FIXTURES_REQUIRED "user_report_run;user_report_study")
