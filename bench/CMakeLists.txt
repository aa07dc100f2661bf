# Benchmarks: programs that print tables; run by bench/run_pomdp_bench.sh, never by ctest.
add_executable(pomdp_bench pomdp_bench.cpp)
target_link_libraries(pomdp_bench PRIVATE aspectlab::core)
set_target_properties(pomdp_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
