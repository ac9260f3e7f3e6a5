// Instance builders shared by the planner's tests: random arenas, passages, swaps and maps.
// Seeded, so a failing case can be replayed from its name.
#pragma once

#include <octomap/OcTree.h>

#include <memory>
#include <random>
#include <string>

#include "planner/instance.hpp"

namespace lf::test {

using planner::AgentTask;
using planner::BoxObstacle;
using planner::CylinderObstacle;
using planner::Instance;
using planner::Vec2;
using planner::Vec3;

// Not "a" + ...: GCC 12 warns falsely (-Wrestrict) on that operator+.
inline std::string agent_name(int i) {
  return std::string("a").append(std::to_string(100 + i).substr(1));
}

inline Instance empty_instance(Vec3 min, Vec3 max, double r = 0.2, double d = 0.2,
                               double target = 0.1) {
  Instance instance;
  instance.workspace = {min, max};
  instance.agent_radius = r;
  instance.travel_distance = d;
  instance.target_radius = target;
  return instance;
}

// Uniform samples clear of the instance's cylinders and of each other, in the shrunk workspace.
class PositionSampler {
 public:
  PositionSampler(const Instance& instance, std::uint64_t seed) : instance_(instance), rng_(seed) {}

  Vec3 sample(std::vector<Vec3>& taken) {
    const auto& w = instance_.workspace;
    const double r = instance_.agent_radius;
    for (int attempt = 0; attempt < 100000; ++attempt) {
      Vec3 p;
      for (int axis = 0; axis < 3; ++axis) {
        const double lo = w.min[axis] + r, hi = w.max[axis] - r;
        p[axis] = lo < hi ? std::uniform_real_distribution<double>(lo, hi)(rng_) : w.min[axis];
      }
      if (clear(p, taken)) {
        taken.push_back(p);
        return p;
      }
    }
    throw std::runtime_error("no room for another agent");
  }

 private:
  bool clear(const Vec3& p, const std::vector<Vec3>& taken) const {
    const double r = instance_.agent_radius;
    for (const auto& obstacle : instance_.obstacles) {
      if (const auto* c = std::get_if<CylinderObstacle>(&obstacle)) {
        if ((p.head<2>() - c->center).norm() < c->radius + r + 0.02) return false;
      } else if (const auto* b = std::get_if<BoxObstacle>(&obstacle)) {
        if ((b->min - p).cwiseMax(p - b->max).cwiseMax(0.0).norm() < r + 0.02) return false;
      }
    }
    for (const auto& q : taken) {
      if ((p - q).norm() < 2 * r + 0.02) return false;
    }
    return true;
  }

  const Instance& instance_;
  std::mt19937_64 rng_;
};

inline void add_random_agents(Instance& instance, int n, std::uint64_t seed) {
  PositionSampler sampler(instance, seed);
  std::vector<Vec3> starts, goals;
  for (int i = 0; i < n; ++i) {
    const Vec3 start = sampler.sample(starts);
    instance.agents.push_back({agent_name(i), start, sampler.sample(goals)});
  }
}

// The paper's arena: 6 x 6 x 2 m with five full-height poles of radius 0.2 m.
inline Instance random_arena(int n, std::uint64_t seed) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 2));
  std::mt19937_64 rng(seed * 7919 + 1);
  std::uniform_real_distribution<double> coordinate(0.5, 5.5);
  for (int i = 0; i < 5; ++i) {
    instance.obstacles.push_back(
        CylinderObstacle{Vec2(coordinate(rng), coordinate(rng)), 0.2, 0, 2});
  }
  add_random_agents(instance, n, seed);
  return instance;
}

// A planar field of ground robots with boxes and posts.
inline Instance random_planar(int n, std::uint64_t seed) {
  Instance instance = empty_instance(Vec3(0, 0, 0), Vec3(6, 6, 0));
  instance.obstacles.push_back(BoxObstacle{Vec3(1.5, 1.5, -1), Vec3(2.5, 2.0, 1)});
  instance.obstacles.push_back(BoxObstacle{Vec3(3.5, 3.8, -1), Vec3(4.0, 5.0, 1)});
  instance.obstacles.push_back(CylinderObstacle{Vec2(4.5, 1.5), 0.3, -1, 1});
  add_random_agents(instance, n, seed);
  return instance;
}

// An OctoMap with one full-height wall across x = 3, open only through a door.
inline std::shared_ptr<const octomap::OcTree> wall_with_door_map(double door_y0, double door_y1) {
  auto tree = std::make_shared<octomap::OcTree>(0.1);
  for (double y = 0.05; y < 6; y += 0.1) {
    if (y > door_y0 && y < door_y1) continue;
    for (double z = 0.05; z < 2; z += 0.1) {
      tree->updateNode(octomap::point3d(3.05f, static_cast<float>(y), static_cast<float>(z)), true);
    }
  }
  tree->updateInnerOccupancy();
  return tree;
}

}  // namespace lf::test
