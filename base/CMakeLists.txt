# The shared base (README.md): what every LF library and tool may use, and which includes nothing
# of ours. One library: how a tool reports bad usage, the one command-line parser, the stop
# signals, and the fleet's time base and clock. Eigen only for FlagValue::vector3.
add_library(lf_base STATIC tool_report.cpp command_line.cpp stop_signals.cpp fleet_clock.cpp)
target_include_directories(lf_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_base PUBLIC Eigen3::Eigen)
