# Unit tests: every tests/unit/*.cpp goes into one GoogleTest binary; each TEST is a ctest
# entry labelled `fast` and `unit`.
file(GLOB NAPPE_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
if(NAPPE_UNIT_SOURCES)
  add_executable(nappe_unit_tests ${NAPPE_UNIT_SOURCES})
  target_link_libraries(nappe_unit_tests PRIVATE nappe_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(nappe_unit_tests PRIVATE NAPPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  include(GoogleTest)
  # gtest_discover_tests(PROPERTIES LABELS "a;b") loses the list in CMake 3.25: label the
  # discovered tests from a script that ctest includes instead.
  gtest_discover_tests(nappe_unit_tests TEST_LIST NAPPE_UNIT_TESTS DISCOVERY_TIMEOUT 60)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/unit_labels.cmake
       "foreach(t IN LISTS NAPPE_UNIT_TESTS)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"fast;unit\" ENVIRONMENT \"OMP_WAIT_POLICY=passive\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/unit_labels.cmake)
endif()

# Other test groups register themselves in tests/<group>/tests.cmake.
file(GLOB NAPPE_TEST_GROUPS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
foreach(group ${NAPPE_TEST_GROUPS})
  include(${group})
endforeach()
