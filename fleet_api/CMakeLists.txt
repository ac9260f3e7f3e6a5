# The wire contracts. lf_fleet_messages: the in-process message structs (header only; the time
# base is base/fleet_time.hpp).
add_library(lf_fleet_messages INTERFACE)
target_include_directories(lf_fleet_messages INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_fleet_messages INTERFACE lf_base lf_world Eigen3::Eigen)

# lf_dds: the DDS wire types generated from lf_fleet.idl (C, by idlc) and the lf::dds C++ wrapper.
find_package(CycloneDDS REQUIRED)

# The root's -Wnon-virtual-dtor is C++ only; GCC warns about it on the generated C sources.
get_directory_property(lf_dds_compile_options COMPILE_OPTIONS)
list(TRANSFORM lf_dds_compile_options
     REPLACE "^-Wnon-virtual-dtor$" "$<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor>")
set_directory_properties(PROPERTIES COMPILE_OPTIONS "${lf_dds_compile_options}")

# Generates fleet_api/lf_fleet.{c,h} under this binary dir: include as "fleet_api/lf_fleet.h".
idlc_generate(TARGET lf_fleet_idl FILES lf_fleet.idl BASE_DIR ${PROJECT_SOURCE_DIR})

add_library(lf_dds STATIC
  dds_error.cpp
  domain_config.cpp
  domain_flags.cpp
  domain.cpp
  endpoints.cpp
  entity.cpp
  loaned_samples.cpp
  matching.cpp
  network_file.cpp
  participant.cpp
  qos.cpp
  topic_qos.cpp
  wait_set.cpp
  wire_conversions.cpp
  wire_heartbeat.cpp
  wire_plan.cpp
  wire_validation.cpp)
target_link_libraries(lf_dds
  PUBLIC lf_fleet_messages CycloneDDS::ddsc
  PRIVATE lf_fleet_idl lf_json)
target_include_directories(lf_dds PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

# lf_api_messages: the TCP API's JSON messages (parsing, validation, replies, roles, framing);
# no sockets, no DDS. See docs/api.md.
file(GLOB lf_api_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api_*.cpp)
add_library(lf_api_messages STATIC ${lf_api_sources})
target_include_directories(lf_api_messages PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_api_messages PUBLIC lf_json nlohmann_json::nlohmann_json Eigen3::Eigen lf_fleet_messages)

# lf_history_api: get_history's pages read from a mission history (lf_storage), for lf-server,
# lf-history-server and lfctl's offline history alike.
add_library(lf_history_api STATIC history_page.cpp)
target_include_directories(lf_history_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_history_api PUBLIC lf_api_messages lf_storage)

# lf_plan_path: what a PlanMessage means, the curve a robot flies (plan_path.hpp), for the agents
# and the simulator's tracking monitor alike.
add_library(lf_plan_path STATIC plan_path.cpp)
target_include_directories(lf_plan_path PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_plan_path PUBLIC lf_fleet_messages lf_world)
