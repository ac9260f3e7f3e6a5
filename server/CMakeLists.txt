# The fleet server: fleet model, replanning loop, DDS dispatch, TCP/JSON API, mission history.
file(GLOB server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER server_sources EXCLUDE REGEX ".*/(history_server_)?main\\.cpp$")
add_library(lf_server STATIC ${server_sources})
target_include_directories(lf_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_server PUBLIC lf_planner lf_planner_io lf_validator lf_fleet_messages lf_dds lf_api_messages lf_history_api lf_storage)

# The web view's page: served from the source tree until installed beside the binary.
target_compile_definitions(lf_server PRIVATE LF_SOURCE_WEB_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/web")

add_executable(lf-server main.cpp)
target_link_libraries(lf-server PRIVATE lf_server lf_planner_io lf_base)
# A recorded history, read-only, for the web view's history page (docs/web.md).
add_executable(lf-history-server history_server_main.cpp)
target_link_libraries(lf-history-server PRIVATE lf_server lf_base)
install(TARGETS lf-server lf-history-server RUNTIME DESTINATION bin)
install(DIRECTORY web/ DESTINATION share/lf/web)
