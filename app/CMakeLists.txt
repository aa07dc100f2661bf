# aspectlab::app — the application layer between the engine (core, sim, db) and the server:
# the experiments and their registry, learning, model and POMDP commands, where models,
# scenes and worlds are found. Nothing here knows HTTP or WebSockets.
# Each experiment is one file under experiments/ that registers itself at static initialisation;
# whoever links the library takes every object of it (WHOLE_ARCHIVE), so none is dropped.
file(GLOB EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/experiments/*.cpp)
add_library(aspectlab_app STATIC
  catalog.cpp model_source.cpp policy_cache.cpp worlds.cpp experiments.cpp atg_goal.cpp
  pomdp_commands.cpp model_commands.cpp sim_commands.cpp experiment_registry.cpp experiment_shards.cpp sweep.cpp report.cpp
  ${EXPERIMENT_SOURCES})
add_library(aspectlab::app ALIAS aspectlab_app)
target_include_directories(aspectlab_app PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(aspectlab_app PRIVATE ASPECTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(aspectlab_app PRIVATE ${ASPECTLAB_GENERATED_DIR})  # git_version.hpp
add_dependencies(aspectlab_app aspectlab_git_version)
target_link_libraries(aspectlab_app
  PUBLIC aspectlab::core aspectlab::db aspectlab::sim nlohmann_json::nlohmann_json
  PRIVATE spdlog::spdlog)
target_compile_options(aspectlab_app PRIVATE -Wall -Wextra)
