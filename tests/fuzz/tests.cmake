# Fuzzing the case reader and the scene builder (fuzz_case.cpp).
#  - fuzz.replay (fast): the regression corpus (inputs that once found a bug), the bad-input
#    corpus and the reliability case replayed through the fuzz target, built with the main
#    compiler (and with the sanitizers in an NAPPE_SANITIZE build).
#  - fuzz.case_file (nightly): builds the libFuzzer target with clang in a sub-build and
#    fuzzes for 300 s (skipped, exit 77, without clang).
add_executable(nappe_fuzz_replay ${CMAKE_CURRENT_LIST_DIR}/fuzz_case.cpp ${CMAKE_CURRENT_LIST_DIR}/replay_main.cpp)
target_link_libraries(nappe_fuzz_replay PRIVATE nappe_core)
add_test(NAME fuzz.replay
         COMMAND nappe_fuzz_replay ${CMAKE_CURRENT_LIST_DIR}/regressions ${CMAKE_SOURCE_DIR}/tests/bad_inputs
                 ${CMAKE_SOURCE_DIR}/tests/reliability/small_dam_break.toml)
set_tests_properties(fuzz.replay PROPERTIES LABELS "fast;reliability;fuzz" TIMEOUT 120)
add_test(NAME fuzz.case_file COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/run_fuzz.sh ${CMAKE_BINARY_DIR}/fuzz 300 1)
set_tests_properties(fuzz.case_file PROPERTIES LABELS "nightly;fuzz" TIMEOUT 1200 SKIP_RETURN_CODE 77)
