# Benchmarks: programs that print tables; run by bench/run_pomdp_bench.sh, never by ctest.
add_executable(pomdp_bench pomdp_bench.cpp)
target_link_libraries(pomdp_bench PRIVATE aspectlab::core)
set_target_properties(pomdp_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE aspectlab::sim aspectlab::core)
target_compile_definitions(sim_bench PRIVATE ASPECTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(sim_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(core_latency core_latency.cpp)
target_link_libraries(core_latency PRIVATE Threads::Threads)
set_target_properties(core_latency PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
