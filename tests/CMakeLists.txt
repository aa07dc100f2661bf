include(GoogleTest)

function(aspectlab_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ASPECTLAB_TEST_LIBS})
  target_compile_definitions(${name} PRIVATE ASPECTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             ASPECTLAB_BINARY="$<TARGET_FILE:aspectlab>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
endfunction()

set(ASPECTLAB_TEST_LIBS aspectlab::core)
aspectlab_test(core_tests
  core/model/model_json_test.cpp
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
  core/pomdp/pomdp_format_test.cpp
  core/pomdp/hsvi_test.cpp
  core/pomdp/pomdp_fuzz_test.cpp
)

set(ASPECTLAB_TEST_LIBS aspectlab::db)
aspectlab_test(db_tests db/store_test.cpp)

set(ASPECTLAB_TEST_LIBS aspectlab::sim)
aspectlab_test(sim_tests sim/tag_family_test.cpp sim/physics_world_test.cpp sim/scene_test.cpp sim/perception_test.cpp
  sim/ubot_skills_test.cpp sim/sim_world_test.cpp
  sim/dexter_skills_test.cpp)

set(ASPECTLAB_TEST_LIBS aspectlab::server Boost::headers Threads::Threads)
aspectlab_test(server_tests
  server/test_client.cpp
  server/api_test.cpp
  server/websocket_test.cpp
  server/send_queue_test.cpp
  server/openapi_test.cpp
  server/cli_test.cpp
)
