# Core planner: no I/O beyond reading an OctoMap through the instance.
file(GLOB planner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lf_planner STATIC ${planner_sources})
target_include_directories(lf_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(lf_planner SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(lf_planner PUBLIC Eigen3::Eigen ${OCTOMAP_LIBRARIES} nanoflann::nanoflann)

# Independent checker of solutions against the problem definition (FCL for maps).
file(GLOB validator_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validator/*.cpp)
add_library(lf_validator STATIC ${validator_sources})
target_link_libraries(lf_validator PUBLIC lf_planner fcl)

# Instance and solution files: JSON in, JSON and SVG out.
file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(lf_planner_io STATIC ${io_sources})
target_link_libraries(lf_planner_io PUBLIC lf_planner lf_validator nlohmann_json::nlohmann_json)

add_executable(lf-plan tools/lf_plan.cpp)
target_link_libraries(lf-plan PRIVATE lf_planner_io lf_base)
