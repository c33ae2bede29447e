# One folder per process (docs/architecture.md "services/"); every executable goes to build/bin, where `landsim` finds
# them.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Each service links the part of libs/sim it uses (the ship and the atmosphere the simulation's for the checkpoint
# formats only).
function(landsim_service name sim_part)
  add_executable(landsim-${name} ${name}/main.cpp)
  target_link_libraries(landsim-${name} PRIVATE landsim_service_common ${sim_part})
endfunction()

add_library(landsim_service_common INTERFACE)
target_link_libraries(landsim_service_common INTERFACE landsim_dds landsim_scenario spdlog::spdlog)
target_include_directories(landsim_service_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)

landsim_service(atmosphere landsim_simulation)
landsim_service(ship landsim_table)  # --replay: the states of a run's recording (landsim_table: SQLite)
landsim_service(plant landsim_simulation)
target_sources(landsim-plant PRIVATE plant/plant_service.cpp)
landsim_service(autopilot landsim_simulation)
target_link_libraries(landsim-autopilot PRIVATE landsim_trajopt_client)  # the desired trajectory from trajopt
landsim_service(pilot landsim_simulation)
target_link_libraries(landsim-pilot PRIVATE landsim_trajopt_client)  # the §11 regulator plan from trajopt (issue 17)
landsim_service(recorder landsim_table)  # the topic recording's SQLite (landsim_table: the simulation and SQLite)
target_sources(landsim-recorder PRIVATE recorder/recorder.cpp)
# The IDL the recording stores beside each type (docs/recording.md), read where the DDS profile is: the source tree.
target_compile_definitions(landsim-recorder PRIVATE LANDSIM_IDL_DIR="${PROJECT_SOURCE_DIR}/idl")
add_subdirectory(trajopt)
add_subdirectory(orchestrator)
