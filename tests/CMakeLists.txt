include(GoogleTest)
# Every tests/*_test.cpp is one test executable.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE lf_planner_io lf_control lf_sim lf_dds lf_storage lf_api_messages lf_server lf_clients GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LF_PLAN_BINARY="$<TARGET_FILE:lf-plan>"
    LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} lf-plan)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()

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

# The server's end-to-end test also starts the real lf-server.
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^server_.*integration")
    target_compile_definitions(${name} PRIVATE LF_SERVER_BINARY="$<TARGET_FILE:lf-server>")
    add_dependencies(${name} lf-server)
  endif()
endforeach()

# The clients' tests run the real client binaries against the real lf-server.
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^clients_")
    target_compile_definitions(${name} PRIVATE
      LFCTL_BINARY="$<TARGET_FILE:lfctl>"
      LF_SERVER_BINARY="$<TARGET_FILE:lf-server>")
    add_dependencies(${name} lfctl lf-server)
  endif()
endforeach()
