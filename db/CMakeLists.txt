# aspectlab::db — the store (SQLite or PostgreSQL): models, experiments and their shards, trials,
# steps; migrations.
add_library(aspectlab_db sql.cpp sqlite_driver.cpp postgres_driver.cpp store.cpp trial_recorder.cpp)
add_library(aspectlab::db ALIAS aspectlab_db)
target_include_directories(aspectlab_db PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aspectlab_db PUBLIC aspectlab::core nlohmann_json::nlohmann_json PRIVATE SQLite::SQLite3
                                                                                                PkgConfig::LIBPQ)
target_compile_options(aspectlab_db PRIVATE -Wall -Wextra)
