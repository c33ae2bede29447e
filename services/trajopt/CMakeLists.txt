# landsim-trajopt (docs/trajopt.md) and its requester, which `landsim optimize`, the tests and the benchmark use.
find_package(Threads REQUIRED)
# The client links no model library beyond libs/control's and libs/pilot's types (a run's services ask it for the
# desired trajectory and the pilot's regulator plan).
add_library(landsim_trajopt_client client.cpp reply.cpp desired_trajectory_reply.cpp desired_trajectory_client.cpp)
target_include_directories(landsim_trajopt_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(landsim_trajopt_client PUBLIC landsim_dds landsim_control landsim_pilot)

include(checks.cmake)

add_executable(landsim-trajopt main.cpp ship_guidance.cpp glideslope_capture.cpp identify_criterion.cpp
                               desired_trajectory.cpp pilot_regulator.cpp)
target_link_libraries(landsim-trajopt PRIVATE landsim_service_common landsim_trajopt_client landsim_trajopt_checks
                                              landsim_sim CLI11::CLI11 Threads::Threads)
target_compile_definitions(landsim-trajopt PRIVATE
  LANDSIM_DEFAULT_AIRCRAFT="${PROJECT_SOURCE_DIR}/deploy/aircraft/b747-100.yaml")
