# Each case folder declares its ctest entries in tests.cmake (with nappe_case_test).
include(${CMAKE_SOURCE_DIR}/cmake/NappeCases.cmake)
nappe_include_case_tests()
