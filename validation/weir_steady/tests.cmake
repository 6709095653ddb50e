# The coarse steady weir (dx = 2 cm, h0/dx = 5; ~10 s of CPU to t_end = 8 s): the nappe forms,
# the mass balance closes to round-off, q within 10 % of Rehbock (a coarse check; not steady at
# h0/dx = 5, see case.toml).
nappe_case_test(NAME weir_steady_coarse CASE ${NAPPE_CASE_DIR} LABELS "fast;physics" ARGS --dx 0.02)
# Its study files (study_rating_coarse.toml, study_convergence.toml, study_crest_shape.toml,
# study_wall_layout.toml; study_rating.toml weekly) are nightly tests by tests/harness/tests.cmake,
# each with the timeout its `# ctest-timeout:` line gives.
