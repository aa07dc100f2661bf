# aspectlab::server — Beast listener, REST routes, task queue, live channels; the CLI's entry point.

# The OpenAPI document lives in the repo as the source of truth and is built into the
# binary; editing it re-runs configure.
set(OPENAPI_FILE ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${OPENAPI_FILE})
file(READ ${OPENAPI_FILE} OPENAPI_TEXT)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp.in
  "#include \"server/api.hpp\"\nnamespace aspectlab::server {\nconst std::string& Api::openapi_document() {\n  static const std::string doc = R\"OPENAPI(${OPENAPI_TEXT})OPENAPI\";\n  return doc;\n}\n}\n")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp COPYONLY)

add_library(aspectlab_server
  http_types.cpp problem.cpp foxglove.cpp channel_hub.cpp task_queue.cpp
  recognize_task.cpp trial_messages.cpp api.cpp net.cpp site_policy.cpp access_gate.cpp static_files.cpp sim_stream.cpp experiment_task.cpp experiment_command.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp)
add_library(aspectlab::server ALIAS aspectlab_server)
target_include_directories(aspectlab_server PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(aspectlab_server PRIVATE ASPECTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(aspectlab_server
  PUBLIC "$<LINK_LIBRARY:WHOLE_ARCHIVE,aspectlab::app>" aspectlab::core aspectlab::db aspectlab::sim nlohmann_json::nlohmann_json
  PRIVATE Boost::headers Threads::Threads spdlog::spdlog CLI11::CLI11 ZLIB::ZLIB)
target_compile_options(aspectlab_server PRIVATE -Wall -Wextra)

add_executable(aspectlab main.cpp)
target_link_libraries(aspectlab PRIVATE aspectlab::server CLI11::CLI11 spdlog::spdlog)
set_target_properties(aspectlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
