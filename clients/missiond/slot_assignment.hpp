// Robots to formation slots: slots evenly spaced on a circle, and the least total squared distance
// assignment (Hungarian method, Kuhn 1955), stable when the formation translates.
#pragma once

#include <vector>

#include "clients/missiond/mission_types.hpp"

namespace lf::missions {

// `count` points on the horizontal circle of `radius` around `centre`, the first at angle
// `phase` (radians from +x), counter-clockwise.
std::vector<Vec3> circle_slots(const Vec3& centre, double radius, int count, double phase = 0);

// For a cost matrix of rows <= columns (cost[row][column]), the column of each row, every column
// used at most once, minimising the sum. Deterministic: ties go to the lower column.
std::vector<int> assign_min_cost(const std::vector<std::vector<double>>& cost);

// assign_min_cost on squared distances from each robot to each slot.
std::vector<int> assign_slots(const std::vector<Vec3>& robots, const std::vector<Vec3>& slots);

}  // namespace lf::missions
