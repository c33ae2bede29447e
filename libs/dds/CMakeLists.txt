# The one service runtime: the only library that speaks DDS (services/ use it; model libraries never do).
add_library(landsim_dds src/participant.cpp src/service.cpp src/process_watch.cpp src/topology.cpp src/readiness.cpp src/member.cpp src/roster.cpp
            src/security.cpp src/host_profile.cpp src/capacity.cpp)
target_include_directories(landsim_dds PUBLIC include)
target_link_libraries(landsim_dds PUBLIC landsim_idl fastrtps PRIVATE CLI11::CLI11 spdlog::spdlog tinyxml2::tinyxml2)
target_compile_definitions(landsim_dds PRIVATE
  LANDSIM_DEFAULT_DDS_PROFILE="${PROJECT_SOURCE_DIR}/deploy/dds/landsim.xml")
