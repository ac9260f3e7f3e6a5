# The product launcher (see README.md): the fleet's processes, their board and logs, and lf-fleet.
# lf-bench-fleet is a benchmark over the same library.
add_library(
  lf_launcher STATIC
  launch_options.cpp
  fleet_binaries.cpp
  fleet_process.cpp
  fleet_process_set.cpp
  fleet_proc_sampler.cpp
  fleet_monitor.cpp
  fleet_status_board.cpp
  log_tail.cpp
  fleet_launch.cpp
  launch_summary.cpp)
target_include_directories(lf_launcher PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_launcher PUBLIC lf_clients lf_base lf_dds lf_planner_io lf_storage lf_api_messages
                                         nlohmann_json::nlohmann_json)

add_executable(lf-fleet lf_fleet_main.cpp)
target_link_libraries(lf-fleet PRIVATE lf_launcher)
# The shipped fleet (examples/arena16.json) is found in the source tree too.
target_compile_definitions(lf-fleet PRIVATE LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# It runs these from its build tree, so they are built with it.
add_dependencies(lf-fleet lf-server lf-agent lf-sim lf-missiond lfctl)
