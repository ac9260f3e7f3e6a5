#include "planner/evasion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <variant>

#include "planner/moving_obstacles.hpp"

namespace lf::planner {

Vec3 TimedPath::at(double t) const {
  if (waypoints.empty()) return Vec3::Zero();
  const double step = dt > 0 ? (t - first_s) / dt : 0;
  if (step <= 0) return waypoints.front();
  const auto k = static_cast<std::size_t>(std::floor(step));
  if (k + 1 >= waypoints.size()) return waypoints.back();
  return waypoints[k] + (step - static_cast<double>(k)) * (waypoints[k + 1] - waypoints[k]);
}

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// m a hard gap already short of what the settings ask may shrink by (tracking noise).
constexpr double kSlack = 0.005;

int sample_count(const EvasionSettings& settings) {
  if (!(settings.sample_s > 0) || !(settings.horizon_s > 0)) return 1;
  return static_cast<int>(std::ceil(settings.horizon_s / settings.sample_s)) + 1;
}

double sample_time(const EvasionSettings& settings, int k) {
  return std::min(settings.horizon_s, k * settings.sample_s);
}

// A moving obstacle as the reflex sees it: its constant-velocity prediction.
class Predicted {
 public:
  explicit Predicted(const MovingObstacle& moving)
      : moving_(&moving), motion_(predicted_motion(moving)) {}

  const MovingObstacle& moving() const { return *moving_; }
  const PredictedMotion& motion() const { return motion_; }
  Vec3 centre_at(double t) const { return motion_.centre_at(t); }

 private:
  const MovingObstacle* moving_;
  PredictedMotion motion_;
};

std::vector<Predicted> predict(const EvasionProblem& problem) {
  std::vector<Predicted> all;
  for (const MovingObstacle& moving : problem.moving) all.emplace_back(moving);
  return all;
}

// Surface gap between a sphere of `radius` at p and the obstacle at time t.
double gap_at(const Predicted& obstacle, const Vec3& p, double radius, double t) {
  const MovingObstacle& moving = obstacle.moving();
  const PredictedMotion& motion = obstacle.motion();
  if (t > moving.horizon) return kInfinity;
  const Vec3 centre = obstacle.centre_at(t);
  const double reach = moving.predicted_radius(motion.radius, t);
  if (!motion.vertical_cylinder) return (p - centre).norm() - reach - radius;
  const double across = std::hypot(p.x() - centre.x(), p.y() - centre.y()) - reach;
  const double above = std::max(motion.z_min - p.z(), p.z() - motion.z_max);
  if (above <= 0) return across - radius;
  return std::hypot(std::max(0.0, across), above) - radius;
}

struct MovingGap {
  double gap = kInfinity;
  int obstacle = -1;
};

MovingGap nearest_moving(const std::vector<Predicted>& obstacles, const TimedPath& path,
                         double radius, const EvasionSettings& settings) {
  MovingGap nearest;
  for (std::size_t m = 0; m < obstacles.size(); ++m) {
    for (int k = 0; k < sample_count(settings); ++k) {
      const double t = sample_time(settings, k);
      const double gap = gap_at(obstacles[m], path.at(t), radius, t);
      if (gap < nearest.gap) nearest = {gap, static_cast<int>(m)};
    }
  }
  return nearest;
}

// How well a candidate keeps its gaps: the smallest surplus over what the other robots and the
// static world ask (negative: a gap short by that much; a dash must not trade these for a person's
// gap, which may not close as predicted), and the smallest gap to a moving obstacle on its own.
struct Score {
  double hard_surplus = kInfinity;
  double moving_gap = kInfinity;
};

// Where a robot at `from` with `velocity` goes following `path`: its velocity turns towards the
// path's at `acceleration` at most (sampled every sample_s), so the judge sees its momentum.
TimedPath flown(const TimedPath& path, const Vec3& from, const Vec3& velocity,
                const EvasionSettings& settings) {
  if (!(settings.acceleration > 0)) return path;
  TimedPath response{{from}, 0, settings.sample_s};
  Vec3 position = from;
  Vec3 v = velocity.allFinite() ? velocity : Vec3::Zero();
  const double s = settings.sample_s;
  for (int k = 1; k < sample_count(settings); ++k) {
    const double t = sample_time(settings, k - 1);
    const Vec3 wanted = (path.at(t + s) - path.at(t)) / s;
    const Vec3 change = wanted - v;
    const double most = settings.acceleration * s;
    v += change.norm() > most ? change * (most / change.norm()) : change;
    position += v * s;
    response.waypoints.push_back(position);
  }
  return response;
}

class CandidateJudge {
 public:
  CandidateJudge(const EvasionProblem& problem, const std::vector<Predicted>& obstacles,
                 const std::vector<TimedPath>& paths, const EvasionSettings& settings)
      : problem_(problem),
        obstacles_(obstacles),
        paths_(paths),
        settings_(settings),
        radius_(problem.environment->agent_radius) {}

