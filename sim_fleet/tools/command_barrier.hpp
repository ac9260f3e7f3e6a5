// Lock-step bookkeeping of lf-sim: which robots still owe a command for the poses just published,
// and which stopped answering (they are not waited for until they answer again).
#pragma once

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "fleet_api/robot_messages.hpp"

namespace lf::sim {

// A command answers a pose when it is for the same robot and stamped no earlier than the pose.
class CommandBarrier {
 public:
  // Every robot in the batch owes a command stamped at least its pose's stamp, unless absent.
  void expect(const std::vector<fleet::Pose>& batch);
  // Settles the robot's debt if the command answers it; an absent robot whose command answers its
  // newest pose is present again. True when the command settled or revived something.
  bool offer(const fleet::Command& command);

  bool complete() const { return owed_.empty(); }
  std::vector<std::string> owing() const;
  // Timeout: the owing robots become absent, the debts are dropped; returns how many there were.
  std::size_t give_up();
  const std::set<std::string>& absent() const { return absent_; }

 private:
  std::map<std::string, fleet::TimeNs> owed_;
  std::map<std::string, fleet::TimeNs> newest_pose_;
  std::set<std::string> absent_;
};

}  // namespace lf::sim
