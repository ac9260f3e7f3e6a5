# The shared base (README.md): what every LF library and tool may use, and which includes nothing
# of ours. lf_base: how a tool reports bad usage, the one command-line parser, the stop signals,
# the fleet's time base and clock, whole text files. Eigen only for FlagValue::vector3.
add_library(lf_base STATIC tool_report.cpp command_line.cpp stop_signals.cpp fleet_clock.cpp
                           text_file.cpp)
target_include_directories(lf_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_base PUBLIC Eigen3::Eigen)

# lf_json: the one JSON field library of the TCP API and of LF's files, and the pretty printer
# of the files LF writes (nlohmann-json).
add_library(lf_json STATIC json_fields.cpp json_format.cpp)
target_include_directories(lf_json PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_json PUBLIC nlohmann_json::nlohmann_json)
