# docs/specification.md §14: minimum-time lateral guidance onto a moving final-approach line [S] — pure (Eigen and std;
# core's constants and its fixed-step integrator for the program simulation).
add_library(landsim_guidance src/approach_line.cpp src/lateral_model.cpp src/bank_program.cpp
            src/turn_straight_turn.cpp src/two_turns.cpp src/min_time_guidance.cpp src/seed_region_table.cpp
            src/program_simulation.cpp)
target_include_directories(landsim_guidance PUBLIC include)
target_link_libraries(landsim_guidance PUBLIC landsim_core)
