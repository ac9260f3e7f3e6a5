// Random goals as in the LF paper's experiments: uniform in a region, clear of static obstacles
// and of other robots' goals (the planner refuses goals closer than 2r); seeded, reproducible.
// lf-missiond's, and the closed-loop and API benchmarks' (which also ask for reachable goals).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "clients/missiond/mission_region.hpp"
#include "clients/missiond/mission_types.hpp"
#include "planner/instance.hpp"
#include "planner/obstacle_distance.hpp"

namespace lf::missions {

struct SamplerOptions {
  double spacing_margin = 0.1;     // goals keep 2r + this from every occupied point
  double clearance_margin = 0.05;  // and r + this from every static obstacle
  // Goals nearer than this to the robot itself are avoided while a farther one can be found (in
  // the first half of the attempts); negative: 2r.
  double min_travel = -1;
  int attempts = 2000;  // draws before sample() gives up
  // When set, a goal must also connect to this point of free space through the planner's roadmap
  // (CostToGo::reachable_from, the test plan() makes between a start and its goal): random
  // obstacles can wall off pockets that no robot could ever reach (the benchmarks' random poles).
  // Unset (lf-missiond): not checked.
  std::optional<Vec3> reachable_from;
};

class GoalSampler {
 public:
  // `region` should come from default_region or clip_region (inside the shrunk workspace).
  GoalSampler(const planner::Instance& fleet, const Region& region, std::uint64_t seed,
              SamplerOptions options = {});

  // Inside the region, clear of obstacles and at least spacing() from every occupied point.
  bool goal_valid(const Vec3& p, const std::vector<Vec3>& occupied) const;
  // A valid goal for a robot at `from` (if known), given the points other robots hold (their
  // goals, or where they stand without one); nullopt after options.attempts draws.
  std::optional<Vec3> sample(const std::optional<Vec3>& from, const std::vector<Vec3>& occupied);

  double spacing() const { return spacing_; }
  double clearance() const { return clearance_; }
  const Region& region() const { return region_; }
  // Draws rejected only because they were cut off from SamplerOptions::reachable_from.
  int unreachable_candidates() const { return unreachable_candidates_; }

 private:
  struct Reachability;

  double uniform(double low, double high);  // portable: the same numbers on every platform
  Vec3 draw();
  bool reachable(const Vec3& p);

  Region region_;
  planner::ObstacleDistance obstacles_;
  double spacing_;
  double clearance_;
  double min_travel_;
  int attempts_;
  std::mt19937_64 random_;
  // Empty unless options.reachable_from; shared by copies, being a cache of the roadmap's answers.
  std::shared_ptr<Reachability> reachability_;
  int unreachable_candidates_ = 0;
};

}  // namespace lf::missions
