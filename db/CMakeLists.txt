# aspectlab::db — the SQLite store: models, experiments, trials, steps; migrations.
add_library(aspectlab_db sqlite.cpp store.cpp trial_recorder.cpp)
add_library(aspectlab::db ALIAS aspectlab_db)
target_include_directories(aspectlab_db PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aspectlab_db PUBLIC aspectlab::core nlohmann_json::nlohmann_json PRIVATE SQLite::SQLite3)
target_compile_options(aspectlab_db PRIVATE -Wall -Wextra)
