# Fleet files and scenarios (README.md): the one reader and writer of fleet and instance files,
# the seeded arenas, and pedestrian files. Includes no planner/.
add_library(lf_scenario STATIC scenario_reader.cpp scenario_writer.cpp file_fields.cpp
                               arena_generator.cpp pedestrian_file.cpp)
target_include_directories(lf_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lf_scenario PUBLIC lf_world lf_json PRIVATE lf_base)
