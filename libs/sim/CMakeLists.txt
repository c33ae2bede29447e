# libs/sim in three parts, so that each service links only what it uses:
# the scenario and aircraft files (YAML kept private: src/fields.hpp) …
add_library(landsim_scenario src/quantity.cpp src/fields.cpp src/aircraft_file.cpp src/scenario.cpp src/scenario_overrides.cpp
                              src/campaign_file.cpp src/campaign_draw.cpp src/deployment_file.cpp)
target_include_directories(landsim_scenario PUBLIC include)
find_package(Boost 1.74 REQUIRED)  # the campaign's inverse distribution functions (campaign_draw.cpp)
target_link_libraries(landsim_scenario PUBLIC landsim_airframe landsim_atmosphere landsim_control landsim_pilot landsim_ship
                                       PRIVATE yaml-cpp Boost::headers)
# … the simulation: the control sources, the arbitration, the frame, the runner, recording, touchdown evaluation …
add_library(landsim_simulation src/runner.cpp src/vehicle_result.cpp src/csv_writer.cpp src/background_csv_writer.cpp src/output_file.cpp src/vehicle_step.cpp src/touchdown_evaluation.cpp
                               src/deck_landing.cpp src/control_inputs.cpp src/automatic_controls.cpp
                               src/pilot_controls.cpp src/arbiter.cpp src/vehicle_frame.cpp src/vehicle_recording.cpp
                               src/checkpoint_file.cpp src/plant_checkpoint.cpp src/recorder_checkpoint.cpp
                               src/input_journal.cpp)
find_package(Threads REQUIRED)  # the in-process run's frames written on a thread of their own (background_csv_writer)
target_link_libraries(landsim_simulation PUBLIC landsim_scenario PRIVATE Threads::Threads)
# … and the studies: flare trials, the anthropocentric desired trajectory (the optimizer), the takeover study.
add_library(landsim_studies src/flare_trial.cpp src/desired_trajectory.cpp src/takeover_study.cpp)
target_link_libraries(landsim_studies PUBLIC landsim_simulation landsim_optim)
# … and the tables of a campaign (issue 13): SQLite (Debian libsqlite3-dev) and CSV; the recording of a run's topics
# (issue 16: SQLite in rosbag2's layout).
find_package(SQLite3 REQUIRED)
add_library(landsim_table src/table.cpp src/topic_recording.cpp)
target_link_libraries(landsim_table PUBLIC landsim_simulation PRIVATE SQLite::SQLite3)
# All of it (the tests, the orchestrator).
add_library(landsim_sim INTERFACE)
target_link_libraries(landsim_sim INTERFACE landsim_studies landsim_table)
