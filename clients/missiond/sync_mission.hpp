// Synchronous missions, as in the LF paper's navigation experiments: the team gets new goals all
// at once when every robot has reached its current one; robots that arrive early wait.
#pragma once

#include "clients/missiond/mission.hpp"

namespace lf::missions {

// A robot whose goal failed gets a new one alone after the pause: the round stays open until it
// arrives too.
class SyncMission : public Mission {
 public:
  using Mission::Mission;
  const char* name() const override { return "sync"; }
  // Rounds begun so far (the first goals are round 1).
  int rounds() const { return rounds_; }

 protected:
  std::vector<GoalOrder> choose(Seconds now, std::vector<GoalOrder> chosen) override;

 private:
  bool round_over() const;
  std::vector<GoalOrder> new_round(Seconds now, std::vector<GoalOrder> chosen);

  int rounds_ = 0;
};

}  // namespace lf::missions
