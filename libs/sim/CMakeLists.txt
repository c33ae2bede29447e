add_library(landsim_sim src/quantity.cpp src/fields.cpp src/aircraft_file.cpp src/scenario.cpp src/runner.cpp
                       src/csv_writer.cpp src/vehicle_step.cpp src/touchdown_evaluation.cpp
                       src/flare_trial.cpp src/desired_trajectory.cpp
                       src/takeover_study.cpp src/deck_landing.cpp
                       src/control_inputs.cpp src/automatic_controls.cpp src/pilot_controls.cpp src/arbiter.cpp
                       src/vehicle_frame.cpp)
target_include_directories(landsim_sim PUBLIC include)
target_link_libraries(landsim_sim PUBLIC landsim_airframe landsim_atmosphere landsim_control landsim_pilot landsim_ship landsim_optim yaml-cpp)
