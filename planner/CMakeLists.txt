# Core planner, on world/'s shapes, obstacle distance and plan reference; no I/O.
file(GLOB planner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lf_planner STATIC ${planner_sources})
target_include_directories(lf_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_planner PUBLIC lf_world Eigen3::Eigen)

# Independent checker of solutions against the problem definition (FCL for maps).
file(GLOB validator_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validator/*.cpp)
add_library(lf_validator STATIC ${validator_sources})
target_link_libraries(lf_validator PUBLIC lf_planner fcl)

# Instance and solution files: instances through scenario/ (the format's one reader), solutions
# and SVG here.
file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(lf_planner_io STATIC ${io_sources})
target_link_libraries(lf_planner_io PUBLIC lf_planner lf_scenario lf_json lf_base)

add_executable(lf-plan tools/lf_plan.cpp)
target_link_libraries(lf-plan PRIVATE lf_planner_io lf_validator lf_base)
