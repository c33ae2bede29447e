# `landsim`, in folders by concern: the commands here (commands.cpp adds every one); run/ the distributed run (its
# plan, the lockstep master, checkpoints, the hosts) and the run folder; campaign/ the Monte Carlo campaign; tools/ the
# live tools (echo, topics, replay); reports/ the studies and designs printed. Each file includes the others by name.
set(orchestrator_folders ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/run ${CMAKE_CURRENT_SOURCE_DIR}/campaign
                         ${CMAKE_CURRENT_SOURCE_DIR}/tools ${CMAKE_CURRENT_SOURCE_DIR}/reports)

# The run folder's files (manifest, summary, the summary table): `landsim` and the distributed runtime both write them.
# manifest.json's commit from commit_header.cmake, run at every build; JSON by nlohmann-json (issue 16).
set(commit_header ${CMAKE_BINARY_DIR}/generated/landsim_commit.h)
add_custom_target(landsim_commit
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${commit_header}
                          -P ${CMAKE_CURRENT_SOURCE_DIR}/commit_header.cmake
                  BYPRODUCTS ${commit_header} COMMENT "landsim_commit.h: the source tree's commit" VERBATIM)
add_library(landsim_run_folder STATIC run/run_folder.cpp run/run_registry.cpp)
target_include_directories(landsim_run_folder PUBLIC ${orchestrator_folders})
add_dependencies(landsim_run_folder landsim_commit)
target_include_directories(landsim_run_folder PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(landsim_run_folder PUBLIC landsim_simulation PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(landsim_run_folder PRIVATE LANDSIM_VERSION="${PROJECT_VERSION}")

# A distributed run's plan (run_plan.hpp) and what it is made of — the launches, their placement over hosts, the
# processes — apart from the runtime that executes it, so that its unit test needs no participant
# (tests/unit/services/test_run_plan.cpp).
add_library(landsim_run_plan STATIC run/run_plan.cpp run/launch.cpp run/deployment.cpp run/processes.cpp)
target_include_directories(landsim_run_plan PUBLIC ${orchestrator_folders})
target_link_libraries(landsim_run_plan PUBLIC landsim_service_common landsim_simulation PRIVATE spdlog::spdlog)

# The distributed runtime (runtime_module.hpp): a module `landsim` loads on its first distributed command, so that its
# in-process commands never load Fast DDS (issue 14). -Bsymbolic: the module's calls stay inside it.
add_library(landsim_runtime MODULE run/distributed.cpp run/lockstep_master.cpp run/lockstep_phases.cpp
                                   run/capacity_check.cpp run/checkpoint.cpp run/resume_command.cpp run/service_logs.cpp
                                   optimize_command.cpp security_command.cpp host_command.cpp
                                   tools/echo_command.cpp tools/topic_json.cpp tools/topics_command.cpp
                                   tools/replay_command.cpp runtime_entry.cpp)
target_link_libraries(landsim_runtime PRIVATE landsim_run_plan landsim_run_folder landsim_service_common landsim_sim nlohmann_json::nlohmann_json
                                              landsim_trajopt_client CLI11::CLI11 yaml-cpp)
target_link_options(landsim_runtime PRIVATE -Wl,-Bsymbolic -Wl,--no-undefined)
set_target_properties(landsim_runtime PROPERTIES PREFIX "" OUTPUT_NAME landsim-runtime
                                                 LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# What the commands share: the runtime module's loader (runtime_module.hpp) and Debian's Python with libs/python.
add_library(landsim_cli_support STATIC runtime_module.cpp python_command.cpp)
target_include_directories(landsim_cli_support PUBLIC ${orchestrator_folders})
target_link_libraries(landsim_cli_support PUBLIC landsim_simulation PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(landsim_cli_support PRIVATE LANDSIM_PYTHON_DIR="${CMAKE_SOURCE_DIR}/libs/python")

# The Monte Carlo campaign (docs/campaigns.md), a library of its own: the campaign's folder, its runs (in this process,
# or through the runtime module), their pool, the collection with its statistics and report, the Slurm scripts.
add_library(landsim_campaign_runner STATIC campaign/campaign_command.cpp campaign/campaign_pool.cpp campaign/campaign_run.cpp
                                           campaign/campaign_progress.cpp campaign/campaign_folder.cpp
                                           campaign/campaign_limits.cpp campaign/campaign_collect.cpp
                                           campaign/campaign_summary.cpp campaign/campaign_slurm.cpp)
target_link_libraries(landsim_campaign_runner PUBLIC landsim_cli_support landsim_run_folder landsim_sim landsim_campaign
                                              CLI11::CLI11)
target_compile_definitions(landsim_campaign_runner PRIVATE LANDSIM_VERSION="${PROJECT_VERSION}")

add_executable(landsim main.cpp commands.cpp run_command.cpp offline_commands.cpp runtime_commands.cpp
                       reports/design_report.cpp reports/trim_report.cpp reports/flare_zone_report.cpp
                       reports/takeover_report.cpp)
target_link_libraries(landsim PRIVATE landsim_campaign_runner landsim_cli_support landsim_run_folder landsim_sim CLI11::CLI11 yaml-cpp
                                      spdlog::spdlog ${CMAKE_DL_LIBS})
target_compile_definitions(landsim PRIVATE LANDSIM_VERSION="${PROJECT_VERSION}")
add_dependencies(landsim landsim_runtime landsim_commit)  # building `landsim` builds what it loads; --version
target_include_directories(landsim PRIVATE ${CMAKE_BINARY_DIR}/generated ${orchestrator_folders})

