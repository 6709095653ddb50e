# The libFuzzer build of fuzz_case.cpp and fuzz_restart.cpp: a project of its own, configured with clang
# (CMAKE_CXX_COMPILER=clang++) by run_fuzz.sh; the main build (g++) never needs clang.
# It compiles the solver's sources except the command line, the time loop (run/), the study
# harness and the finite-volume reference (fv/), with OpenMP (clang's libomp) and
# ASan + UBSan + libFuzzer.
cmake_minimum_required(VERSION 3.25)
project(nappe_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(GSL REQUIRED)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)

set(root ${CMAKE_CURRENT_SOURCE_DIR}/../../solver)
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${root}/*.cpp)
list(FILTER sources EXCLUDE REGEX "/solver/(app|run|harness|fv)/")
add_executable(fuzz_case fuzz_case.cpp ${sources})
# The restart reader and its validation: the two files of run/ it needs.
add_executable(fuzz_restart fuzz_restart.cpp ${sources} ${root}/run/checkpoint.cpp ${root}/run/restart_validation.cpp)
set(flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
foreach(t fuzz_case fuzz_restart)
  target_include_directories(${t} PRIVATE ${root})
  target_link_libraries(${t} PRIVATE OpenMP::OpenMP_CXX GSL::gsl fmt::fmt tomlplusplus::tomlplusplus)
  target_compile_options(${t} PRIVATE ${flags})
  target_link_options(${t} PRIVATE ${flags})
endforeach()
