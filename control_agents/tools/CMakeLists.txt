# The static world a safety filter keeps clear of, without DDS: lf-agent's and lf-bench-loop's.
add_library(lf_static_surroundings STATIC static_surroundings.cpp)
target_link_libraries(lf_static_surroundings PUBLIC lf_control lf_world)

# lf-agent: many robots' ControlAgents behind one DDS participant.
add_library(lf_agent_node STATIC agent_team.cpp agent_options.cpp agent_node.cpp)
target_link_libraries(lf_agent_node PUBLIC lf_control lf_static_surroundings lf_dds lf_base
                                           lf_scenario)

add_executable(lf-agent lf_agent.cpp)
target_link_libraries(lf-agent PRIVATE lf_agent_node)
