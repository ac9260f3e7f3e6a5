#include "scenario/arena_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace lf::scenario {
namespace {

using world::CylinderObstacle;
using world::Vec2;

// Samples keep this much slack over the hard limits so that rounding in the planner or the
// validator never turns a generated instance into a borderline one.
constexpr double kClearanceMargin = 0.01;

struct Box {
  Vec3 min;
  Vec3 max;
};

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vec3 uniform_point(std::mt19937_64& rng, const Box& box) {
  // A degenerate axis (planar workspace) is pinned rather than sampled: the distribution would
  // be undefined for lo == hi.
  Vec3 point;
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = box.min[axis];
    const double hi = box.max[axis];
    point[axis] = lo < hi ? uniform(rng, lo, hi) : lo;
  }
  return point;
}

// Euclidean distance from a point to a solid vertical cylinder (0 inside it).
double distance_to_cylinder(const Vec3& point, const CylinderObstacle& cylinder) {
  const double radial = std::max((point.head<2>() - cylinder.center).norm() - cylinder.radius, 0.0);
  const double vertical = std::max({cylinder.z_min - point.z(), point.z() - cylinder.z_max, 0.0});
  return std::hypot(radial, vertical);
}

// Distance from a point to the segment a-b, in the plane.
double distance_to_segment(const Vec2& point, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((point - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - point).norm();
}

bool clear_of_poles(const Vec3& point, const std::vector<CylinderObstacle>& poles,
                    double clearance) {
  return std::all_of(poles.begin(), poles.end(), [&](const CylinderObstacle& pole) {
    return distance_to_cylinder(point, pole) >= clearance;
  });
}

// Where an agent's centre can travel, projected on xy: the poles span the full height, so two
// points are connected in 3-D exactly when they are in the plane. Rasterised so that every step
// between neighbouring free cells is provably clear, which makes "connected" sound.
class FreeSpaceGrid {
 public:
  FreeSpaceGrid(const Box& box, const std::vector<CylinderObstacle>& poles, double agent_radius)
      : lo_(box.min.head<2>()), poles_(poles), clearance_(agent_radius) {
    const Vec2 extent = box.max.head<2>() - lo_;
    columns_ = std::max(1, static_cast<int>(extent.x() / kCell));
    rows_ = std::max(1, static_cast<int>(extent.y() / kCell));
    label_.assign(static_cast<std::size_t>(columns_) * rows_, kBlocked);
    mark_free_cells();
    main_label_ = label_components();
  }

  // True when a clear straight segment joins the point to a cell of the largest free region.
  bool in_main_component(const Vec3& point) const {
    const Vec2 p = point.head<2>();
    const int column = static_cast<int>(std::floor((p.x() - lo_.x()) / kCell));
    const int row = static_cast<int>(std::floor((p.y() - lo_.y()) / kCell));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int c = column + dx, r = row + dy;
        if (inside(c, r) && label_[index(c, r)] == main_label_ &&
            segment_clear(p, cell_center(c, r)))
          return true;
      }
    }
    return false;
  }

 private:
  // Cells of 2 cm whose centres keep 1 cm (half a cell) more than the required clearance: every
  // point of a step between neighbouring centres is within half a cell of one of them.
  static constexpr double kCell = 0.02;
  static constexpr double kSlack = kCell / 2;
  static constexpr int kBlocked = -1;
  static constexpr int kUnlabelled = -2;

  bool inside(int column, int row) const {
    return column >= 0 && row >= 0 && column < columns_ && row < rows_;
  }
  std::size_t index(int column, int row) const {
    return static_cast<std::size_t>(row) * columns_ + column;
  }
  Vec2 cell_center(int column, int row) const {
    return lo_ + kCell * Vec2(column + 0.5, row + 0.5);
  }

  bool segment_clear(const Vec2& a, const Vec2& b) const {
    // Both ends lie in the convex box of allowed centres, so only the poles can block.
    return std::all_of(poles_.begin(), poles_.end(), [&](const CylinderObstacle& pole) {
      return distance_to_segment(pole.center, a, b) >= pole.radius + clearance_;
    });
  }

  void mark_free_cells() {
    for (int row = 0; row < rows_; ++row) {
      for (int column = 0; column < columns_; ++column) {
        const Vec2 center = cell_center(column, row);
        const bool free =
            std::all_of(poles_.begin(), poles_.end(), [&](const CylinderObstacle& pole) {
              return (center - pole.center).norm() >= pole.radius + clearance_ + kSlack;
            });
        if (free) label_[index(column, row)] = kUnlabelled;
      }
    }
  }

  // Labels the 4-connected free regions; returns the label of the largest.
  int label_components() {
    int next_label = 0, largest_label = kBlocked;
    std::size_t largest_size = 0;
    for (int row = 0; row < rows_; ++row) {
      for (int column = 0; column < columns_; ++column) {
        if (label_[index(column, row)] != kUnlabelled) continue;
        const std::size_t size = flood(column, row, next_label);
        if (size > largest_size) {
          largest_size = size;
          largest_label = next_label;
        }
        ++next_label;
      }
    }
    return largest_label;
  }

  std::size_t flood(int column, int row, int label) {
    std::size_t size = 0;
    std::vector<std::pair<int, int>> frontier{{column, row}};
    label_[index(column, row)] = label;
    while (!frontier.empty()) {
      const auto [c, r] = frontier.back();
      frontier.pop_back();
      ++size;
      for (const auto& [dc, dr] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        if (!inside(c + dc, r + dr) || label_[index(c + dc, r + dr)] != kUnlabelled) continue;
        label_[index(c + dc, r + dr)] = label;
        frontier.emplace_back(c + dc, r + dr);
      }
    }
    return size;
  }

  Vec2 lo_;
  const std::vector<CylinderObstacle>& poles_;
  double clearance_;
  int columns_ = 0, rows_ = 0;
  std::vector<int> label_;  // region per cell, or kBlocked
  int main_label_ = kBlocked;
};

