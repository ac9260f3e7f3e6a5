#include "planner/clearance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/distance_transform.hpp"

namespace lf::planner {

namespace {

// Fine enough that a passable gap (wider than 2r) spans 4 grid steps, coarse enough to build in
// about a millisecond: half of r, and never more than about 4 million nodes. Not finer for short
// steps: the slow, large robots of a mixed fleet then cost as much as their size, not 5 times.
double field_spacing(const Instance& instance) {
  const Vec3 extent = instance.workspace.max - instance.workspace.min;
  double spacing = std::max(0.02, instance.agent_radius / 2);
  const double volume = extent.x() * extent.y() * std::max(extent.z(), spacing);
  constexpr double max_nodes = 4e6;
  return std::max(spacing, std::cbrt(volume / max_nodes));
}

double clearance_cap(const Instance& instance) {
  // The largest clearance any check asks about: r plus half a step, plus the field's rounding.
  return instance.agent_radius + instance.travel_distance + 2 * field_spacing(instance);
}

int node_count(double extent, double spacing) {
  return std::max(1, static_cast<int>(std::ceil(extent / spacing)) + 1);
}

}  // namespace

ClearanceField::ClearanceField(const Instance& instance, double sight_range)
    : radius_(instance.agent_radius),
      endpoint_margin_(std::min(0.01, 0.05 * instance.agent_radius)),
      planar_(instance.workspace.planar()),
      lower_(instance.workspace.min.array() + instance.agent_radius),
      upper_(instance.workspace.max.array() - instance.agent_radius),
      origin_(instance.workspace.min),
      spacing_(field_spacing(instance)),
      field_cap_(std::max(clearance_cap(instance), instance.agent_radius + sight_range + spacing_)),
      exact_(instance.workspace, instance.obstacles, instance.octomap.get(),
             clearance_cap(instance)) {
  const Vec3 extent = instance.workspace.max - instance.workspace.min;
  nx_ = node_count(extent.x(), spacing_);
  ny_ = node_count(extent.y(), spacing_);
  nz_ = planar_ ? 1 : node_count(extent.z(), spacing_);
  lower_bounds_.assign(static_cast<std::size_t>(nx_) * ny_ * nz_, static_cast<float>(field_cap_));
  const double reach = field_cap_ + spacing_;
  for (std::size_t i = 0; i < exact_.primitive_count(); ++i) {
    fill_near(exact_.bounds()[i], reach, [&](const Vec3& node) {
      return std::visit([&](const auto& shape) { return distance_to(shape, node); },
                        instance.obstacles[i]);
    });
  }
  fill_from_map_leaves();
}

void ClearanceField::store_lower_bound(std::size_t node, double distance) {
  // Rounded down to float so the stored value never exceeds the true distance.
  float& stored = lower_bounds_[node];
  stored = std::min(stored, std::nextafter(static_cast<float>(std::max(distance, 0.0)), 0.0f));
}

// Calls visit(index, position) for every grid node within `reach` of the box's sides.
template <class Visit>
void ClearanceField::for_each_node_near(const ObstacleDistance::Bounds& bounds, double reach,
                                        Visit&& visit) const {
  auto first = [&](double v, int axis) {
    return std::max(0, static_cast<int>(std::floor((v - reach - origin_[axis]) / spacing_)));
  };
  auto last = [&](double v, int axis, int count) {
    return std::min(count - 1, static_cast<int>(std::ceil((v + reach - origin_[axis]) / spacing_)));
  };
  const int z0 = planar_ ? 0 : first(bounds.min.z(), 2);
  const int z1 = planar_ ? 0 : last(bounds.max.z(), 2, nz_);
  for (int iz = z0; iz <= z1; ++iz) {
    for (int iy = first(bounds.min.y(), 1); iy <= last(bounds.max.y(), 1, ny_); ++iy) {
      for (int ix = first(bounds.min.x(), 0); ix <= last(bounds.max.x(), 0, nx_); ++ix) {
        visit(node_index(ix, iy, iz), origin_ + spacing_ * Vec3(ix, iy, iz));
      }
    }
  }
}

template <class Distance>
void ClearanceField::fill_near(const ObstacleDistance::Bounds& bounds, double reach,
                               Distance&& distance) {
  for_each_node_near(bounds, reach, [&](std::size_t index, const Vec3& node) {
    store_lower_bound(index, distance(node));
  });
}

// Maps have thousands of leaves, too many to stamp one by one out to the sight range. Instead,
// every node within half a cell diagonal of a leaf becomes a source of a distance transform;
// since every solid point has such a node, the transform overestimates by at most that much.
void ClearanceField::fill_from_map_leaves() {
  const auto& bounds = exact_.bounds();
  const std::size_t first_leaf = exact_.primitive_count();
  if (bounds.size() == first_leaf) return;
  const double reach = field_cap_ + spacing_;
  if (planar_) {  // one layer: stamping is cheap, and the transform would miss leaves off-plane
    for (std::size_t i = first_leaf; i < bounds.size(); ++i) {
      const BoxObstacle leaf{bounds[i].min, bounds[i].max};
      fill_near(bounds[i], reach, [&](const Vec3& node) { return distance_to(leaf, node); });
    }
    return;
  }
  const double half_diagonal = spacing_ * std::sqrt(3.0) / 2;
  std::vector<float> grid(lower_bounds_.size(), std::numeric_limits<float>::infinity());
  for (std::size_t i = first_leaf; i < bounds.size(); ++i) {
    const BoxObstacle leaf{bounds[i].min, bounds[i].max};
    for_each_node_near(bounds[i], half_diagonal, [&](std::size_t index, const Vec3& node) {
      if (distance_to(leaf, node) <= half_diagonal) grid[index] = 0;
    });
  }
  squared_distance_transform(grid, {nx_, ny_, nz_});
  for (std::size_t node = 0; node < grid.size(); ++node) {
    if (std::isfinite(grid[node])) {
      store_lower_bound(node,
                        std::sqrt(static_cast<double>(grid[node])) * spacing_ - half_diagonal);
    }
  }
}

bool ClearanceField::inside_workspace(const Vec3& p) const {
  if (planar_) {
    return p.x() >= lower_.x() && p.x() <= upper_.x() && p.y() >= lower_.y() &&
           p.y() <= upper_.y() && p.z() == origin_.z();
  }
  return (p.array() >= lower_.array()).all() && (p.array() <= upper_.array()).all();
}

double ClearanceField::clearance_lower_bound(const Vec3& p) const {
  const Vec3 scaled = (p - origin_) / spacing_;
  const int ix = std::clamp(static_cast<int>(std::lround(scaled.x())), 0, nx_ - 1);
  const int iy = std::clamp(static_cast<int>(std::lround(scaled.y())), 0, ny_ - 1);
  const int iz = std::clamp(static_cast<int>(std::lround(scaled.z())), 0, nz_ - 1);
  const Vec3 node = origin_ + spacing_ * Vec3(ix, iy, iz);
  // The distance function is 1-Lipschitz: moving from the node to p loses at most |p - node|.
  return lower_bounds_[node_index(ix, iy, iz)] - (p - node).norm();
}

std::optional<Vec3> ClearanceField::clearest_node_in(const Vec3& lo, const Vec3& hi) const {
  const Vec3 from = ((lo.cwiseMax(lower_) - origin_) / spacing_).array().ceil();
  const Vec3 to = ((hi.cwiseMin(upper_) - origin_) / spacing_).array().floor();
  std::optional<Vec3> best;
  float best_value = -1;
  const int z0 = planar_ ? 0 : static_cast<int>(from.z()),
            z1 = planar_ ? 0 : static_cast<int>(to.z());
  for (int iz = std::max(z0, 0); iz <= std::min(z1, nz_ - 1); ++iz) {
    for (int iy = std::max(static_cast<int>(from.y()), 0);
         iy <= std::min(static_cast<int>(to.y()), ny_ - 1); ++iy) {
      for (int ix = std::max(static_cast<int>(from.x()), 0);
           ix <= std::min(static_cast<int>(to.x()), nx_ - 1); ++ix) {
        const float value = lower_bounds_[node_index(ix, iy, iz)];
        if (value > best_value) {
          best_value = value;
          best = origin_ + spacing_ * Vec3(ix, iy, iz);
        }
      }
    }
  }
  return best;
}

Vec3 ClearanceField::clearance_gradient(const Vec3& p) const {
  const double eps = spacing_ / 8;
  // Within eps of p the clearance changes by at most eps (it is 1-Lipschitz), so the exact
  // queries can stop looking beyond that.
  const double enough = exact_clearance(p) + 2 * eps;
  Vec3 gradient = Vec3::Zero();
  for (int axis = 0; axis < (planar_ ? 2 : 3); ++axis) {
    const Vec3 offset = eps * Vec3::Unit(axis);
    gradient[axis] = exact_clearance(p + offset, enough) - exact_clearance(p - offset, enough);
  }
  const double norm = gradient.norm();
  return norm > 1e-12 ? Vec3(gradient / norm) : Vec3::Zero();
}

bool ClearanceField::segment_clear(const Vec3& a, const Vec3& b, double radius, int depth) const {
  const Vec3 middle = (a + b) / 2;
  const double half = (b - a).norm() / 2;
  // Every point of the segment lies within `half` of its middle.
  if (clearance_lower_bound(middle) - half >= radius) return true;
  const double clearance = exact_clearance(middle, radius + half);
  if (clearance < radius) return false;
  if (clearance - half >= radius) return true;
  constexpr double kGrazing = 1e-4;
  constexpr int kMaxDepth = 24;
  if (half < kGrazing || depth >= kMaxDepth) return false;  // too close to call: reject
  return segment_clear(a, middle, radius, depth + 1) && segment_clear(middle, b, radius, depth + 1);
}

}  // namespace lf::planner
