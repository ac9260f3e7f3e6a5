# lf-sim: the simulated fleet behind one DDS participant, its report, and its obstacle reports to
# lf-server (TCP, lf_clients).
add_library(lf_sim_node STATIC
  agent_status_board.cpp
  command_barrier.cpp
  obstacle_reporter.cpp
  sim_node.cpp
  sim_options.cpp
  sim_summary.cpp
  tracking_monitor.cpp
  tracking_outage.cpp)
target_link_libraries(lf_sim_node PUBLIC lf_sim lf_plan_path lf_dds lf_base lf_scenario lf_clients
                      lf_api_messages)

add_executable(lf-sim lf_sim.cpp)
target_link_libraries(lf-sim PRIVATE lf_sim_node)

# lf-play-plan: stands in for the server, publishing an lf-plan solution as plans. The solution
# file is the planner's (planner/io); the instance is read as any fleet file (scenario/).
add_library(lf_plan_player STATIC solution_plans.cpp player_options.cpp)
target_link_libraries(lf_plan_player PUBLIC lf_scenario lf_planner_io lf_dds lf_base)

add_executable(lf-play-plan lf_play_plan.cpp)
target_link_libraries(lf-play-plan PRIVATE lf_plan_player)