std::vector<CylinderObstacle> sample_poles(std::mt19937_64& rng, const ArenaSpec& spec) {
  std::vector<CylinderObstacle> poles;
  poles.reserve(spec.poles);
  for (int i = 0; i < spec.poles; ++i) {
    CylinderObstacle pole;
    // Whole pole inside the workspace; poles may overlap, as in the paper's arena.
    pole.center = Vec2(uniform(rng, spec.pole_radius, spec.size.x() - spec.pole_radius),
                       uniform(rng, spec.pole_radius, spec.size.y() - spec.pole_radius));
    pole.radius = spec.pole_radius;
    pole.z_min = 0;
    pole.z_max = spec.size.z();
    poles.push_back(pole);
  }
  return poles;
}

// One robot to place: its body, where its centre may be, and its region of free space.
struct Placement {
  world::RobotBody body;
  Box box;
  const FreeSpaceGrid* free_space = nullptr;  // null: any region
};

// Draws one point per robot in its box, each clear of the poles by its radius, of the points
// drawn before it by their bodies and, given its free space, in its main region; empty when one
// of them exhausts the try budget.
std::optional<std::vector<Vec3>> sample_separated_points(
    std::mt19937_64& rng, const ArenaSpec& spec, const std::vector<Placement>& robots,
    const std::vector<CylinderObstacle>& poles) {
  std::vector<Vec3> points;
  points.reserve(robots.size());
  const auto clear_of_placed = [&](std::size_t i, const Vec3& candidate) {
    for (std::size_t j = 0; j < points.size(); ++j)
      if (!world::bodies_apart(robots[i].body, candidate, robots[j].body, points[j],
                               kClearanceMargin))
        return false;
    return true;
  };
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Placement& robot = robots[i];
    bool placed = false;
    for (int attempt = 0; attempt < spec.max_tries_per_point && !placed; ++attempt) {
      const Vec3 candidate = uniform_point(rng, robot.box);
      if (clear_of_poles(candidate, poles, robot.body.radius + kClearanceMargin) &&
          clear_of_placed(i, candidate) &&
          (robot.free_space == nullptr || robot.free_space->in_main_component(candidate))) {
        points.push_back(candidate);
        placed = true;
      }
    }
    if (!placed) return std::nullopt;
  }
  return points;
}

// The region where a robot's centre keeps its whole body inside the workspace: a ground robot's
// in its plane.
Box center_box(const ArenaSpec& spec, double radius, std::optional<double> plane = {}) {
  const Vec3 inset = Vec3::Constant(radius);
  Box box{inset, spec.size - inset};
  if (spec.size.z() == 0) box.min.z() = box.max.z() = 0;  // planar: only x and y are inset
  if (plane) box.min.z() = box.max.z() = *plane;
  return box;
}
Box agent_center_box(const ArenaSpec& spec) {
  return center_box(spec, spec.agent_radius);
}

std::string check_groups(const ArenaSpec& spec) {
  if (spec.groups.empty()) return {};
  int total = 0;
  for (const RobotGroup& group : spec.groups) {
    total += group.count;
    const bool ground = group.kind == world::RobotKind::ground;
    if (group.count < 0) return "negative robot count in a group";
    if (!(group.radius > 0) || !(group.max_speed >= 0)) return "a group's radius must be positive";
    if (!ground && spec.size.z() == 0) return "a planar arena holds ground robots only";
    if (ground && (group.z < 0 || group.z > spec.size.z() || group.height < group.z))
      return "a ground group's plane must lie in the arena, below its height";
    const Box box = center_box(spec, group.radius, ground ? std::optional(group.z) : std::nullopt);
    if (!(box.min.array() <= box.max.array()).all()) return "workspace is smaller than one robot";
  }
  if (total != spec.agents) return "the groups' robots do not add up to the agent count";
  return {};
}

