cmake_minimum_required(VERSION 3.22)
# idlc emits C, so C is enabled from the start.
project(LF VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

# Sanitizers (scripts/sanitize.sh): "address,undefined" or "thread", for the whole tree. Every
# finding stops the test that makes it: UBSan does not recover.
set(LF_SANITIZE "" CACHE STRING "GCC sanitizers to build with: address,undefined or thread")
if(LF_SANITIZE)
  add_compile_options(-fsanitize=${LF_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${LF_SANITIZE})
endif()

# Fuzzing (scripts/fuzz.sh, clang only): the libraries are built with libFuzzer's coverage plus
# ASan and UBSan, and tests/fuzz/ adds one libFuzzer executable per input format.
option(LF_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(LF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LF_FUZZ needs clang (e.g. CXX=clang++-16), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(octomap REQUIRED)
find_package(fcl REQUIRED)
find_package(nanoflann 1.4.2 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(GTest REQUIRED)

include(CTest)

add_subdirectory(base)
add_subdirectory(world)
add_subdirectory(scenario)
add_subdirectory(planner)
add_subdirectory(fleet_api)
add_subdirectory(control_agents)
add_subdirectory(sim_fleet)
add_subdirectory(storage)
add_subdirectory(server)
add_subdirectory(clients)
add_subdirectory(launcher)
add_subdirectory(bench)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(LF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