  // What each hard gap of `robot` must keep: what the settings ask, or a little less than it has
  // now where tracking left it closer (else nothing, not even holding, would pass at time 0).
  struct Needs {
    double static_gap = 0;
    std::vector<double> robot_gap;  // by robot
  };
  Needs needs(int robot) const {
    const Vec3& here = problem_.positions[robot];
    Needs needs{std::min(settings_.static_gap, static_gap(here) - kSlack), {}};
    for (const TimedPath& other : paths_)
      needs.robot_gap.push_back(
          std::min(settings_.robot_gap, (here - other.at(0)).norm() - 2 * radius_ - kSlack));
    return needs;
  }

  // The robots `reference` comes closer to than `needs` asks: those a dash would have to push
  // out of its way.
  std::vector<int> blockers(int robot, const TimedPath& reference, const Needs& needs) const {
    const TimedPath candidate =
        flown(reference, problem_.positions[robot], velocity(robot), settings_);
    std::vector<char> blocking(paths_.size(), 0);
    for (int k = 0; k < sample_count(settings_); ++k) {
      const double t = sample_time(settings_, k);
      for (const Vec3& q : {candidate.at(t), reference.at(t)})
        for_each_robot_surplus(robot, q, t, needs, [&](std::size_t j, double surplus) {
          if (surplus < 0) blocking[j] = 1;
        });
    }
    std::vector<int> robots;
    for (std::size_t j = 0; j < blocking.size(); ++j)
      if (blocking[j]) robots.push_back(static_cast<int>(j));
    return robots;
  }

  Score operator()(int robot, const TimedPath& reference, const Needs& needs) const {
    const TimedPath candidate =
        flown(reference, problem_.positions[robot], velocity(robot), settings_);
    Score score;
    for (int k = 0; k < sample_count(settings_); ++k) {
      const double t = sample_time(settings_, k);
      const Vec3 p = candidate.at(t);
      for (const Predicted& obstacle : obstacles_)
        score.moving_gap = std::min(score.moving_gap, gap_at(obstacle, p, radius_, t));
      // The robot flies the reference's way with its momentum, and ends where the reference does.
      for (const Vec3& q : {p, reference.at(t)}) {
        for_each_robot_surplus(robot, q, t, needs, [&](std::size_t, double surplus) {
          score.hard_surplus = std::min(score.hard_surplus, surplus);
        });
        score.hard_surplus = std::min(score.hard_surplus, static_gap(q) - needs.static_gap);
      }
    }
    return score;
  }

