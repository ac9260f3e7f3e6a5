# Clients of lf-server's TCP API: the client library (lf_clients); lfctl and lf-missiond follow.
add_library(lf_clients STATIC line_client.cpp)
target_include_directories(lf_clients PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_clients PUBLIC nlohmann_json::nlohmann_json)

# lfctl, the operator's command line (clients/lfctl/).
add_executable(lfctl lfctl/lfctl_main.cpp lfctl/lfctl_command.cpp lfctl/lfctl_format.cpp
               lfctl/lfctl_table.cpp)
target_link_libraries(lfctl PRIVATE lf_clients nlohmann_json::nlohmann_json)

# lf-missiond, the lifelong mission daemon (clients/missiond/).
add_subdirectory(missiond)
