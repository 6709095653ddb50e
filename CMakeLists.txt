cmake_minimum_required(VERSION 3.25)
project(nappe VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(NAPPE_NATIVE "optimise for this machine's CPU (-march=native)" ON)
option(NAPPE_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NAPPE_WERROR "the CI build (tools/test.sh): -Wshadow, and every warning an error" OFF)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(GSL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

# Reports run with Debian's Python (the python3 on PATH may not see Debian's packages).
set(NAPPE_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python 3 with matplotlib, numpy, reportlab and vtk")

# The version and commit the binary names (nappe --version, summary.json, every run's inputs
# hash): written at configure and again at every build (cmake/version.cmake), so that a commit
# made after cmake configured is not hidden behind the old one.
set(NAPPE_VERSION_CPP ${CMAKE_BINARY_DIR}/generated/version.cpp)
set(_nappe_version_args -DSRC=${CMAKE_SOURCE_DIR} -DIN=${CMAKE_SOURCE_DIR}/solver/version.cpp.in
                        -DOUT=${NAPPE_VERSION_CPP} -DVERSION=${PROJECT_VERSION})
execute_process(COMMAND ${CMAKE_COMMAND} ${_nappe_version_args} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake)
add_custom_target(nappe_version COMMAND ${CMAKE_COMMAND} ${_nappe_version_args} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
                  BYPRODUCTS ${NAPPE_VERSION_CPP} VERBATIM)
file(REMOVE ${CMAKE_BINARY_DIR}/generated/version.hpp)  # the header of earlier builds (now solver/version.hpp)

add_library(nappe_warnings INTERFACE)
target_compile_options(nappe_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(NAPPE_WERROR)
  target_compile_options(nappe_warnings INTERFACE -Wshadow -Werror)
endif()
# GCC 12 at -O3 warns -Wrestrict inside libstdc++'s std::string when operator+(const char*,
# std::string&&) is inlined (tests/fv/test_fv.cpp: "(" + std::to_string(x)): a false positive,
# a GCC 12 regression (bugzilla 105651) fixed in GCC 13. Off for GCC 12 only, so that the
# -Werror build does not stop on it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(nappe_warnings INTERFACE -Wno-restrict)
endif()
if(NAPPE_NATIVE AND NOT NAPPE_SANITIZE)
  target_compile_options(nappe_warnings INTERFACE -march=native)
endif()
if(NAPPE_SANITIZE)
  target_compile_options(nappe_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -O1 -g)
  target_link_options(nappe_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(solver)
enable_testing()
add_subdirectory(tests)
add_subdirectory(verification)
add_subdirectory(validation)
add_subdirectory(reports)
add_subdirectory(bench)
