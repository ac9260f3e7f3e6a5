// Random goals as in the LF paper's experiments: uniform in a region, clear of static obstacles
// and of other robots' goals (the planner refuses goals closer than 2r); seeded, reproducible.
// lf-missiond's, and the closed-loop and API benchmarks' (which also ask for reachable goals).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include "clients/missiond/mission_region.hpp"
#include "clients/missiond/mission_types.hpp"
#include "scenario/scenario.hpp"
#include "world/obstacle_distance.hpp"
#include "world/robot_body.hpp"

namespace lf::missions {

struct SamplerOptions {
  double spacing_margin = 0.1;     // goals keep 2r + this from every occupied point
  double clearance_margin = 0.05;  // and r + this from every static obstacle
  // Goals nearer than this to the robot itself are avoided while a farther one can be found (in
  // the first half of the attempts); negative: 2r.
  double min_travel = -1;
  int attempts = 2000;  // draws before sample() gives up
  // When set, a goal must also pass this test: the benchmarks pass the planner's roadmap
  // connectivity to a point of free space (bench/roadmap_reachability.hpp), since random obstacles
  // can wall off pockets that no robot could ever reach (their random poles). Unset
  // (lf-missiond): not checked. Copies of the sampler share the callable's state.
  std::function<bool(const Vec3&)> reachable;
};

class GoalSampler {
 public:
  // `region` should come from default_region or clip_region (inside the shrunk workspace).
  GoalSampler(const scenario::Scenario& fleet, const Region& region, std::uint64_t seed,
              SamplerOptions options = {});

  // Inside the region, clear of obstacles and at least spacing() from every occupied point.
  bool goal_valid(const Vec3& p, const std::vector<Vec3>& occupied) const;
  // A valid goal for a robot at `from` (if known), given the points other robots hold (their
  // goals, or where they stand without one); nullopt after options.attempts draws.
  std::optional<Vec3> sample(const std::optional<Vec3>& from, const std::vector<Vec3>& occupied);
  // The same for robot `robot` of a mixed fleet (docs/instance-format.md): inside the region and
  // the workspace shrunk by its own radius (a ground robot on its start's plane), its own radius
  // + the clearance margin from obstacles, and its body the spacing margin apart from each
  // occupant's body (world/robot_body.hpp). A robot the fleet file does not name is of its
  // defaults.
  bool goal_valid(const std::string& robot, const Vec3& p,
                  const std::vector<Occupant>& occupied) const;
  std::optional<Vec3> sample(const std::string& robot, const std::optional<Vec3>& from,
                             const std::vector<Occupant>& occupied);

  double spacing() const { return spacing_; }
  double clearance() const { return clearance_; }
  const Region& region() const { return region_; }
  // Draws rejected only because SamplerOptions::reachable refused them.
  int unreachable_candidates() const { return unreachable_candidates_; }

 private:
  double uniform(double low, double high);  // portable: the same numbers on every platform
  Vec3 draw();
  bool reachable(const Vec3& p);
  world::RobotBody body_at(const std::string& robot, const Vec3& p) const;
  // Robot `robot`'s goal plane when it is a ground robot of the fleet file.
  std::optional<double> plane_of(const std::string& robot) const;

  scenario::Scenario fleet_;  // the workspace, defaults and each robot's own body
  double spacing_margin_;
  double clearance_margin_;
  Region region_;
  world::ObstacleDistance obstacles_;
  double spacing_;
  double clearance_;
  double min_travel_;
  int attempts_;
  std::mt19937_64 random_;
  std::function<bool(const Vec3&)> reachable_;  // empty unless options.reachable
  int unreachable_candidates_ = 0;
};

}  // namespace lf::missions
