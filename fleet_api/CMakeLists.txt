# The wire contracts. lf_fleet_messages: the in-process message structs (header only).
add_library(lf_fleet_messages INTERFACE)
target_include_directories(lf_fleet_messages INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_fleet_messages INTERFACE Eigen3::Eigen)
