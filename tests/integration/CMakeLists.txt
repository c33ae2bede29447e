# Multi-process tests over DDS (loopback only): they start the real `landsim` and services from build/bin.
include(GoogleTest)
# landsim_integration_test(NAME SOURCES… [TIMEOUT s]): 300 s a test unless given.
function(landsim_integration_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TIMEOUT" "")
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE landsim_sim nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LANDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             LANDSIM_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  add_dependencies(${name} landsim landsim-atmosphere landsim-plant landsim-autopilot landsim-pilot landsim-recorder
                   landsim-ship landsim-trajopt)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${arg_TIMEOUT} LABELS integration)
endfunction()

landsim_integration_test(test_distributed test_distributed.cpp)
landsim_integration_test(test_faults test_faults.cpp)
# Issue 16: `landsim echo`, a best-effort consumer of a live run (docs/topic-contract.md "Watching a run").
landsim_integration_test(test_echo test_echo.cpp)
target_link_libraries(test_echo PRIVATE landsim_dds)
# Issue 12: nothing lost in the run folder (a full disk, a killed run, another run's folder, summary.json's text).
landsim_integration_test(test_run_folder test_run_folder.cpp)
# docs/runtime.md "Checkpoint and resume": landsim resume, --restart-failed.
landsim_integration_test(test_resume test_resume.cpp)
# Issue 12: bad input refused by `landsim run` before any process starts.
landsim_integration_test(test_bad_input test_bad_input.cpp)
landsim_integration_test(test_interop test_interop.cpp)
# docs/topic-contract.md: a service of the run replaced by one started by hand.
landsim_integration_test(test_swap test_swap.cpp)
target_link_libraries(test_swap PRIVATE landsim_dds)
add_dependencies(test_swap landsim-pilot landsim-cyclone-autopilot)  # the autopilot replaced by tests/interop's
# `landsim run --without SERVICE`: services started elsewhere (issue 11).
landsim_integration_test(test_without test_without.cpp)
target_link_libraries(test_without PRIVATE landsim_dds)
add_dependencies(test_interop landsim-cyclone-consumer landsim-dynamic-consumer)
# Issue 16, docs/recording.md: the recording of every topic, `landsim replay`.
landsim_integration_test(test_recording test_recording.cpp)
target_link_libraries(test_recording PRIVATE landsim_dds)
add_dependencies(test_recording landsim-cyclone-consumer)
target_link_libraries(test_interop PRIVATE landsim_dds)
# docs/trajopt.md: the optimizer service and `landsim optimize`.
landsim_integration_test(test_trajopt test_trajopt.cpp)
target_link_libraries(test_trajopt PRIVATE landsim_trajopt_client landsim_guidance)
add_dependencies(test_trajopt landsim-trajopt)
# Trustworthy runs (issue 12): liveness, the orchestrator's end, intruders on a run's domain.
landsim_integration_test(test_liveness test_liveness.cpp)
target_link_libraries(test_liveness PRIVATE landsim_dds)
# DDS Security (issue 12, docs/security.md): `landsim run --secure` with deploy/make-certificates' folder.
landsim_integration_test(test_secure test_secure.cpp)
target_link_libraries(test_secure PRIVATE landsim_dds)
add_dependencies(test_secure landsim-cyclone-consumer landsim-cyclone-autopilot)
# Monte Carlo campaigns (issue 13, docs/campaigns.md): `landsim campaign` on the local cores.
landsim_integration_test(test_campaign_runs test_campaign_runs.cpp TIMEOUT 900)  # two 40-run campaigns a test
# Issue 13, docs/campaigns.md "On Slurm": a campaign through a one-node Slurm cluster the test starts (slurm-cluster).
landsim_integration_test(test_campaign_slurm test_campaign_slurm.cpp TIMEOUT 900)
# Issue 15: deployments over test hosts (network namespaces, tests/integration/test-network).
landsim_integration_test(test_deployment test_deployment.cpp)
add_dependencies(test_deployment landsim-dds-ping)
add_executable(landsim-topic-probe topic_probe.cpp)  # an external consumer's view of a run over hosts
target_link_libraries(landsim-topic-probe PRIVATE landsim_idl fastrtps)
set_target_properties(landsim-topic-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_dependencies(test_deployment landsim-topic-probe)
# The delay between test hosts (test-network delay): datagrams held on an NFQUEUE of the bridge's namespace.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETFILTER_QUEUE REQUIRED IMPORTED_TARGET libnetfilter_queue)
add_executable(landsim-link-delay link_delay.cpp)
target_link_libraries(landsim-link-delay PRIVATE PkgConfig::NETFILTER_QUEUE)
set_target_properties(landsim-link-delay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_dependencies(test_deployment landsim-link-delay)
# Issue 37: worlds of many vehicles distributed (16, 65: beyond one batch), bit for bit; a world the profile cannot carry.
landsim_integration_test(test_many_vehicles test_many_vehicles.cpp)
