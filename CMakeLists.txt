cmake_minimum_required(VERSION 3.25)
project(aspectlab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# -DASPECTLAB_SANITIZE=thread (or address,undefined): the build ./lab test uses to run the
# concurrency tests under a sanitizer (its own build folder, build-tsan).
set(ASPECTLAB_SANITIZE "" CACHE STRING "sanitizers to build with (-fsanitize=...)")
if(ASPECTLAB_SANITIZE)
  add_compile_options(-fsanitize=${ASPECTLAB_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${ASPECTLAB_SANITIZE})
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Dependencies: Debian's packages, found through their own CMake config or pkg-config files
# (see shared/notes/native-deps.md for why ODE goes through pkg-config).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(LibXml2 REQUIRED)  # POMDPX model files
find_package(ZLIB REQUIRED)  # gzip of the static files the server keeps in memory
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(apriltag CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)  # the PostgreSQL backend of the store
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# The git version is logged with every trial: generated/git_version.hpp, written again at
# every build by cmake/git_version.cmake when the checkout's version changed.
set(ASPECTLAB_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)  # headers written by the build
set(ASPECTLAB_GIT_VERSION_HEADER ${ASPECTLAB_GENERATED_DIR}/git_version.hpp)
set(git_version_command ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${ASPECTLAB_GIT_VERSION_HEADER}
    -P ${CMAKE_SOURCE_DIR}/cmake/git_version.cmake)
execute_process(COMMAND ${git_version_command})
add_custom_target(aspectlab_git_version COMMAND ${git_version_command} BYPRODUCTS ${ASPECTLAB_GIT_VERSION_HEADER}
                  COMMENT "the checkout's git version")

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(db)
add_subdirectory(app)
add_subdirectory(server)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
