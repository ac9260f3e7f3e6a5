#include "planner/successor_cache.hpp"

#include <bit>
#include <cstdint>

namespace lf::planner {

std::size_t SuccessorCache::PositionHash::operator()(const Vec3& p) const {
  std::size_t hash = 0;
  for (int axis = 0; axis < 3; ++axis) {
    hash = (hash ^ std::bit_cast<std::uint64_t>(p[axis])) * 0x9e3779b97f4a7c15ull;
  }
  return hash;
}

std::size_t SuccessorCache::MotionHash::operator()(const Motion& m) const {
  const PositionHash position;
  return position(m.previous) * 0x100000001b3ull ^ position(m.here);
}

const std::vector<Candidate>& SuccessorCache::steered(SteeredMap& cache,
                                                      const std::vector<Candidate>& aims, int agent,
                                                      const Vec3& previous, const Vec3& here) {
  const Motion key{previous, here};
  auto found = cache.find(key);
  if (found != cache.end()) return found->second;
  const SteeringInput input{previous, here, goal(agent), estimate(agent, here)};
  return cache
      .emplace(key, steer_candidates(aims, input, classes_.dynamics(agent), classes_.field(agent)))
      .first->second;
}

const std::vector<Candidate>& SuccessorCache::successors(int agent, const Vec3& previous,
                                                         const Vec3& here) {
  if (!limited()) return successors(agent, here);
  const Motion key{previous, here};
  auto found = steered_[agent].find(key);
  if (found != steered_[agent].end()) return found->second;
  // A step of a_max dt^2 from rest gains little on a neighbour unless it points nearly away from
  // it: the primitives' few directions are joined by the fan of escapes.
  std::vector<Candidate> aims = successors(agent, here);
  if ((here - previous).norm() <= 2 * dynamics(agent).max_change) {  // slow: where it heads is open
    const auto& fan = escapes(agent, here);
    aims.insert(aims.end(), fan.begin(), fan.end());
  }
  std::stable_sort(aims.begin(), aims.end(), [](const Candidate& a, const Candidate& b) {
    return a.cost_to_go < b.cost_to_go;
  });
  return steered(steered_[agent], aims, agent, previous, here);
}

const std::vector<Candidate>& SuccessorCache::escapes(int agent, const Vec3& previous,
                                                      const Vec3& here) {
  if (!limited()) return escapes(agent, here);
  const auto& aims = escapes(agent, here);
  return steered(steered_escapes_[agent], aims, agent, previous, here);
}

const std::vector<Candidate>& SuccessorCache::successors(int agent, const Vec3& p) {
  auto& cache = cache_[agent];
  auto found = cache.find(p);
  if (found != cache.end()) return found->second;
  return cache.emplace(p, classes_.primitives(agent).successors(costs_to_go_[agent], p))
      .first->second;
}

const std::vector<Candidate>& SuccessorCache::escapes(int agent, const Vec3& p) {
  auto& cache = escapes_[agent];
  auto found = cache.find(p);
  if (found != cache.end()) return found->second;
  return cache.emplace(p, classes_.primitives(agent).escapes(costs_to_go_[agent], p)).first->second;
}

double SuccessorCache::estimate(int agent, const Vec3& p) {
  // Staying is always a successor, and it carries the estimate at p itself.
  for (const auto& candidate : successors(agent, p)) {
    if (candidate.position == p) return candidate.cost_to_go;
  }
  return classes_.primitives(agent).estimate(costs_to_go_[agent], p);
}

}  // namespace lf::planner
