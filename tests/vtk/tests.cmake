# Output round trip: a short elliptical-drop run read back with VTK's own XML reader, plus
# probes.csv and summary.json (see check_vtk_readback.py). Debian's Python, which has vtk9.
add_test(NAME vtk_readback
         COMMAND ${NAPPE_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_vtk_readback.py
                 --nappe $<TARGET_FILE:nappe> --out ${CMAKE_BINARY_DIR}/runs-ctest/vtk_readback)
set_tests_properties(vtk_readback PROPERTIES LABELS "fast;io" TIMEOUT 300
                     ENVIRONMENT "OMP_WAIT_POLICY=passive")
