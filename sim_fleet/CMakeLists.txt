# The simulated fleet: dynamics, motion capture, ground-truth monitor (filled in by the control issue).
add_library(lf_sim INTERFACE)
target_link_libraries(lf_sim INTERFACE lf_fleet_messages)
