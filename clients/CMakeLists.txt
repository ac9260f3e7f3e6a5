# Clients of lf-server's TCP API: the client library (lf_clients); lfctl and lf-missiond follow.
# FleetClient (fleet_client.hpp) is the library a task allocator uses; LineClient the minimal
# blocking client of lfctl, tests and benchmarks.
find_package(Threads REQUIRED)
add_library(lf_clients STATIC
  line_client.cpp
  fleet_client.cpp
  fleet_connection.cpp
  fleet_types.cpp
  reconnect_backoff.cpp
  tcp_connect.cpp)
target_include_directories(lf_clients PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_clients
  PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen lf_api_messages Threads::Threads)

# The allocator example: connect, print the fleet, give each robot a goal, watch goal events.
add_executable(lf-allocator-example examples/allocator_example.cpp)
target_link_libraries(lf-allocator-example PRIVATE lf_clients lf_base)

# lfctl, the operator's command line (clients/lfctl/).
# `lfctl history KIND --db FILE` reads a mission database offline with lf_storage.
add_executable(lfctl lfctl/lfctl_main.cpp lfctl/lfctl_command.cpp lfctl/lfctl_help.cpp
               lfctl/lfctl_format.cpp lfctl/lfctl_table.cpp lfctl/lfctl_history_store.cpp)
target_link_libraries(lfctl PRIVATE lf_clients lf_history_api lf_storage lf_base nlohmann_json::nlohmann_json)

# lf-missiond, the lifelong mission daemon (clients/missiond/).
add_subdirectory(missiond)