std::string check_spec(const ArenaSpec& spec) {
  const Box box = agent_center_box(spec);
  if (spec.agents < 0 || spec.poles < 0) return "negative agent or pole count";
  if (!(spec.agent_radius > 0 && spec.target_radius > 0 && spec.travel_distance > 0))
    return "agent radius, target radius and travel distance must be positive";
  if (!(box.min.array() <= box.max.array()).all()) return "workspace is smaller than one agent";
  if (spec.poles > 0 &&
      (spec.size.x() < 2 * spec.pole_radius || spec.size.y() < 2 * spec.pole_radius))
    return "workspace is narrower than one pole";
  return check_groups(spec);
}

Scenario assemble_scenario(const ArenaSpec& spec, const std::vector<CylinderObstacle>& poles,
                           const std::vector<Vec3>& starts, const std::vector<Vec3>& goals) {
  Scenario instance;
  instance.workspace.min = Vec3::Zero();
  instance.workspace.max = spec.size;
  instance.obstacles.assign(poles.begin(), poles.end());
  instance.agent_radius = spec.agent_radius;
  instance.target_radius = spec.target_radius;
  instance.travel_distance = spec.travel_distance;
  instance.agents.reserve(spec.agents);
  for (int i = 0; i < spec.agents; ++i)
    instance.agents.push_back({agent_id(i), starts[i], goals[i]});
  std::size_t i = 0;
  for (const RobotGroup& group : spec.groups) {
    for (int k = 0; k < group.count; ++k, ++i) {
      Scenario::Agent& agent = instance.agents[i];
      agent.radius = group.radius;
      if (group.max_speed > 0) agent.max_speed = group.max_speed;
      agent.kind = group.kind;
      if (group.kind == world::RobotKind::ground) agent.height = group.height;
    }
  }
  instance.max_acceleration = 0;  // kinematic steps, as the planner benchmark's arenas have
  return instance;
}

}  // namespace

GeneratedArena sample_arena(const ArenaSpec& spec, std::uint64_t seed) {
  if (std::string problem = check_spec(spec); !problem.empty()) return {std::nullopt, problem};

  std::mt19937_64 rng(seed);
  const std::vector<CylinderObstacle> poles = sample_poles(rng, spec);
  // One region of free space per radius: where a robot of that size can go.
  std::map<double, FreeSpaceGrid> free_spaces;
  const auto region_for = [&](double radius) -> const FreeSpaceGrid* {
    if (!spec.require_connected) return nullptr;
    auto found = free_spaces.find(radius);
    if (found == free_spaces.end())
      found = free_spaces.try_emplace(radius, center_box(spec, radius), poles, radius).first;
    return &found->second;
  };
  std::vector<Placement> robots;
  if (spec.groups.empty()) {
    const auto kind = spec.size.z() == 0 ? world::RobotKind::ground : world::RobotKind::multirotor;
    robots.assign(
        spec.agents,
        {{kind, spec.agent_radius, 0}, agent_center_box(spec), region_for(spec.agent_radius)});
  }
  for (const RobotGroup& group : spec.groups) {
    const bool ground = group.kind == world::RobotKind::ground;
    const Box box = center_box(spec, group.radius, ground ? std::optional(group.z) : std::nullopt);
    robots.insert(robots.end(), group.count,
                  {{group.kind, group.radius, group.height}, box, region_for(group.radius)});
  }
  const auto starts = sample_separated_points(rng, spec, robots, poles);
  if (!starts) return {std::nullopt, "could not place all starts clear of poles and each other"};
  const auto goals = sample_separated_points(rng, spec, robots, poles);
  if (!goals) return {std::nullopt, "could not place all goals clear of poles and each other"};

  return {assemble_scenario(spec, poles, *starts, *goals), {}};
}

std::uint64_t instance_seed(std::string_view suite, int agents, int index) {
  // FNV-1a over the suite name, then splitmix64 finalisation per integer: portable, unlike
  // std::hash, whose values are implementation-defined.
  const auto splitmix64 = [](std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
  };
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : suite) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  hash = splitmix64(hash ^ static_cast<std::uint64_t>(agents));
  hash = splitmix64(hash ^ static_cast<std::uint64_t>(index));
  return hash;
}

std::string agent_id(int index) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "a%03d", index);
  return buffer;
}

}  // namespace lf::scenario
