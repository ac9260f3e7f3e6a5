# The simulated fleet: multirotor and ground-robot dynamics, wind, motion capture, scripted
# obstacles (pedestrian files, random pedestrians, their report_obstacles), the ground-truth
# collision monitor and the trajectory recorder. No DDS here: lf-sim wraps this library.
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lf_sim STATIC ${sim_sources})
target_include_directories(lf_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_sim PUBLIC lf_fleet_messages lf_planner lf_validator lf_api_messages
                      nlohmann_json::nlohmann_json)

# lf-sim and lf-play-plan (DDS): tools/CMakeLists.txt.
add_subdirectory(tools)
