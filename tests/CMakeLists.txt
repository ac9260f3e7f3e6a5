include(GoogleTest)
# Every tests/*_test.cpp is one test executable.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE lf_planner_io lf_validator lf_scenario lf_world lf_json lf_control lf_sim lf_dds lf_storage lf_api_messages lf_server lf_clients GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LF_PLAN_BINARY="$<TARGET_FILE:lf-plan>"
    LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} lf-plan)
  if(TARGET lf_missions)  # the mission policies of lf-missiond (clients/missiond/)
    target_link_libraries(${name} PRIVATE lf_missions)
  endif()
  # The following test measures how well a real-time formation holds its slots, which another
  # test's CPU load beside it degrades past its tolerance: it runs alone.
  set(serial "")
  if(name STREQUAL "bench_follow_test")
    set(serial RUN_SERIAL TRUE)
  endif()
  # Labelled with its executable, so that scripts/sanitize.sh can run chosen executables' tests.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS ${name} ${serial})
endforeach()

# The loop benchmark's executors are in no library every test links.
target_link_libraries(bench_filtered_executor_test PRIVATE lf_bench_loop_executors)
target_link_libraries(bench_follow_metrics_test PRIVATE lf_bench_follow)
# The goal sampler's reachability test is the benchmarks' (the planner's roadmap).
target_link_libraries(missions_policy_test PRIVATE lf_bench_reachability)
# The benchmarks' flag values are in their support library.
target_link_libraries(bench_flag_values_test PRIVATE lf_bench_support)
# The launcher's tests read its /proc parsing and log tails directly.
target_link_libraries(launcher_fleet_test PRIVATE lf_launcher)

# The fleet tools' tests start the real lf-sim, lf-agent and lf-play-plan processes.
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^agent_|integration")
    target_compile_definitions(${name} PRIVATE
      LF_AGENT_BINARY="$<TARGET_FILE:lf-agent>"
      LF_SIM_BINARY="$<TARGET_FILE:lf-sim>"
      LF_PLAY_PLAN_BINARY="$<TARGET_FILE:lf-play-plan>")
    add_dependencies(${name} lf-agent lf-sim lf-play-plan)
    target_link_libraries(${name} PRIVATE lf_agent_node)
  endif()
endforeach()

# Gives test `name` a <TOOL>_BINARY macro for each of the tools that exists, built before it.
function(lf_test_runs_tools name)
  foreach(tool ${ARGN})
    if(TARGET ${tool})
      string(TOUPPER ${tool} macro)
      string(REPLACE "-" "_" macro ${macro})
      target_compile_definitions(${name} PRIVATE ${macro}_BINARY="$<TARGET_FILE:${tool}>")
      add_dependencies(${name} ${tool})
    endif()
  endforeach()
endfunction()

# End-to-end tests (integration, clients, bench, launcher) run the real server and client binaries.
# Tools that other folders add later (lf-missiond, lf-fleet, lf-bench-fleet, the client example)
# join when present.
# The command-line contract (cli_*_test) runs every executable the project builds, and the loop
# benchmark's tests (bench_loop_*_test) run lf-bench-loop. lf-plan's macro is set above.
set(lf_e2e_tools lf-server lf-history-server lfctl lf-agent lf-sim lf-play-plan lf-missiond lf-fleet lf-bench-fleet
                 lf-allocator-example)
set(lf_all_tools ${lf_e2e_tools} lf-bench-planner lf-bench-loop lf-bench-controller lf-bench-api
                 lf-bench-tracking)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^cli_|^bench_loop_")
    lf_test_runs_tools(${name} ${lf_all_tools})
  elseif(name MATCHES "integration|^clients_|^bench_|^launcher_")
    lf_test_runs_tools(${name} ${lf_e2e_tools})
  endif()
endforeach()

# Each folder includes only what its room may (tests/include_rooms.cmake): over the source tree,
# and over a tree that breaks a room on purpose, where the check must fail.
add_test(NAME include_rooms
         COMMAND ${CMAKE_COMMAND} -DLF_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/include_rooms.cmake)
add_test(NAME include_rooms_detects_a_violation
         COMMAND ${CMAKE_COMMAND}
                 -DLF_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/include_rooms_violation
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/include_rooms.cmake)
set_tests_properties(include_rooms_detects_a_violation PROPERTIES
                     PASS_REGULAR_EXPRESSION "breaks_room.cpp: includes \"planner/instance.hpp\"")
# scenario/'s test compares the arenas with the benchmarks' validated instances.
target_link_libraries(scenario_file_test PRIVATE lf_bench_gen)

# The web view in a real browser (headless Chromium through Selenium, tests/web/): reported as
# skipped, naming what is missing, where Chromium, chromedriver or python3-selenium are not
# installed (scripts/setup.sh installs them); a failure keeps screenshots in web-failures/.
# Debian's python3, the one its python3-selenium is for (not another python3 earlier on PATH).
find_program(LF_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(LF_PYTHON3 python3)
if(LF_PYTHON3)
  add_test(NAME web_view_browser
           COMMAND ${LF_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web/web_view_browser_test.py
                   --server $<TARGET_FILE:lf-server>
                   --history-server $<TARGET_FILE:lf-history-server> --agent $<TARGET_FILE:lf-agent>
                   --sim $<TARGET_FILE:lf-sim> --source ${PROJECT_SOURCE_DIR}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/web-failures)
  set_tests_properties(web_view_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
