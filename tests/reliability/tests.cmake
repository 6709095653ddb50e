# Reliability tests (bash scripts beside this file), each given the nappe binary and a
# scratch folder: blow-up diagnosis, checkpoint/restart bit for bit, real signals,
# determinism across runs and thread counts, open boundaries, neighbour lists checked against
# fresh builds, and the third wave's classes (issue 28): run folders and their lock, the Slurm
# scripts, the restart's states beyond the particles, the run's environment.
foreach(_nrel_test blow_up restart sigterm determinism hostile_files forged_restart fluid_loss open_boundaries lists
                  adopt run_folders slurm_scripts forged_states run_environment)
  add_test(NAME reliability.${_nrel_test}
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/${_nrel_test}.sh $<TARGET_FILE:nappe>
                   ${CMAKE_BINARY_DIR}/runs-ctest/reliability/${_nrel_test})
  set_tests_properties(reliability.${_nrel_test} PROPERTIES LABELS "fast;reliability" TIMEOUT 300
                       SKIP_RETURN_CODE 77 ENVIRONMENT "OMP_WAIT_POLICY=passive")
endforeach()
