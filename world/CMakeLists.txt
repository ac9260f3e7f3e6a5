# The static world (README.md): shapes, the exact obstacle distance with its point index, what a
# plan means in time, and the OctoMap file loader. Includes only base/ and third-party headers.
add_library(lf_world STATIC obstacle_distance.cpp segment_distance.cpp point_index.cpp octomap_file.cpp
                      octomap_slice.cpp)
target_include_directories(lf_world PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(lf_world SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(lf_world PUBLIC Eigen3::Eigen ${OCTOMAP_LIBRARIES} nanoflann::nanoflann
                      PRIVATE lf_base)
