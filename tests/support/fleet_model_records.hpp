// Robot records and states for the server's fleet model and loop tests.
#pragma once

#include <string>
#include <vector>

#include "fleet_api/robot_messages.hpp"
#include "server/fleet_model.hpp"
#include "tests/support/instances.hpp"

namespace lf::test {

inline std::vector<server::RobotRecord> robots(int n) {
  std::vector<server::RobotRecord> records;
  for (int i = 0; i < n; ++i) {
    server::RobotRecord record;
    record.id = agent_name(i);
    records.push_back(std::move(record));
  }
  return records;
}

inline fleet::RobotState state_at(const std::string& robot, Vec3 position) {
  fleet::RobotState state;
  state.robot = robot;
  state.position = position;
  return state;
}

}  // namespace lf::test
