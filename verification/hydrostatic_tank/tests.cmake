# Hydrostatic tank at H/dx = 30 to t = 2 s for every wall of the registry (solver/walls/); the
# case's checks gate the hybrid wall only (the rivals' metrics are recorded: a rival that fails
# is a result).
nappe_registered_names(_walls walls WallModel)
foreach(wall ${_walls})
  nappe_case_test(NAME hydrostatic_tank_${wall} CASE ${NAPPE_CASE_DIR} LABELS "fast;physics;walls"
                  ARGS --set wall=${wall})  # the short name of scheme.wall
endforeach()
