# Hydrostatic tank at H/dx = 30 to t = 2 s for all four walls; the case's checks gate the
# hybrid wall only (the rivals' metrics are recorded: a rival that fails is a result).
foreach(wall hybrid dummy lennard_jones dynamic)
  nappe_case_test(NAME hydrostatic_tank_${wall} CASE ${NAPPE_CASE_DIR} LABELS "fast;physics;walls"
                  ARGS --set wall=${wall})  # the short name of scheme.wall
endforeach()
