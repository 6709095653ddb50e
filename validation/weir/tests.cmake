# Coarse weir (dx = 2 cm, t_end = 0.5 s): the nappe forms, reaches the floor, nothing leaks.
nappe_case_test(NAME weir_coarse CASE ${NAPPE_CASE_DIR} LABELS "fast;physics" ARGS --dx 0.02 --t-end 0.5)
# The paper's resolution, dx = 1 cm to t = 1 s: t_impact, h0, q against Rehbock.
nappe_case_test(NAME weir_paper CASE ${NAPPE_CASE_DIR} LABELS "nightly;physics" TIMEOUT 3600)
# Ten seconds: the reservoir's pressure at its upstream wall against hydrostatic.
nappe_case_test(NAME weir_10s CASE ${NAPPE_CASE_DIR} LABELS "nightly;physics" TIMEOUT 7200 ARGS --dx 0.02 --t-end 10)
