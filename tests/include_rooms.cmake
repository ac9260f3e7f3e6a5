# Fails when a folder includes what its room may not (issue 28, "One home for each concept"):
#   control_agents/, clients/, world/, scenario/: nothing of planner/;
#   sim_fleet/: nothing of planner/ but lf-play-plan's solution file (planner/io/instance_json.hpp
#     in sim_fleet/tools/player_options.hpp and solution_plans.hpp);
#   sim_fleet/, clients/: nothing of control_agents/;
#   world/: only world/ and base/; base/: only base/.
# Run by CTest: cmake -DLF_SOURCE_DIR=DIR -P tests/include_rooms.cmake (one line per violation).
cmake_minimum_required(VERSION 3.22)

if(NOT LF_SOURCE_DIR)
  message(FATAL_ERROR "include_rooms.cmake: pass -DLF_SOURCE_DIR=DIR")
endif()

set(violations 0)

# Reports each include of `file` (relative to LF_SOURCE_DIR) whose path matches `forbidden` and
# not `allowed` (CMake's regular expressions have no negative look-ahead).
function(lf_check_file file forbidden allowed why)
  file(STRINGS "${LF_SOURCE_DIR}/${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\".*$" "\\1" included "${line}")
    if(included MATCHES "${forbidden}" AND NOT (allowed AND included MATCHES "${allowed}"))
      message(NOTICE "${file}: includes \"${included}\" (${why})")
      math(EXPR count "${violations} + 1")
      set(violations ${count} PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

# Checks every C++ file under `room`, but the files listed after `why`.
function(lf_check_room room forbidden allowed why)
  file(GLOB_RECURSE files RELATIVE "${LF_SOURCE_DIR}" "${LF_SOURCE_DIR}/${room}/*.hpp"
       "${LF_SOURCE_DIR}/${room}/*.cpp")
  set(total ${violations})
  set(exceptions ${ARGN})
  foreach(file IN LISTS files)
    if(NOT file IN_LIST exceptions)
      set(violations ${total})
      lf_check_file("${file}" "${forbidden}" "${allowed}" "${why}")
      set(total ${violations})
    endif()
  endforeach()
  set(violations ${total} PARENT_SCOPE)
endfunction()

lf_check_room(control_agents "^planner/" "" "control agents do not include the planner")
lf_check_room(clients "^(planner|control_agents)/" "" "clients include neither planner nor agents")
lf_check_room(scenario "^planner/" "" "scenario/ is below the planner")
lf_check_room(world "/" "^(world|base)/" "world/ includes only world/ and base/")
lf_check_room(sim_fleet "^control_agents/" "" "the simulator does not include the agents")
lf_check_room(sim_fleet "^planner/" "" "the simulator reads fleets through scenario/"
              sim_fleet/tools/player_options.hpp sim_fleet/tools/solution_plans.hpp)
lf_check_room(base "/" "^base/" "base/ includes nothing of ours")

if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include(s) outside their room")
endif()
