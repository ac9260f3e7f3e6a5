// Target following, as in the LF paper's ground-robot demonstration: robots hold slots evenly
// spaced on a circle around a moving target, re-sent when it has moved, each on its nearest slot.
// The target is a reported obstacle the mission observes (a robot lf-sim moves and reports, as
// the paper's box-wearing robot), or else a virtual one on a figure-eight.
#pragma once

#include <optional>
#include <string>

#include "clients/missiond/mission.hpp"
#include "clients/missiond/target_path.hpp"

namespace lf::missions {

struct FollowSettings {
  double radius = 1.0;            // of the formation circle, m
  double speed = 0.3;             // of the target, m/s
  double resend_distance = 0.25;  // re-send the slots once the target moved this far, m
  std::string target;             // a reported obstacle's id; empty: the virtual target
  double lead_s = 1.2;            // an observed target: slots round where it will be this ahead
};

class FollowMission : public Mission {
 public:
  FollowMission(const std::vector<std::string>& robots, GoalBookSettings settings,
                GoalSampler sampler, FollowSettings follow);
  const char* name() const override { return "follow"; }
  // The followed obstacle's centre and velocity as reported (other ids are ignored).
  void observe_obstacle(const std::string& id, const Vec3& centre, const Vec3& velocity) override;

  // Where the target is `elapsed` seconds after the start.
  Vec3 target_at(Seconds elapsed) const { return path_.at(elapsed); }
  const TargetPath& path() const { return path_; }
  // The formation's slots around `target`, one per mission robot.
  std::vector<Vec3> slots_around(const Vec3& target) const;
  // Where the target was when the slots were last sent.
  std::optional<Vec3> last_target() const { return last_target_; }

 protected:
  std::vector<GoalOrder> choose(Seconds now, std::vector<GoalOrder> chosen) override;

 private:
  bool due(const Vec3& target, Seconds now) const;
  // Where the slots go round now: the observed target led by lead_s, or the virtual one.
  std::optional<Vec3> target_now(Seconds now) const;

  FollowSettings follow_;
  TargetPath path_;
  std::optional<Vec3> last_target_;
  std::optional<Vec3> observed_, observed_velocity_;
};

}  // namespace lf::missions
