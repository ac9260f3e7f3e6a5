// A recording of what a closed-loop run executed, for checking it from outside: the instance, the
// tick length, every robot's executed position at every tick and every pedestrian's position.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "bench/closed_loop.hpp"

namespace lf::bench {

class LoopRecorder : public LoopObserver {
 public:
  explicit LoopRecorder(const LoopConfig& config) : config_(config) {}

  void started(const planner::Instance& arena,
               const std::vector<sim::ScriptedObstacle>& pedestrians) override;
  void ticked(int tick, const std::vector<planner::Vec3>& positions,
              const std::vector<sim::ScriptedObstacle>& pedestrians,
              const std::vector<planner::Vec3>& goals, const std::vector<int>& new_goals) override;

  // {"instance": <instance JSON with the starts and first goals>, "tick_s", "collision_criterion",
  //  "executor", "robots": [{"id", "path": [[x, y, z] per tick]}], "goals": [{"id", "assigned":
  //  [{"tick", "goal"}]}], "pedestrians": [{"id", "radius", "z", "positions": [[x, y]]}]}
  std::string to_json() const;

 private:
  struct RobotTrack {
    std::string id;
    std::vector<planner::Vec3> positions;              // one per tick
    std::vector<std::pair<int, planner::Vec3>> goals;  // (tick assigned, goal)
  };
  struct PedestrianTrack {
    std::string id;
    double radius = 0;
    double z_min = 0, z_max = 0;
    std::vector<planner::Vec2> positions;  // one per tick
  };

  LoopConfig config_;
  std::string instance_json_;
  std::vector<RobotTrack> robots_;
  std::vector<PedestrianTrack> pedestrians_;
};

}  // namespace lf::bench
