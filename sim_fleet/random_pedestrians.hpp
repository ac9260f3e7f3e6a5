// Random pedestrians crossing the arena: each walks a closed loop between random points near two
// opposite sides of the workspace, on straight segments clear of the static obstacles' footprints.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/pedestrian_file.hpp"
#include "scenario/scenario.hpp"
#include "sim_fleet/scripted_obstacle.hpp"

namespace lf::sim {

struct RandomPedestrianParams {
  std::size_t count = 0;
  double speed = 0.8;  // m/s, a calm walk
  // m/s^2: people slow down to turn and speed up again (ScriptedObstacleSpec::max_acceleration);
  // 1.5 stops a 0.8 m/s walk in 0.5 s and 0.2 m. 0: they turn back at full speed at once.
  double max_acceleration = 1.5;
  double radius = 0.25;  // m
  double height =
      scenario::kPedestrianHeight;  // m, cylinders from the workspace's floor (min z) up
  double margin = 0.1;              // m: segments keep radius + this from static obstacles
  double band_depth = 1.0;          // m: how far in from its side a waypoint may lie (at most)
  // m: where a pedestrian starts keeps radius + the robot's radius + this from every robot's start
  // (in x, y), so that nobody starts in contact and the fleet has a moment to react.
  double start_gap = 0.5;
  std::uint64_t seed = 0;
  std::string id_prefix = "ped";  // ids ped1, ped2, ...
};

// `count` cylinders. Pedestrian i walks A -> B -> C -> D -> A: A and C near one side, B and D
// near the opposite one (the pair of sides, x or y, drawn at random), each point uniform along its
// side and up to band_depth (or a fifth of the crossing) in from it, the whole body inside the
// workspace. Points are redrawn until every segment keeps radius + margin from every static
// obstacle's footprint (footprint_clearance; an octomap is not looked at), and A keeps
// start_gap from the robots' starts (the instance's agents). Pedestrian i draws
// from its own stream of `seed` (SeedStream::random_pedestrians + i): the same seed gives the
// same pedestrians, and a larger count keeps the first ones. Throws std::invalid_argument when
// the workspace is narrower than a pedestrian or no clear loop is found.
std::vector<ScriptedObstacleSpec> random_pedestrians(const scenario::Scenario& environment,
                                                     const RandomPedestrianParams& params);

}  // namespace lf::sim
