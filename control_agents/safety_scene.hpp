// What one robot's safety filter keeps clear of at a step: the other robots, the server's
// obstacles and the static surfaces near it, each carried forward to now and reduced to its
// nearest point, the velocity of that point and the clearance to keep from it.
// Maths: constant-velocity extrapolation, with the clearance grown by the most the other could
// have deviated since it was seen, a t^2 / 2 at its acceleration bound a.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "control_agents/safety_filter.hpp"
#include "fleet_api/robot_messages.hpp"

namespace lf::control {

// Another robot as last seen: its agent's estimate (a team-mate's at now, a remote one's from
// lf/robot_state).
struct NeighbourState {
  std::string robot;
  fleet::TimeNs stamp = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double radius = 0;
  double braking = 0;       // its safety filter's braking (0: as ours)
  double acceleration = 0;  // the most it may accelerate by between two of its states, m/s^2
  double uncertainty = 0;   // m its true position may be from `position` (dead reckoning)
};

struct SceneOptions {
  // s: information older than this is carried forward no further (the margin keeps growing
  // up to it); a robot's agent that is silent longer is held where it was last seen.
  double max_extrapolation = 1.0;
  double person_acceleration = 2.0;  // m/s^2, as SafetyOptions::person_acceleration
};

// Whether the safety filter takes a server obstacle for a person: reported moving and not a box.
// A person may start, stop or turn at any time; an obstacle reported still (a box, a person
// standing in a lane, a balloon) is kept clear of like a surface until a report says it moves.
bool taken_for_person(const fleet::ObstacleState& obstacle);

// Builds the objects for one robot; keeps its buffer between steps. Not thread-safe.
class SafetyScene {
 public:
  explicit SafetyScene(const SceneOptions& options = {}) : options_(options) {}

  // The objects for `robot` (at `position`, radius `radius`) at `now`, at most kMaxSafetyObjects
  // (the nearest): `neighbours` (its own entry, if any, is skipped), every obstacle of the server
  // and the static world's objects `statics` (its obstacles and walls, as given).
  std::span<const SafetyObject> build(const std::string& robot, const Eigen::Vector3d& position,
                                      double radius, fleet::TimeNs now,
                                      std::span<const NeighbourState> neighbours,
                                      std::span<const fleet::ObstacleState> obstacles,
                                      std::span<const SafetyObject> statics);

 private:
  void add_neighbour(const NeighbourState& n, const Eigen::Vector3d& position, double radius,
                     fleet::TimeNs now);
  void add_obstacle(const fleet::ObstacleState& o, const Eigen::Vector3d& position, double radius,
                    fleet::TimeNs now);
  double age(fleet::TimeNs stamp, fleet::TimeNs now) const;

  SceneOptions options_;
  std::vector<SafetyObject> objects_;
  std::vector<double> gaps_;
};

// The point of an obstacle's solid nearest to `p` and the distance from it that a body of radius
// `radius` centred at p must keep: for spheres, and cylinders at p's height, the centre or axis
// and radius + the obstacle's; otherwise the nearest surface point and `radius`.
struct NearestPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double clearance = 0;
  bool slides = false;        // a surface point (BarrierGeometry::slides), not a centre or axis
  bool upright_axis = false;  // a cylinder's axis at the robot's height (SafetyObject)
};
NearestPoint nearest_point(const fleet::ObstacleState& obstacle, const Eigen::Vector3d& centre,
                           const Eigen::Vector3d& p, double radius);

}  // namespace lf::control
