# Per-robot control: estimation, LQR, flatness map, failsafes. Pure C++/Eigen; the DDS wrapper
# (lf-agent) links this library.
file(GLOB lf_control_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lf_control STATIC ${lf_control_sources})
target_include_directories(lf_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_control PUBLIC lf_fleet_messages lf_plan_path lf_world Eigen3::Eigen)

# lf-agent (DDS) and the command-line support shared by the fleet tools: tools/CMakeLists.txt.
add_subdirectory(tools)