 private:
  // f(j, surplus) for every other robot j: how much more than `needs` asks the robot at q keeps
  // from j's path at time t (negative: short by that much).
  template <typename F>
  void for_each_robot_surplus(int robot, const Vec3& q, double t, const Needs& needs, F&& f) const {
    for (std::size_t j = 0; j < paths_.size(); ++j)
      if (static_cast<int>(j) != robot)
        f(j, (q - paths_[j].at(t)).norm() - 2 * radius_ - needs.robot_gap[j]);
  }
  Vec3 velocity(int robot) const {
    return robot < static_cast<int>(problem_.velocities.size()) ? problem_.velocities[robot]
                                                                : Vec3::Zero();
  }
  double static_gap(const Vec3& p) const {
    const Workspace& workspace = problem_.environment->workspace;
    double gap = kInfinity;
    for (int axis = 0; axis < 3; ++axis) {
      if (workspace.min[axis] == workspace.max[axis]) continue;  // planar
      gap = std::min(
          {gap, p[axis] - workspace.min[axis] - radius_, workspace.max[axis] - p[axis] - radius_});
    }
    for (const ObstacleDistance* distance : problem_.static_distances)
      gap = std::min(gap, (*distance)(p, radius_ + settings_.static_gap + 0.1) - radius_);
    return gap;
  }

  const EvasionProblem& problem_;
  const std::vector<Predicted>& obstacles_;
  const std::vector<TimedPath>& paths_;
  const EvasionSettings& settings_;
  double radius_;
};

std::vector<Vec3> dash_directions(const Workspace& workspace, int horizontal) {
  std::vector<Vec3> directions;
  const int count = std::max(4, horizontal);
  for (int i = 0; i < count; ++i) {
    const double angle = 2 * std::numbers::pi * i / count;
    directions.emplace_back(std::cos(angle), std::sin(angle), 0);
  }
  if (!workspace.planar()) {
    directions.emplace_back(0, 0, 1);
    directions.emplace_back(0, 0, -1);
  }
  return directions;
}

// A dash from `from` along `direction` for `duration`, laid on the problem's grid.
TimedPath dash(const EvasionProblem& problem, const Vec3& from, const Vec3& direction, double speed,
               double duration) {
  TimedPath path{{}, problem.grid_first_s, problem.dt};
  const double dt = problem.dt > 0 ? problem.dt : 0.2;
  for (int j = 0;; ++j) {
    const double t = problem.grid_first_s + j * dt;
    path.waypoints.push_back(from + direction * speed * std::clamp(t, 0.0, duration));
    if (t >= duration) break;
  }
  return path;
}

// Hold still, or dash in each direction for each duration, from where the robot is.
std::vector<TimedPath> candidates_from(const EvasionProblem& problem, const Vec3& from,
                                       const std::vector<Vec3>& directions,
                                       const EvasionSettings& settings) {
  std::vector<TimedPath> candidates{TimedPath{{from}, 0, problem.dt}};
  for (const Vec3& direction : directions)
    for (double duration : settings.durations)
      candidates.push_back(dash(problem, from, direction, settings.speed, duration));
  return candidates;
}

// Of the candidates that keep every hard gap, the one that keeps clear_gap from the moving
// obstacles and ends nearest `planned_end`; else the one that keeps the most from them, if more
// than `to_beat`. -1: none.
struct Choice {
  int candidate = -1;
  Score score;
};
Choice choose(const CandidateJudge& judge, int robot, const std::vector<TimedPath>& candidates,
              const CandidateJudge::Needs& needs, const Vec3& planned_end, const Score& to_beat,
              const EvasionSettings& settings) {
  Choice best{-1, to_beat};
  double best_detour = kInfinity;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const Score score = judge(robot, candidates[c], needs);
    if (score.hard_surplus < 0) continue;
    const double detour = (candidates[c].at(settings.horizon_s) - planned_end).norm();
    const bool clear = score.moving_gap >= settings.clear_gap;
    const bool best_clear = best.candidate >= 0 && best.score.moving_gap >= settings.clear_gap;
    const bool better = clear ? (!best_clear || detour < best_detour)
                              : (!best_clear && score.moving_gap > best.score.moving_gap);
    if (better) {
      best = {static_cast<int>(c), score};
      best_detour = detour;
    }
  }
  return best;
}

