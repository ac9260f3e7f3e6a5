# lf_storage: the fleet server's mission history in SQLite (WAL, versioned schema, batched writer
# thread, paged history queries, restore after a restart). No sockets, DDS or planner here.
find_package(SQLite3 REQUIRED)

file(GLOB lf_storage_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lf_storage STATIC ${lf_storage_sources})
target_include_directories(lf_storage PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_storage PUBLIC SQLite::SQLite3 nlohmann_json::nlohmann_json
                                        lf_fleet_messages)
find_package(Threads REQUIRED)
target_link_libraries(lf_storage PRIVATE Threads::Threads)
