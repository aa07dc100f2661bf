include(GoogleTest)

# The shared POMDP benchmark files (../shared/benchmarks/pomdp): from $ASPECTLAB_SHARED, next to
# this checkout, or next to the local repository it was cloned from (a fresh clone elsewhere).
set(shared_candidates "$ENV{ASPECTLAB_SHARED}" "${PROJECT_SOURCE_DIR}/../shared")
execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" remote get-url origin
                OUTPUT_VARIABLE origin OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE no_origin)
if(NOT no_origin AND IS_DIRECTORY "${origin}")
  list(APPEND shared_candidates "${origin}/../shared")
endif()
set(ASPECTLAB_POMDP_BENCHMARKS "")
foreach(candidate IN LISTS shared_candidates)
  if(candidate AND EXISTS "${candidate}/benchmarks/pomdp/cassandra_tiger.95.POMDP")
    get_filename_component(ASPECTLAB_POMDP_BENCHMARKS "${candidate}/benchmarks/pomdp" REALPATH)
    break()
  endif()
endforeach()
if(ASPECTLAB_POMDP_BENCHMARKS)
  message(STATUS "POMDP benchmark files for the tests: ${ASPECTLAB_POMDP_BENCHMARKS}")
else()
  message(WARNING "no shared POMDP benchmark files found (tried: ${shared_candidates}); "
                  "the tests that solve them will skip. Set ASPECTLAB_SHARED and configure again.")
endif()

# A test program; aspectlab_test also registers its tests with CTest.
function(aspectlab_test_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ASPECTLAB_TEST_LIBS})
  target_compile_definitions(${name} PRIVATE ASPECTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             ASPECTLAB_BINARY="$<TARGET_FILE:aspectlab>"
                                             ASPECTLAB_POMDP_BENCHMARKS="${ASPECTLAB_POMDP_BENCHMARKS}")
endfunction()
function(aspectlab_test name)
  aspectlab_test_program(${name} ${ARGN})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120 ${ASPECTLAB_TEST_PROPERTIES})
endfunction()

set(ASPECTLAB_TEST_LIBS aspectlab::core)
aspectlab_test(core_tests
  core/model/model_json_test.cpp
  core/util/json_reader_test.cpp
  core/util/team_test.cpp
  core/model/atg_test.cpp
  core/model/aspect_learning_test.cpp
  core/control/controller_test.cpp
  core/skills/searchtrack_test.cpp
  core/belief/bayes_filter_test.cpp
  core/belief/particle_filter_test.cpp
  core/plan/information_test.cpp
  core/plan/mi_planner_test.cpp
  core/plan/object_pomdp_test.cpp
  core/world/model_world_test.cpp
  core/task/episode_test.cpp
  core/experiment/sequence_tally_test.cpp
  core/experiment/information_tally_test.cpp
  core/pomdp/belief_update_test.cpp
  core/pomdp/pomdp_format_test.cpp
  core/pomdp/pomdpx_format_test.cpp
  core/pomdp/known_blocks_test.cpp
  core/pomdp/policy_test.cpp
  core/pomdp/hsvi_test.cpp
  core/pomdp/hsvi_threads_test.cpp
  core/pomdp/pomdp_fuzz_test.cpp
  bench/make_rocksample_test.cpp
)
# The threaded solver's tests alone, small enough to build and run under ThreadSanitizer (CTest
# runs them in core_tests).
aspectlab_test_program(solver_threads_tests core/pomdp/hsvi_threads_test.cpp core/util/team_test.cpp)

set(ASPECTLAB_TEST_LIBS aspectlab::db)
aspectlab_test(db_tests db/store_test.cpp)

set(ASPECTLAB_TEST_LIBS aspectlab::sim)
aspectlab_test(sim_tests sim/tag_family_test.cpp sim/physics_world_test.cpp sim/scene_test.cpp sim/perception_test.cpp
  sim/ubot_skills_test.cpp sim/sim_world_test.cpp
  sim/dexter_skills_test.cpp)

set(ASPECTLAB_TEST_LIBS "$<LINK_LIBRARY:WHOLE_ARCHIVE,aspectlab::app>")
aspectlab_test(app_tests app/experiment_registry_test.cpp)

set(ASPECTLAB_TEST_LIBS aspectlab::server Boost::headers Threads::Threads ZLIB::ZLIB)
aspectlab_test(server_tests
  server/test_client.cpp
  server/api_test.cpp
  server/api_fuzz_test.cpp
  server/websocket_test.cpp
  server/send_queue_test.cpp
  server/site_policy_test.cpp
  server/access_gate_test.cpp
  server/static_files_test.cpp
  server/openapi_test.cpp
  server/cli_test.cpp
  server/sharding_test.cpp
  server/sweep_test.cpp
)
# They load every core themselves: alone, so no other test is timed under their load.
set(ASPECTLAB_TEST_LIBS nlohmann_json::nlohmann_json Threads::Threads)
set(ASPECTLAB_TEST_PROPERTIES RUN_SERIAL TRUE)
aspectlab_test(load_tests server/load_test.cpp)
# Bounds in milliseconds (cancel, shutdown, a socket flood): alone, so no other test is the load.
set(ASPECTLAB_TEST_LIBS aspectlab::server Boost::headers Threads::Threads)
aspectlab_test(reliability_tests server/test_client.cpp server/reliability_test.cpp)
unset(ASPECTLAB_TEST_PROPERTIES)

# ./lab itself: run from another folder, it reads and writes there.
add_test(NAME Lab.RunsWhereTheCallerStands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lab/runs_where_the_caller_stands.sh ${PROJECT_SOURCE_DIR}/lab)
