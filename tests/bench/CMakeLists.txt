# Benchmarks (not timed tests): `make bench`, Release. Figures go in the issue notes.
add_executable(bench_plant bench_plant.cpp)
target_link_libraries(bench_plant PRIVATE landsim_sim benchmark::benchmark)
target_compile_definitions(bench_plant PRIVATE LANDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(landsim-dds-ping dds_ping.cpp)
target_link_libraries(landsim-dds-ping PRIVATE landsim_dds)
set_target_properties(landsim-dds-ping PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# docs/specification.md §14: minimum-time guidance queries per second.
add_executable(bench_guidance bench_guidance.cpp)
target_link_libraries(bench_guidance PRIVATE landsim_guidance benchmark::benchmark)
# docs/specification.md §11: the glideslope capture from H1 (docs/optimization.md).
add_executable(bench_optim bench_optim.cpp)
target_link_libraries(bench_optim PRIVATE landsim_optim landsim_sim benchmark::benchmark)
target_compile_definitions(bench_optim PRIVATE LANDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_optim PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
# docs/trajopt.md: ship_guidance round trip to landsim-trajopt over DDS against the in-process query.
add_executable(bench_trajopt bench_trajopt.cpp)
target_link_libraries(bench_trajopt PRIVATE landsim_trajopt_client landsim_guidance)
target_compile_definitions(bench_trajopt PRIVATE LANDSIM_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(bench_trajopt landsim-trajopt)

# Every command of `make bench` run short (tests/bench/smoke.sh): none of them can rot; no timing asserted.
add_test(NAME Bench.EveryBenchmarkCommandRuns COMMAND ${PROJECT_SOURCE_DIR}/tests/bench/smoke.sh ${CMAKE_BINARY_DIR})
set_tests_properties(Bench.EveryBenchmarkCommandRuns PROPERTIES TIMEOUT 900)
