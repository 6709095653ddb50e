# Elliptical drop: semi-major axis within 1 % of the exact ODE at R/dx = 40 (fast);
# the convergence study at R/dx = 20, 40, 80 is in the nightly set.
nappe_case_test(NAME elliptical_drop CASE ${NAPPE_CASE_DIR} LABELS "fast;physics")