// A holding candidate laid on the grid, so that it has a step like a dash.
TimedPath on_grid(TimedPath chosen, const EvasionProblem& problem) {
  if (chosen.waypoints.size() == 1) {
    chosen.first_s = problem.grid_first_s;
    chosen.waypoints.push_back(chosen.waypoints.front());
  }
  return chosen;
}

// What dashes are chosen with: the problem, its judge, and every robot's path as the dashes
// chosen so far have changed it.
struct DashSearch {
  const EvasionProblem& problem;
  const EvasionSettings& settings;
  const CandidateJudge& judge;
  const std::vector<Vec3>& directions;
  std::vector<TimedPath>& paths;  // the judge's: by robot, with the dashes chosen so far

  std::vector<TimedPath> candidates(int robot) const {
    return candidates_from(problem, problem.positions[robot], directions, settings);
  }

  // A dash for `robot`, pushed out of another's way, that keeps every hard gap and as much room
  // from the moving obstacles as its path had (or clear_gap); the evasion has no obstacle yet.
  std::optional<Evasion> make_room(int robot, int for_robot) const {
    const CandidateJudge::Needs needs = judge.needs(robot);
    const Score kept = judge(robot, paths[robot], needs);
    Score floor = kept;
    floor.moving_gap = std::min(settings.clear_gap, kept.moving_gap) - 1e-9;
    const std::vector<TimedPath> options = candidates(robot);
    const Choice choice =
        choose(judge, robot, options, needs, paths[robot].at(settings.horizon_s), floor, settings);
    if (choice.candidate < 0) return std::nullopt;
    return Evasion{robot,
                   "",
                   on_grid(options[choice.candidate], problem),
                   kept.moving_gap,
                   choice.score.moving_gap,
                   for_robot};
  }

  // Dashes for `dashing`'s robot and for the robots in its way, when none of its own keeps
  // clear: its candidates that keep the static gap and more than `to_beat` from the moving
  // obstacles, best first (clear ones nearest `planned_end`, then by the room they keep), the
  // first that at most settings.pushes robots block and each of them can make room for
  // (make_room). The first evasion is `dashing` with its dash; `paths` holds them all. None:
  // `paths` is as it was.
  std::vector<Evasion> push_through(const Evasion& dashing, const std::vector<TimedPath>& options,
                                    const CandidateJudge::Needs& needs, const Vec3& planned_end,
                                    const Score& to_beat) {
    const int robot = dashing.robot;
    CandidateJudge::Needs alone = needs;  // the robots left out: they are to make room
    std::fill(alone.robot_gap.begin(), alone.robot_gap.end(), -kInfinity);
    struct Ranked {
      int candidate;
      bool clear;
      double detour, moving_gap;
    };
    std::vector<Ranked> ranked;
    for (std::size_t c = 0; c < options.size(); ++c) {
      const Score score = judge(robot, options[c], alone);
      if (score.hard_surplus < 0 || !(score.moving_gap > to_beat.moving_gap)) continue;
      ranked.push_back({static_cast<int>(c), score.moving_gap >= settings.clear_gap,
                        (options[c].at(settings.horizon_s) - planned_end).norm(),
                        score.moving_gap});
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
      if (a.clear != b.clear) return a.clear;
      return a.clear ? a.detour < b.detour : a.moving_gap > b.moving_gap;
    });
    for (const Ranked& option : ranked) {
      const TimedPath dash = on_grid(options[option.candidate], problem);
      const std::vector<int> in_way = judge.blockers(robot, dash, needs);
      if (in_way.empty() || static_cast<int>(in_way.size()) > settings.pushes) continue;
      const std::vector<TimedPath> before = paths;
      paths[robot] = dash;
      std::vector<Evasion> evasions{dashing};
      evasions.front().path = dash;
      evasions.front().gap_after = option.moving_gap;
      for (int j : in_way) {
        std::optional<Evasion> room = make_room(j, robot);
        if (!room) break;
        room->obstacle = dashing.obstacle;
        paths[j] = room->path;
        evasions.push_back(std::move(*room));
      }
      if (evasions.size() == in_way.size() + 1 && judge(robot, dash, needs).hard_surplus >= 0)
        return evasions;
      paths = before;
    }
    return {};
  }
};

}  // namespace

