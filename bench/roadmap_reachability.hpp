// The benchmarks' reachability test for lf-missiond's goal sampler (SamplerOptions::reachable):
// a goal must connect to a point of free space through the planner's own roadmap. Random poles
// can wall off pockets that no robot could ever reach; lf-missiond itself does not look, so the
// test lives here, beside the benchmarks that need it, and clients/ includes nothing of the
// planner.
#pragma once

#include <functional>

#include "planner/instance.hpp"

namespace lf::bench {

// True for the points the planner's roadmap over `world`'s static obstacles (as PlanningContext
// builds it for roadmap spacing 0) leads to from `reference`: CostToGo::reachable_from, the test
// plan() makes between a start and its goal. The fleet's agents and moving obstacles are dropped.
// The roadmap is built here; copies of the result share it and the cost-to-go it settles lazily.
std::function<bool(const planner::Vec3&)> roadmap_reachable_from(const planner::Instance& world,
                                                                 const planner::Vec3& reference);

}  // namespace lf::bench
