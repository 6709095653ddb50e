# Unit tests: every tests/unit/*.cpp goes into one GoogleTest binary; each TEST is a ctest
# entry labelled `fast` and `unit`.
file(GLOB NAPPE_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
if(NAPPE_UNIT_SOURCES)
  add_executable(nappe_unit_tests ${NAPPE_UNIT_SOURCES})
  target_link_libraries(nappe_unit_tests PRIVATE nappe_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(nappe_unit_tests PRIVATE NAPPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  include(GoogleTest)
  gtest_discover_tests(nappe_unit_tests PROPERTIES LABELS "fast;unit" DISCOVERY_TIMEOUT 60)
endif()

# Other test groups register themselves in tests/<group>/tests.cmake.
file(GLOB NAPPE_TEST_GROUPS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
foreach(group ${NAPPE_TEST_GROUPS})
  include(${group})
endforeach()
