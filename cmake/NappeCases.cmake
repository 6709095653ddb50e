# nappe_case_test(NAME <test> CASE <case dir> LABELS <labels> [ARGS <nappe run args>...])
# Runs `nappe run <case> --strict --quiet --force --out runs-ctest/<test> ARGS` (--force: the
# previous ctest run in that folder is moved into its .previous/): the test passes when
# the run completes and every check the case file declares holds. The case file is the
# single declaration of inputs and expected figures (MOOSE-style): ctest and the report read
# the same checks.
function(nappe_case_test)
  cmake_parse_arguments(T "" "NAME;CASE;TIMEOUT" "LABELS;ARGS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 1500)
  endif()
  add_test(NAME ${T_NAME}
           COMMAND $<TARGET_FILE:nappe> run ${T_CASE} --strict --quiet --force --out ${CMAKE_BINARY_DIR}/runs-ctest/${T_NAME} ${T_ARGS})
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

# nappe_registered_names(<var> <folder> <entry type>): the names of a registry's members
# (registry.hpp) as their files under solver/<folder> declare them (`const <type> kX{.name =
# "..."`), sorted: a test list that follows the registry, read from the sources (the binary is
# not built at configure time). A change of one of those files configures again.
function(nappe_registered_names var folder type)
  file(GLOB _files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/${folder}/*.cpp)
  set(_names)
  foreach(_f ${_files})
    file(READ ${_f} _text)
    string(REGEX MATCHALL "const ${type} [A-Za-z0-9_]+[ \n]*[{][ \n]*(\\.name = )?\"[a-z0-9_]+\"" _decls "${_text}")
    if(NOT _decls AND _text MATCHES "Registrar<${type}>")
      message(FATAL_ERROR "${_f} registers a ${type} whose name nappe_registered_names cannot read")
    endif()
    foreach(_d ${_decls})
      string(REGEX REPLACE ".*\"([a-z0-9_]+)\"$" "\\1" _name "${_d}")
      list(APPEND _names ${_name})
    endforeach()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_f})
  endforeach()
  if(NOT _names)
    message(FATAL_ERROR "no ${type} found under solver/${folder}")
  endif()
  list(SORT _names)
  set(${var} ${_names} PARENT_SCOPE)
endfunction()
