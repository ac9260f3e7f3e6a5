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

const std::vector<Candidate>& SuccessorCache::successors(int agent, const Vec3& p) {
  auto& cache = cache_[agent];
  auto found = cache.find(p);
  if (found != cache.end()) return found->second;
  return cache.emplace(p, primitives_.successors(costs_to_go_[agent], p)).first->second;
}

const std::vector<Candidate>& SuccessorCache::escapes(int agent, const Vec3& p) {
  auto& cache = escapes_[agent];
  auto found = cache.find(p);
  if (found != cache.end()) return found->second;
  return cache.emplace(p, primitives_.escapes(costs_to_go_[agent], p)).first->second;
}

double SuccessorCache::estimate(int agent, const Vec3& p) {
  // Staying is always a successor, and it carries the estimate at p itself.
  for (const auto& candidate : successors(agent, p)) {
    if (candidate.position == p) return candidate.cost_to_go;
  }
  return primitives_.estimate(costs_to_go_[agent], p);
}

}  // namespace lf::planner
