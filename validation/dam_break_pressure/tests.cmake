# Dam break, wall pressure at Buchner's P1 (case.toml states the checks).
# fast: H/dx = 30 (1800 fluid particles, t* up to 7): the loose bounds (impact between t* = 2
#       and 3, plateau p* between 0.3 and 0.8, nothing lost or inside a wall).
# nightly: H/dx = 60 (the case's default dx): impact t* within [2.35, 2.65] and the plateau
#       within 15 % of the data as well.
nappe_case_test(NAME dam_break_pressure_fast CASE ${NAPPE_CASE_DIR} LABELS "fast;physics" ARGS --dx 0.02)
nappe_case_test(NAME dam_break_pressure CASE ${NAPPE_CASE_DIR} LABELS "nightly;physics")
