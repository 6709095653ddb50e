# The bitwise gate (gate.sh beside this file): this build's nappe against the nappe of the
# commit in reference_commit, built once into build/bitwise/ like this build, over the runs of
# tools/compare_bitwise.sh (every bundled case at its fast spacing, the special variants, a
# short tank run for every registry member none of them uses); fails when any run differs.
# Label `bitwise` only (neither fast nor nightly): run by hand before and after a change that
# should not change results, `ctest --test-dir build -L bitwise --output-on-failure`. First
# call: building the reference (~5.5 CPU-minutes: about 3 min on two idle cores, 9 min beside
# another build), then ~2.5 min of runs per binary; later calls run the new binary only
# (~2.5 min). The timeout leaves room for a loaded machine (the first call took 18.5 min at a
# load of 5-8).
if(CMAKE_BUILD_TYPE)
  set(_nbit_type ${CMAKE_BUILD_TYPE})
else()
  set(_nbit_type Release)
endif()
add_test(NAME bitwise.gate
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/gate.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:nappe>
                 ${CMAKE_BINARY_DIR}/bitwise ${CMAKE_COMMAND} -G ${CMAKE_GENERATOR} -DCMAKE_BUILD_TYPE=${_nbit_type}
                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 -DNAPPE_NATIVE=${NAPPE_NATIVE} -DNAPPE_SANITIZE=${NAPPE_SANITIZE} -DNAPPE_WERROR=OFF)
set_tests_properties(bitwise.gate PROPERTIES LABELS "bitwise" TIMEOUT 1800 RESOURCE_LOCK nappe_cores
                     ENVIRONMENT "OMP_WAIT_POLICY=passive")
