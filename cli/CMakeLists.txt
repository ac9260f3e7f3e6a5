# How every LF executable reports problems on stderr (cli/tool_report.hpp): plain C++, so that
# each tool, whatever else it links, reports bad usage the same way.
add_library(lf_tool_report STATIC tool_report.cpp)
target_include_directories(lf_tool_report PUBLIC ${PROJECT_SOURCE_DIR})
