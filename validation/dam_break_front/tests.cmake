# Dam break, surge front (case.toml states the checks).
# fast: a/dx = 20 (800 fluid particles, T up to 9): the loose bounds (Z at T = 3, rms < 20 %,
#       nothing lost or inside a wall).
# nightly: a/dx = 40 (the case's default dx), where the 10 % rms target is evaluated and
#          reported, a known miss (gate = false), and dam_break_front.recorded gates the front's
#          figures against their record (recorded.json: value and run-to-run spread, with the
#          commit it was taken at; tools/recorded_figures.py record ... writes it anew).
nappe_case_test(NAME dam_break_front_fast CASE ${NAPPE_CASE_DIR} LABELS "fast;physics" ARGS --dx 0.0073)
nappe_case_test(NAME dam_break_front CASE ${NAPPE_CASE_DIR} LABELS "nightly;physics")
add_test(NAME dam_break_front.recorded
         COMMAND ${NAPPE_PYTHON} ${CMAKE_SOURCE_DIR}/tools/recorded_figures.py check
                 ${CMAKE_BINARY_DIR}/runs-ctest/dam_break_front ${NAPPE_CASE_DIR})
set_tests_properties(dam_break_front.recorded PROPERTIES LABELS "nightly;physics" DEPENDS dam_break_front TIMEOUT 60)
