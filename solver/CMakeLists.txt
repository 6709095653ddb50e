# Every .cpp under solver/ except the command line belongs to the core library: a new unit is
# one new file, with no list to edit. An object library, so that every file is linked: a wall
# or a probe registers itself from its own file (registry.hpp) and no other file names it.
file(GLOB_RECURSE NAPPE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER NAPPE_CORE_SOURCES EXCLUDE REGEX "/app/")
add_library(nappe_core OBJECT ${NAPPE_CORE_SOURCES} ${NAPPE_VERSION_CPP})
add_dependencies(nappe_core nappe_version)
target_include_directories(nappe_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nappe_core PUBLIC OpenMP::OpenMP_CXX GSL::gsl Eigen3::Eigen fmt::fmt
                      nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus nappe_warnings)

file(GLOB NAPPE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(nappe ${NAPPE_APP_SOURCES})
target_link_libraries(nappe PRIVATE nappe_core CLI11::CLI11)
target_compile_definitions(nappe PRIVATE NAPPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" NAPPE_PYTHON="${NAPPE_PYTHON}")
