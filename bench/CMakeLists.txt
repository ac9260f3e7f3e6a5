# Planner benchmarks (see bench/README.md). The arena instances (scenario/'s seeded arenas, checked
# by the validator) are a library of their own so that tests can build the same seeded arenas.
add_library(lf_bench_gen STATIC arena_instances.cpp)
target_link_libraries(lf_bench_gen PUBLIC lf_scenario lf_planner_io lf_validator)

# The benchmarks' reachability test for lf-missiond's goal sampler: the planner's roadmap (the
# loop's and the API benchmark's goals; lf-missiond itself does not look).
add_library(lf_bench_reachability STATIC roadmap_reachability.cpp)
target_link_libraries(lf_bench_reachability PUBLIC lf_planner)

# Provenance, statistics, plotting and flag values shared by the benchmarks.
add_library(lf_bench_support STATIC bench_report.cpp bench_plot.cpp bench_env.cpp
                                    bench_flag_values.cpp svg_chart.cpp)
target_link_libraries(lf_bench_support PUBLIC lf_planner_io lf_base)

add_executable(lf-bench-planner planner_bench.cpp feasibility_report.cpp mixed_report.cpp)
target_link_libraries(lf-bench-planner PRIVATE lf_bench_gen lf_bench_support lf_planner_io)

# The closed loop's executors: kinematic, and double integrators behind the agents' safety filter
# (a library so that tests/bench_filtered_executor_test.cpp can build them). The pedestrians they
# meet and the ground truth that judges them are lf-sim's (lf_sim).
add_library(lf_bench_loop_executors STATIC tracking_executor.cpp filtered_executor.cpp)
target_link_libraries(lf_bench_loop_executors PUBLIC lf_sim lf_static_surroundings lf_control)

# The closed loop: replanning at a fixed rate with either executor, lifelong goals (lf-missiond's
# goal sampler, lf_missions) and lf-sim's pedestrians and ground truth.
add_executable(
  lf-bench-loop
  closed_loop_bench.cpp
  closed_loop.cpp
  loop_run.cpp
  loop_summary.cpp
  loop_report.cpp
  loop_plot.cpp
  loop_recording.cpp
  loop_failure_dump.cpp
  lifelong_goals.cpp)
target_link_libraries(lf-bench-loop PRIVATE lf_bench_loop_executors lf_missions
                                            lf_bench_reachability lf_bench_gen lf_bench_support
                                            lf_planner_io)

# git rev-parse runs here, so the commit is the source tree's even when run from elsewhere.
foreach(bench lf-bench-planner lf-bench-loop)
  target_compile_definitions(${bench} PRIVATE LF_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# The per-robot controller: one estimator-plus-control step per robot.
add_executable(lf-bench-controller controller_bench.cpp)
target_link_libraries(lf-bench-controller PRIVATE lf_control lf_bench_support)
target_compile_definitions(lf-bench-controller PRIVATE LF_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The TCP/JSON API under load, with the server replanning a fleet that follows its plans.
add_executable(lf-bench-api api_bench.cpp api_capacity.cpp kinematic_fleet.cpp)
target_link_libraries(lf-bench-api PRIVATE lf_server lf_clients lf_missions lf_bench_reachability
                                           lf_bench_gen lf_bench_support lf_planner_io)
target_compile_definitions(lf-bench-api PRIVATE LF_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Tracking over DDS: the report of bench/run_tracking_bench.sh (lf-sim, lf-agent, lf-play-plan).
add_executable(lf-bench-tracking tracking_bench.cpp tracking_case.cpp tracking_report.cpp
                                 tracking_plot.cpp)
target_link_libraries(lf-bench-tracking PRIVATE lf_bench_support lf_planner_io)
target_compile_definitions(lf-bench-tracking PRIVATE LF_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Target following measured from lf-sim's recording (the slots of lf-missiond's follow mode).
add_library(lf_bench_follow STATIC follow_metrics.cpp)
target_link_libraries(lf_bench_follow PUBLIC lf_bench_support lf_missions)

# The whole loop under load: lf-server, lf-agent, lf-sim and lf-missiond as the launcher starts
# them (launcher/), with CPU and memory per process, the server's planner statistics and history,
# and the simulator's ground truth (bench/README.md, "Fleet load test").
add_executable(
  lf-bench-fleet
  fleet_bench.cpp
  fleet_options.cpp
  fleet_faults.cpp
  fleet_bench_run.cpp
  fleet_history.cpp
  fleet_report.cpp
  fleet_plot.cpp
  fleet_combine.cpp)
target_link_libraries(lf-bench-fleet PRIVATE lf_launcher lf_bench_gen lf_bench_support
                                             lf_bench_follow lf_storage lf_base lf_planner_io)
target_compile_definitions(lf-bench-fleet PRIVATE LF_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# It runs these from its build tree, so they are built with it.
add_dependencies(lf-bench-fleet lf-server lf-agent lf-sim lf-missiond lfctl)

# The fleet across hosts on a LAN of network namespaces (needs root): discovery, bytes per topic
# and per link, plan sizes, the planner's rate per fleet size, the participant limit
# (bench/README.md, "Across hosts"). It builds the LAN with the tests' helper.
add_executable(lf-bench-hosts hosts_bench.cpp hosts_run.cpp hosts_json.cpp hosts_participants.cpp
                              hosts_report.cpp topic_monitor.cpp fleet_history.cpp)
target_link_libraries(lf-bench-hosts PRIVATE lf_bench_gen lf_bench_support lf_clients lf_dds
                                             lf_storage lf_base lf_planner_io)
target_include_directories(lf-bench-hosts PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(
  lf-bench-hosts PRIVATE LF_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                         LF_SERVER_BINARY="$<TARGET_FILE:lf-server>"
                         LF_AGENT_BINARY="$<TARGET_FILE:lf-agent>"
                         LF_SIM_BINARY="$<TARGET_FILE:lf-sim>"
                         LF_MISSIOND_BINARY="$<TARGET_FILE:lf-missiond>")
add_dependencies(lf-bench-hosts lf-server lf-agent lf-sim lf-missiond)
