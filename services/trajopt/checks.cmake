# The requests' checks, pure (no DDS): the service's, the unit tests' and the fuzz target's (tests/fuzz/CMakeLists.txt
# includes this file too).
add_library(landsim_trajopt_checks ${CMAKE_CURRENT_LIST_DIR}/named_parameters.cpp ${CMAKE_CURRENT_LIST_DIR}/request_checks.cpp)
target_include_directories(landsim_trajopt_checks PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(landsim_trajopt_checks PUBLIC landsim_guidance landsim_optim)
