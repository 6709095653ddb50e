# Each case folder declares its ctest entries in tests.cmake (with nappe_case_test).
include(${CMAKE_SOURCE_DIR}/cmake/NappeCases.cmake)
file(GLOB NAPPE_CASE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
foreach(f ${NAPPE_CASE_TESTS})
  get_filename_component(NAPPE_CASE_DIR ${f} DIRECTORY)
  include(${f})
endforeach()
