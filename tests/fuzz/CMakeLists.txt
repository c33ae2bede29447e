# libFuzzer targets (docs/scenario-file.md "Fuzzing"): the scenario loader, the aircraft loader, trajopt's request
# checks. A CMake project of its own, because libFuzzer needs clang and the main build uses g++ — `make fuzz-build`:
#   CC=clang CXX=clang++ cmake -S tests/fuzz -B build-fuzz && cmake --build build-fuzz -j2
# It compiles only the libraries those three need (no DDS), instrumented for coverage, ASan and UBSan; its tests
# (`ctest --test-dir build-fuzz`, part of `make test`) run each fuzzer 30 s from its seeds; `make fuzz` longer.
cmake_minimum_required(VERSION 3.25)
project(landsim_fuzz LANGUAGES C CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang for libFuzzer: configure with CC=clang CXX=clang++")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(LANDSIM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
cmake_path(NORMAL_PATH LANDSIM_ROOT)

set(SANITIZERS address,undefined)
add_compile_options(-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,${SANITIZERS}
                    -fno-sanitize-recover=undefined)
add_link_options(-fsanitize=${SANITIZERS})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED COMPONENTS arkode cvodes nvecserial)
find_package(yaml-cpp REQUIRED)

# The libraries, built only as the fuzzers need them.
foreach(lib core atmosphere airframe stability control ship nav guidance pilot optim sim)
  add_subdirectory(${LANDSIM_ROOT}/libs/${lib} libs/${lib} EXCLUDE_FROM_ALL)
endforeach()
include(${LANDSIM_ROOT}/services/trajopt/checks.cmake)

enable_testing()
# A fuzzer and its smoke test (run.sh: 30 s, or FUZZ_SECONDS from the environment as `make fuzz` sets it); new inputs
# go to the build's corpus, the seeds (ARGN) are only read.
function(landsim_fuzzer name library)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${library})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE LANDSIM_SOURCE_DIR="${LANDSIM_ROOT}")
  add_test(NAME fuzz_smoke_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:fuzz_${name}> 30 ${CMAKE_BINARY_DIR}/corpus/${name}
                   ${CMAKE_BINARY_DIR}/artifacts ${ARGN})
endfunction()

landsim_fuzzer(scenario landsim_scenario ${LANDSIM_ROOT}/deploy/scenarios)
landsim_fuzzer(aircraft landsim_scenario ${LANDSIM_ROOT}/deploy/aircraft)
landsim_fuzzer(trajopt_request landsim_trajopt_checks ${CMAKE_CURRENT_SOURCE_DIR}/corpus/trajopt_request)
