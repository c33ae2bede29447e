include(GoogleTest)

# One test executable per library; ctest runs each test case on its own (gtest_discover_tests).
function(landsim_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE landsim_sim GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LANDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

landsim_unit_test(test_core core/test_integrator.cpp core/test_rotation.cpp)
landsim_unit_test(test_atmosphere atmosphere/test_density.cpp atmosphere/test_wind.cpp atmosphere/test_dryden.cpp)
landsim_unit_test(test_airframe airframe/test_trim.cpp airframe/test_modes.cpp airframe/test_jacobian.cpp
                  airframe/test_equations.cpp)
landsim_unit_test(test_sim sim/test_aircraft_file.cpp sim/test_scenario.cpp sim/test_runner.cpp sim/test_autoland.cpp
                  sim/test_touchdown_evaluation.cpp sim/test_flare_zone.cpp
                  sim/test_takeover.cpp sim/test_takeover_flare.cpp sim/test_glideslope_pilot_turbulence.cpp sim/test_ship_approach.cpp sim/test_deck_landing.cpp
                  sim/test_anthropocentric_capture.cpp sim/test_desired_trajectory.cpp sim/test_output_file.cpp
                  sim/test_checkpoint_files.cpp sim/test_input_limits.cpp sim/test_table.cpp
                  sim/test_campaign_file.cpp sim/test_ils_loading.cpp sim/test_deployment_file.cpp)
landsim_unit_test(test_control control/test_holds.cpp control/test_longitudinal_design.cpp control/test_roll_design.cpp
                  control/test_aircraft_design.cpp control/test_localizer_turn.cpp control/test_turn_coordination.cpp
                  control/test_trajectory_autopilot.cpp control/test_roll_channel.cpp
                  control/test_vertical_guidance.cpp control/test_localizer_capture.cpp
                  control/test_ship_line_guidance.cpp)
landsim_unit_test(test_ship ship/test_seaway.cpp)
landsim_unit_test(test_stability stability/test_hurwitz.cpp stability/test_ise.cpp stability/test_step_response.cpp)
# libs/dds: the service topology and readiness (no DDS traffic); serve() on a domain of its own (loopback).
landsim_unit_test(test_topology dds/test_topology.cpp)
landsim_unit_test(test_roster dds/test_roster.cpp)
target_link_libraries(test_roster PRIVATE landsim_dds)
landsim_unit_test(test_serve dds/test_serve.cpp)
target_link_libraries(test_serve PRIVATE landsim_dds)
target_link_libraries(test_topology PRIVATE landsim_service_common)
# Issue 37: what a run's DDS profile can carry (keyed topics, resource limits), read from the XML before anything starts.
landsim_unit_test(test_capacity dds/test_capacity.cpp)
target_link_libraries(test_capacity PRIVATE landsim_dds)
landsim_unit_test(test_nav nav/test_ils.cpp)
target_link_libraries(test_nav PRIVATE landsim_nav)
# A library tested alone (no landsim_sim), so that its test builds small; extra programs beside it write the CSV
# behind docs/ figures and tables.
function(landsim_library_test name library)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
function(landsim_library_tool name library)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${library})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

# docs/specification.md §14: the guidance library. guidance_figures writes the CSV behind docs/img/guidance_*.png.
landsim_library_test(test_guidance landsim_guidance guidance/test_table2.cpp guidance/test_landing_on_the_line.cpp
                     guidance/test_brute_force.cpp guidance/test_approach_line.cpp)
landsim_library_tool(guidance_figures landsim_guidance guidance/write_guidance_figures.cpp)
# docs/specification.md §9: the pilot models. pilot_identification_report prints the tables of docs/pilot.md.
landsim_library_test(test_pilot landsim_pilot pilot/test_pure_delay.cpp pilot/test_compensatory_pilot.cpp
                     pilot/test_task_pilots.cpp pilot/test_identification.cpp pilot/synthetic_record.cpp
                     pilot/test_regulator_plan.cpp)
landsim_library_tool(pilot_identification_report landsim_pilot pilot/pilot_identification_report.cpp
                     pilot/synthetic_record.cpp)
# docs/campaigns.md "Statistics after AC 120-28D": the exceedance estimates on samples of a known normal.
landsim_library_test(test_campaign landsim_campaign campaign/test_exceedance.cpp)
landsim_unit_test(test_optim optim/test_rosenbrock.cpp optim/test_capture_gradient.cpp optim/test_capture_h1.cpp
                  optim/test_inverse.cpp optim/test_identifiability.cpp)
target_link_libraries(test_optim PRIVATE landsim_optim)
# services/trajopt/request_checks.hpp: trajopt's requests refused naming the parameter (issue 12).
landsim_library_test(test_trajopt_checks landsim_trajopt_checks services/test_request_checks.cpp)
# services/common/messages.hpp: the topic samples to the libraries' types and back.
add_executable(test_messages services/test_messages.cpp)
target_link_libraries(test_messages PRIVATE landsim_service_common GTest::gtest_main)
gtest_discover_tests(test_messages DISCOVERY_TIMEOUT 60)
# services/common/summary_message.hpp: a vehicle's result to the Summary topic and back.
add_executable(test_summary_message services/test_summary_message.cpp)
target_link_libraries(test_summary_message PRIVATE landsim_service_common landsim_simulation GTest::gtest_main)
gtest_discover_tests(test_summary_message DISCOVERY_TIMEOUT 60)
# libs/python/landsim/campaign_report.py (docs/campaigns.md "Tables and report"): a synthetic campaign.db of the
# design's schema gives report.html and its PNGs, a renamed column labelled by the schema; a bad folder is refused.
# Debian's Python, with python3-matplotlib and pandas (deploy/install-deps).
add_test(NAME CampaignReport COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/test_campaign_report.py)
set_tests_properties(CampaignReport PROPERTIES TIMEOUT 300)
# libs/python/landsim (issue 16, docs/python.md) with pytest (Debian python3-pytest) on run folders it makes with the
# build's landsim: in process and distributed.
add_test(NAME Python.Package COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(Python.Package PROPERTIES TIMEOUT 600 ENVIRONMENT
                     "LANDSIM=$<TARGET_FILE:landsim>;PYTHONPATH=${PROJECT_SOURCE_DIR}/libs/python;PYTHONDONTWRITEBYTECODE=1")
# services/orchestrator/run/run_folder.hpp: summary.json and manifest.json by nlohmann-json (issue 16).
add_executable(test_run_folder_json services/test_run_folder_json.cpp)
target_include_directories(test_run_folder_json PRIVATE ${PROJECT_SOURCE_DIR}/services/orchestrator/run)
target_link_libraries(test_run_folder_json PRIVATE landsim_run_folder nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_run_folder_json PRIVATE LANDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_run_folder_json DISCOVERY_TIMEOUT 60)
# services/orchestrator/run/run_plan.hpp: a distributed run's plan as data, without a participant or a process.
add_executable(test_run_plan services/test_run_plan.cpp)
target_link_libraries(test_run_plan PRIVATE landsim_run_plan GTest::gtest_main)
target_compile_definitions(test_run_plan PRIVATE LANDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_run_plan DISCOVERY_TIMEOUT 60)
# services/orchestrator/campaign/campaign_slurm.hpp: the sbatch scripts of `landsim campaign --slurm`, submitted to a fake sbatch.
add_executable(test_campaign_slurm_scripts services/test_campaign_slurm.cpp)
target_link_libraries(test_campaign_slurm_scripts PRIVATE landsim_campaign_runner GTest::gtest_main)
gtest_discover_tests(test_campaign_slurm_scripts DISCOVERY_TIMEOUT 60)
