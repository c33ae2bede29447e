add_library(landsim_control src/holds.cpp src/longitudinal_design.cpp src/roll_design.cpp src/aircraft_design.cpp
            src/localizer_turn.cpp src/trajectory_autopilot.cpp
            src/roll_channel.cpp src/capture_path.cpp src/vertical_guidance.cpp
            src/lateral_guidance.cpp src/turn_coordination.cpp src/bank_flight.cpp src/autoland.cpp
            src/ship_line_guidance.cpp)
target_include_directories(landsim_control PUBLIC include)
target_link_libraries(landsim_control PUBLIC landsim_core landsim_stability landsim_airframe landsim_nav landsim_guidance
                      landsim_ship)
