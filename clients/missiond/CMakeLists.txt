# lf-missiond, the lifelong mission daemon (clients/missiond/, see clients/README.md).

# The mission policies: goal sampling, asynchronous, synchronous and following missions,
# statistics. Pure and deterministic (no sockets, no clock), so the unit tests drive them.
add_library(lf_missions STATIC
  mission_region.cpp goal_sampler.cpp mission_statistics.cpp goal_book.cpp mission.cpp
  async_mission.cpp sync_mission.cpp target_path.cpp slot_assignment.cpp follow_mission.cpp)
target_include_directories(lf_missions PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_missions PUBLIC lf_scenario lf_fleet_messages Eigen3::Eigen)

# The daemon: options, the mission loop over FleetClient, progress and summary.
add_executable(lf-missiond missiond_main.cpp missiond_options.cpp mission_factory.cpp
               mission_runner.cpp missiond_report.cpp)
target_link_libraries(lf-missiond PRIVATE lf_missions lf_clients lf_base lf_scenario
                                          nlohmann_json::nlohmann_json)
