#include "clients/missiond/slot_assignment.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace lf::missions {

std::vector<Vec3> circle_slots(const Vec3& centre, double radius, int count, double phase) {
  std::vector<Vec3> slots;
  for (int k = 0; k < count; ++k) {
    const double angle = phase + 2 * std::numbers::pi * k / count;
    slots.push_back(centre + radius * Vec3(std::cos(angle), std::sin(angle), 0));
  }
  return slots;
}

// The shortest augmenting path form with potentials (O(rows^2 columns)); indices from 1, column
// 0 is the virtual start of each augmentation.
std::vector<int> assign_min_cost(const std::vector<std::vector<double>>& cost) {
  const int rows = static_cast<int>(cost.size());
  if (rows == 0) return {};
  const int columns = static_cast<int>(cost.front().size());
  if (columns < rows) throw std::invalid_argument("assign_min_cost: more rows than columns");
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  std::vector<double> u(rows + 1, 0), v(columns + 1, 0);
  std::vector<int> row_of(columns + 1, 0), way(columns + 1, 0);
  for (int row = 1; row <= rows; ++row) {
    row_of[0] = row;
    int column = 0;
    std::vector<double> least(columns + 1, kInfinity);
    std::vector<bool> used(columns + 1, false);
    do {
      used[column] = true;
      const int current = row_of[column];
      double delta = kInfinity;
      int next = 0;
      for (int j = 1; j <= columns; ++j) {
        if (used[j]) continue;
        const double reduced = cost[current - 1][j - 1] - u[current] - v[j];
        if (reduced < least[j]) {
          least[j] = reduced;
          way[j] = column;
        }
        if (least[j] < delta) {
          delta = least[j];
          next = j;
        }
      }
      for (int j = 0; j <= columns; ++j) {
        if (used[j]) {
          u[row_of[j]] += delta;
          v[j] -= delta;
        } else {
          least[j] -= delta;
        }
      }
      column = next;
    } while (row_of[column] != 0);
    do {
      const int previous = way[column];
      row_of[column] = row_of[previous];
      column = previous;
    } while (column != 0);
  }
  std::vector<int> column_of(rows, -1);
  for (int j = 1; j <= columns; ++j)
    if (row_of[j] != 0) column_of[row_of[j] - 1] = j - 1;
  return column_of;
}

std::vector<int> assign_slots(const std::vector<Vec3>& robots, const std::vector<Vec3>& slots) {
  std::vector<std::vector<double>> cost(robots.size(), std::vector<double>(slots.size()));
  for (std::size_t i = 0; i < robots.size(); ++i)
    for (std::size_t j = 0; j < slots.size(); ++j)
      cost[i][j] = (robots[i] - slots[j]).squaredNorm();
  return assign_min_cost(cost);
}

}  // namespace lf::missions
