# aspectlab::core — the engine: pure C++ on Eigen; no I/O but model files.
add_library(aspectlab_core
  model/model_json.cpp
  model/atg.cpp
  model/aspect_learning.cpp
  plan/atg_planner.cpp
  control/pseudo_inverse.cpp
  control/potential.cpp
  control/controller.cpp
  control/controller_state.cpp
  util/json_reader.cpp
  util/team.cpp
  skills/q_learning.cpp
  skills/search_distribution.cpp
  skills/searchtrack.cpp
  skills/hierarchical_program.cpp
  belief/bayes_filter.cpp
  belief/particle_filter.cpp
  plan/information.cpp
  plan/mi_planner.cpp
  plan/planner_registry.cpp
  plan/policy_solve.cpp
  plan/object_pomdp.cpp
  plan/pomdp_planner.cpp
  world/model_world.cpp
  task/episode.cpp
  task/step_json.cpp
  experiment/recognition_experiment.cpp
  experiment/sequence_tally.cpp
  experiment/information_tally.cpp
  pomdp/pomdp.cpp
  pomdp/pomdp_format.cpp
  pomdp/pomdpx_format.cpp
  pomdp/known_blocks.cpp
  pomdp/belief_update.cpp
  pomdp/policy.cpp
  pomdp/bounds.cpp
  pomdp/hsvi.cpp
  pomdp/evaluate.cpp
)
add_library(aspectlab::core ALIAS aspectlab_core)
target_include_directories(aspectlab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aspectlab_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
# POMDPX model files are XML (pomdp/pomdpx_format): libxml2 reports the line of every element.
target_link_libraries(aspectlab_core PRIVATE LibXml2::LibXml2)
target_compile_options(aspectlab_core PRIVATE -Wall -Wextra)