double moving_gap(const TimedPath& path, double radius, const MovingObstacle& moving,
                  double horizon_s, double sample_s) {
  const Predicted obstacle(moving);
  const EvasionSettings settings{.horizon_s = horizon_s, .sample_s = sample_s};
  double gap = kInfinity;
  for (int k = 0; k < sample_count(settings); ++k) {
    const double t = sample_time(settings, k);
    gap = std::min(gap, gap_at(obstacle, path.at(t), radius, t));
  }
  return gap;
}

std::vector<Evasion> plan_evasions(const EvasionProblem& problem, const EvasionSettings& settings) {
  std::vector<Evasion> evasions;
  if (!problem.environment || problem.moving.empty()) return evasions;
  const std::size_t robots = std::min(problem.paths.size(), problem.positions.size());
  const double radius = problem.environment->agent_radius;
  const std::vector<Predicted> obstacles = predict(problem);

  struct Triggered {
    int robot;
    MovingGap nearest;
  };
  std::vector<Triggered> triggered;
  EvasionSettings trigger_window = settings;
  trigger_window.horizon_s = settings.trigger_horizon_s;
  for (std::size_t i = 0; i < robots; ++i) {
    // The path as planned, not as flown: the agents' references read ahead and turn in time.
    // Judging it with the momentum model below as well set off three to four times as many
    // dashes and more collisions (32 robots, 4 people, 5 Hz, 120 s, seeds 1-5). So did taking a
    // person slower than their usual pace to be turning, anywhere within a t^2 / 2 disc at
    // 1.5 m/s^2 for 0.8 s (1197 dashes against 240, 11 collisions against 0, seed 1), or 0.5 s
    // below 0.4 of their pace (seeds 2, 3: 3 and 3 against 4 and 0, 6-8 % fewer goals).
    const MovingGap nearest = nearest_moving(obstacles, problem.paths[i], radius, trigger_window);
    if (nearest.gap < settings.trigger_gap) triggered.push_back({static_cast<int>(i), nearest});
  }
  std::stable_sort(triggered.begin(), triggered.end(),
                   [](const auto& a, const auto& b) { return a.nearest.gap < b.nearest.gap; });

  std::vector<TimedPath> paths(problem.paths.begin(), problem.paths.begin() + robots);
  const CandidateJudge judge(problem, obstacles, paths, settings);
  const std::vector<Vec3> directions =
      dash_directions(problem.environment->workspace, settings.directions);
  DashSearch search{problem, settings, judge, directions, paths};
  for (const Triggered& trigger : triggered) {
    const int i = trigger.robot;
    const Vec3 planned_end = paths[i].at(settings.horizon_s);
    const CandidateJudge::Needs needs = judge.needs(i);  // the same for every candidate
    const Score kept = judge(i, paths[i], needs);
    const std::vector<TimedPath> candidates = search.candidates(i);
    const Choice best = choose(judge, i, candidates, needs, planned_end, kept, settings);
    const std::string& obstacle = problem.moving[trigger.nearest.obstacle].id;
    const bool clear = best.candidate >= 0 && best.score.moving_gap >= settings.clear_gap;
    // No dash of its own keeps clear: one that other robots' dashes make room for may.
    std::vector<Evasion> chosen;
    if (!clear && settings.pushes > 0)
      chosen = search.push_through({i, obstacle, {}, trigger.nearest.gap, 0}, candidates, needs,
                                   planned_end, best.candidate >= 0 ? best.score : kept);
    if (chosen.empty() && best.candidate >= 0) {
      chosen.push_back({i, obstacle, on_grid(candidates[best.candidate], problem),
                        trigger.nearest.gap, best.score.moving_gap});
      paths[i] = chosen.back().path;
    }
    for (Evasion& evasion : chosen) evasions.push_back(std::move(evasion));
  }
  return evasions;
}

}  // namespace lf::planner
