# Per-robot control: estimation, LQR, flatness map, failsafes (filled in by the control issue).
add_library(lf_control INTERFACE)
target_link_libraries(lf_control INTERFACE lf_fleet_messages)
