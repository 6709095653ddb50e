# cmake -DNAPPE=.. -DPYTHON=.. -DSOURCE=.. -DBUILD=.. -DOUT_DIR=.. -P report_smoke.cmake
# The fast report test: the coarse set run afresh (--force) into OUT_DIR/studies, one study run
# again (every run must be reused), the report rendered, then checked by check_report.py.
set(studies "${OUT_DIR}/studies")
file(REMOVE_RECURSE "${OUT_DIR}/verification-report_figures")
execute_process(COMMAND ${CMAKE_COMMAND} -DNAPPE=${NAPPE} -DPYTHON=${PYTHON} -DSOURCE=${SOURCE} -DBUILD=${BUILD}
                        -DSTUDIES=${studies} -DOUT=${OUT_DIR}/verification-report.pdf -DCOARSE=ALWAYS -DFORCE=ON
                        -P ${SOURCE}/reports/report.cmake
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "report.cmake failed (exit ${rc})")
endif()
# Reuse: the same study again must run nothing.
execute_process(COMMAND "${NAPPE}" study "${SOURCE}/reports/coarse/elliptical_drop.toml"
                        --out "${studies}/elliptical_drop" --pool "${studies}/pool" --quiet
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "second nappe study failed (exit ${rc})")
endif()
# The weir's SPH-against-FV pages come from the FV pipeline test's run (report.cmake picks it),
# which exists where OpenFOAM is installed: then its figures are required too.
set(fv_flag)
if(EXISTS "${BUILD}/runs-ctest/fv_weir_pipeline/summary.json")
  set(fv_flag --fv)
endif()
execute_process(COMMAND "${PYTHON}" "${CMAKE_CURRENT_LIST_DIR}/check_report.py" ${fv_flag}
                        --manifest "${OUT_DIR}/verification-report.json" --pdf "${OUT_DIR}/verification-report.pdf"
                        --reused "${studies}/elliptical_drop/study.json" --studies "${studies}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_report.py found a problem (exit ${rc})")
endif()
