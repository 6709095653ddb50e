# Plane Poiseuille flow at H/dx = 10 for every wall of the registry (solver/walls/), a coarse
# check (the measured table over H/dx = 10, 20, 40 is in docs/method.md section 9):
# each wall's check in case.toml asserts what its measurement showed, a miss included.
nappe_registered_names(_walls walls WallModel)
foreach(wall ${_walls})
  nappe_case_test(NAME poiseuille_${wall} CASE ${NAPPE_CASE_DIR} LABELS "fast;physics;walls"
                  ARGS --set wall=${wall})
endforeach()
