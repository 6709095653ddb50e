# The finite-volume side (solver/fv, `nappe fv`): unit tests without OpenFOAM, the message
# and exit code when OpenFOAM is missing, a tiny interFoam run of the weir (skipped, not
# failed, where OpenFOAM is not installed: tools/setup.sh installs it), and the nightly runs
# at the paper's resolution.
file(GLOB NAPPE_FV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
add_executable(nappe_fv_tests ${NAPPE_FV_TEST_SOURCES})
target_link_libraries(nappe_fv_tests PRIVATE nappe_core GTest::gtest GTest::gtest_main)
target_compile_definitions(nappe_fv_tests PRIVATE NAPPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME fv.unit COMMAND nappe_fv_tests)
set_tests_properties(fv.unit PROPERTIES LABELS "fast;fv" TIMEOUT 120)

add_test(NAME fv.missing_openfoam COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/missing_openfoam.sh $<TARGET_FILE:nappe>)
set_tests_properties(fv.missing_openfoam PROPERTIES LABELS "fast;fv" TIMEOUT 60)

add_test(NAME fv.weir_pipeline
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/weir_pipeline.sh $<TARGET_FILE:nappe>
                 ${CMAKE_BINARY_DIR}/runs-ctest/fv_weir_pipeline ${NAPPE_PYTHON})
set_tests_properties(fv.weir_pipeline PROPERTIES LABELS "fast;fv" TIMEOUT 300 SKIP_RETURN_CODE 77
                     FIXTURES_SETUP fv_weir_run)

# Weekly (long poles, 18-25 minutes each on the two cores; bench/results.json "nightly" of
# 2026-12-19): the paper's 1 cm cells to t = 1 s, and 2 cm cells to 10 s for the reservoir
# pressure. Both skip without OpenFOAM.
add_test(NAME fv.weir_paper
         COMMAND $<TARGET_FILE:nappe> fv weir --dx 0.01 --t-end 1 --quiet --skip-missing --force
                 --out ${CMAKE_BINARY_DIR}/runs-ctest/fv_weir_paper)
set_tests_properties(fv.weir_paper PROPERTIES LABELS "weekly;fv" TIMEOUT 5400 SKIP_RETURN_CODE 77)
add_test(NAME fv.weir_10s
         COMMAND $<TARGET_FILE:nappe> fv weir --dx 0.02 --t-end 10 --quiet --skip-missing --force
                 --out ${CMAKE_BINARY_DIR}/runs-ctest/fv_weir_10s)
set_tests_properties(fv.weir_10s PROPERTIES LABELS "weekly;fv" TIMEOUT 5400 SKIP_RETURN_CODE 77)

# The report's comparison module on the pipeline test's FV run and a 0.05 s SPH run.
add_test(NAME fv.compare
         COMMAND ${NAPPE_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_compare.py $<TARGET_FILE:nappe>
                 ${CMAKE_BINARY_DIR}/runs-ctest/fv_weir_pipeline ${CMAKE_BINARY_DIR}/runs-ctest/fv_compare)
set_tests_properties(fv.compare PROPERTIES LABELS "fast;fv" TIMEOUT 120 SKIP_RETURN_CODE 77
                     FIXTURES_REQUIRED fv_weir_run ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/reports")

# The steady weir's FV side: the coarse pipeline (2 cm, ~20 s) in the fast suite, and the rating
# study's middle head (h0/w = 0.5, dx = 7.5 mm, h0/dx = 20; about 20-30 CPU-minutes) weekly.
add_test(NAME fv.weir_steady_pipeline
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/weir_steady_pipeline.sh $<TARGET_FILE:nappe>
                 ${CMAKE_BINARY_DIR}/runs-ctest/fv_weir_steady_pipeline ${NAPPE_PYTHON})
set_tests_properties(fv.weir_steady_pipeline PROPERTIES LABELS "fast;fv" TIMEOUT 300 SKIP_RETURN_CODE 77)
add_test(NAME fv.weir_steady_head
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/weir_steady_head.sh $<TARGET_FILE:nappe>
                 ${CMAKE_BINARY_DIR}/runs-ctest/fv_weir_steady_head ${NAPPE_PYTHON}
                 ${CMAKE_SOURCE_DIR}/validation/weir_steady/study_rating.toml "h0/w = 0.5")
set_tests_properties(fv.weir_steady_head PROPERTIES LABELS "weekly;fv" TIMEOUT 5400 SKIP_RETURN_CODE 77)
