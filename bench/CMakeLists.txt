# Planner benchmark (see bench/README.md). The instance generator is a library of its own so that
# tests can build the same seeded arenas.
add_library(lf_bench_gen STATIC instance_generator.cpp)
target_link_libraries(lf_bench_gen PUBLIC lf_planner lf_validator)

add_executable(lf-bench-planner planner_bench.cpp bench_report.cpp bench_plot.cpp bench_env.cpp)
target_link_libraries(lf-bench-planner PRIVATE lf_bench_gen lf_planner_io)
# git rev-parse runs here, so the commit is the source tree's even when run from elsewhere.
target_compile_definitions(lf-bench-planner PRIVATE LF_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
