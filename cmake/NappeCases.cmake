# nappe_case_test(NAME <test> CASE <case dir> LABELS <labels> [ARGS <nappe run args>...])
# Runs `nappe run <case> --strict --quiet --out runs-ctest/<test> ARGS`: the test passes when
# the run completes and every check the case file declares holds. The case file is the
# single declaration of inputs and expected figures (MOOSE-style): ctest and the report read
# the same checks.
function(nappe_case_test)
  cmake_parse_arguments(T "" "NAME;CASE;TIMEOUT" "LABELS;ARGS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 1500)
  endif()
  add_test(NAME ${T_NAME}
           COMMAND $<TARGET_FILE:nappe> run ${T_CASE} --strict --quiet --out ${CMAKE_BINARY_DIR}/runs-ctest/${T_NAME} ${T_ARGS})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       ENVIRONMENT "OMP_WAIT_POLICY=passive")
endfunction()

# Includes every <case>/tests.cmake under the calling folder, with NAPPE_CASE_DIR set to it.
macro(nappe_include_case_tests)
  file(GLOB _nappe_case_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
  foreach(_f ${_nappe_case_tests})
    get_filename_component(NAPPE_CASE_DIR ${_f} DIRECTORY)
    include(${_f})
  endforeach()
endmacro()
