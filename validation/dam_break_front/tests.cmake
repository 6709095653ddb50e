# Dam break, surge front (case.toml states the checks).
# fast: a/dx = 20 (800 fluid particles, T up to 9): the loose bounds (Z at T = 3, rms < 20 %,
#       nothing lost or inside a wall).
# nightly: a/dx = 40 (the case's default dx), where the 10 % rms gate applies as well.
nappe_case_test(NAME dam_break_front_fast CASE ${NAPPE_CASE_DIR} LABELS "fast;physics" ARGS --dx 0.0073)
nappe_case_test(NAME dam_break_front CASE ${NAPPE_CASE_DIR} LABELS "nightly;physics")
