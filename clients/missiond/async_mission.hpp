// Asynchronous (lifelong) missions, as in the LF paper's "Asynchronous Missions": a robot that
// reaches its goal gets the next one at once; one whose goal failed gets a new one after a pause.
#pragma once

#include "clients/missiond/mission.hpp"

namespace lf::missions {

class AsyncMission : public Mission {
 public:
  using Mission::Mission;
  const char* name() const override { return "async"; }

 protected:
  std::vector<GoalOrder> choose(Seconds now, std::vector<GoalOrder> chosen) override;
};

}  // namespace lf::missions
