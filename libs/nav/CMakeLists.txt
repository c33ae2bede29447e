# docs/specification.md §3: ILS deviations and DDM, the Z coordinate — pure (Eigen only).
add_library(landsim_nav src/ils.cpp)
target_include_directories(landsim_nav PUBLIC include)
target_link_libraries(landsim_nav PUBLIC landsim_core)
