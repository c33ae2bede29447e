# docs/specification.md §9 ([A] §3): the compensatory pilot models (glideslope, flare, lateral) and the identification
# of their parameters from a record — pure (Eigen and the standard library).
add_library(landsim_pilot src/pure_delay.cpp src/parameter_ranges.cpp src/compensatory_pilot.cpp
            src/glideslope_pilot.cpp src/flare_pilot.cpp src/lateral_pilot.cpp src/identification.cpp
            src/landing_pilot.cpp src/flare_zone.cpp src/regulator_plan.cpp)
target_include_directories(landsim_pilot PUBLIC include)
# The landing pilot flies with the autoland's pieces (holds, flare thrust laws, turn coordination).
target_link_libraries(landsim_pilot PUBLIC landsim_core landsim_control landsim_nav Eigen3::Eigen)
