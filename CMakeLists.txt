cmake_minimum_required(VERSION 3.25)
project(landsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# The math functions' results without errno (nothing here reads it after sin, pow, sqrt …): the same bits, but the
# compiler may then treat them as pure — one sincos for the sin θ the kinematics and the rotation matrix both take,
# sqrt as one instruction (issue 14, docs/runtime.md "In one process").
add_compile_options(-fno-math-errno)
# Position-independent code throughout: the static libraries go into the distributed runtime's module too
# (services/orchestrator/runtime_module.hpp).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED COMPONENTS arkode cvodes nvecserial)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(tinyxml2 REQUIRED)  # libs/dds reads the profile's limits before a run (issue 37)
find_package(nlohmann_json 3 REQUIRED)  # summary.json, manifest.json (issue 16)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# Pure model libraries (docs/specification.md): no DDS, no files, no clocks.
add_subdirectory(libs/core)
add_subdirectory(libs/atmosphere)
add_subdirectory(libs/airframe)
add_subdirectory(libs/stability)
add_subdirectory(libs/control)
add_subdirectory(libs/ship)
add_subdirectory(libs/nav)
add_subdirectory(libs/guidance)
add_subdirectory(libs/pilot)
add_subdirectory(libs/optim)
add_subdirectory(libs/campaign)
# Scenario and aircraft files, the in-process runner, results writing.
add_subdirectory(libs/sim)
# The topic types and the one service runtime (the only code that speaks DDS, with services/).
add_subdirectory(idl)
add_subdirectory(libs/dds)

add_subdirectory(services)

enable_testing()
add_subdirectory(tests/unit)
add_subdirectory(tests/integration)
add_subdirectory(tests/interop)
add_subdirectory(tests/bench)
