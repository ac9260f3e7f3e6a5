#include "planner/roadmap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace lf::planner {

namespace {

struct Lattice {
  Vec3 origin;
  Vec3 step;  // per axis, so that both workspace faces carry nodes
  std::array<int, 3> count;
  std::size_t nodes() const { return static_cast<std::size_t>(count[0]) * count[1] * count[2]; }
  std::size_t id(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * count[1] + y) * count[0] + x;
  }
  Vec3 position(int x, int y, int z) const {
    return origin + step.cwiseProduct(Vec3(x, y, z));
  }
};

Lattice make_lattice(const Workspace& workspace, double radius, bool planar, double spacing) {
  Lattice lattice;
  lattice.origin = workspace.min.array() + radius;
  const Vec3 extent = (workspace.max - workspace.min).array() - 2 * radius;
  for (int axis = 0; axis < 3; ++axis) {
    const bool flat = extent[axis] <= 0 || (axis == 2 && planar);
    lattice.count[axis] = flat ? 1 : static_cast<int>(std::ceil(extent[axis] / spacing)) + 1;
    lattice.step[axis] = lattice.count[axis] > 1 ? extent[axis] / (lattice.count[axis] - 1) : 0;
    if (flat) lattice.origin[axis] = (workspace.min[axis] + workspace.max[axis]) / 2;
  }
  if (planar) lattice.origin.z() = workspace.min.z();
  return lattice;
}

// Moves a blocked lattice node to a free point of its own cell, preferring the point of largest
// clearance so that vertices in narrow passages settle near the passage's middle.
// Gradient ascent on the clearance, within the cell around `node`, toward the middle of a gap.
std::optional<Vec3> climb_clearance(const ClearanceField& field, Vec3 p, const Vec3& node,
                                    const Vec3& half) {
  double clearance = field.exact_clearance(p);
  const double eps = std::max(1e-3, half.maxCoeff() / 20);
  for (int iteration = 0; iteration < 12 && clearance > 0; ++iteration) {
    if (clearance >= field.agent_radius() + field.endpoint_margin()) break;
    const Vec3 gradient = field.clearance_gradient(p);
    if (gradient.isZero()) break;
    const double stride = std::max(field.agent_radius() - clearance, eps);
    p = field.clamp_to_workspace(p + stride * gradient).cwiseMax(node - half).cwiseMin(node + half);
    clearance = field.exact_clearance(p);
  }
  if (field.position_valid(p)) return p;
  return std::nullopt;
}

std::optional<Vec3> retract(const ClearanceField& field, const Vec3& node, const Vec3& step) {
  if (field.position_valid(node)) return node;
  const Vec3 half = step / 2;
  // First from the node itself, which finds the gap the node sits in; else from the cell's
  // clearest point, for nodes buried inside an obstacle.
  if (auto climbed = climb_clearance(field, field.clamp_to_workspace(node), node, half)) {
    return climbed;
  }
  const auto clearest = field.clearest_node_in(node - half, node + half);
  if (!clearest) return std::nullopt;
  return climb_clearance(field, *clearest, node, half);
}

}  // namespace

double default_roadmap_spacing(const Instance& instance) {
  const Vec3 extent = instance.workspace.max - instance.workspace.min;
  const bool planar = instance.workspace.planar();
  // Cap the vertex count (cost-to-go runs once per agent) at about 2000.
  constexpr double kTargetVertices = 2000;
  const double volume = extent.x() * extent.y() * (planar ? 1.0 : std::max(extent.z(), 1e-3));
  const double by_count = planar ? std::sqrt(volume / kTargetVertices)
                                 : std::cbrt(volume / kTargetVertices);
  const double by_size = 2 * std::max(instance.agent_radius, instance.travel_distance);
  return std::max(by_size, by_count);
}

Roadmap::Roadmap(const ClearanceField& field, const Workspace& workspace, double spacing)
    : spacing_(spacing) {
  const Lattice lattice = make_lattice(workspace, field.agent_radius(), field.planar(), spacing);
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> vertex_of(lattice.nodes(), kNone);
  std::vector<Vec3> vertices;
  for (int z = 0; z < lattice.count[2]; ++z) {
    for (int y = 0; y < lattice.count[1]; ++y) {
      for (int x = 0; x < lattice.count[0]; ++x) {
        if (auto p = retract(field, lattice.position(x, y, z), lattice.step)) {
          vertex_of[lattice.id(x, y, z)] = static_cast<std::uint32_t>(vertices.size());
          vertices.push_back(*p);
        }
      }
    }
  }
  // Undirected edges to the 26 (planar: 8) lattice neighbours, built from each end's half.
  std::vector<std::vector<Edge>> adjacency(vertices.size());
  for (int z = 0; z < lattice.count[2]; ++z) {
    for (int y = 0; y < lattice.count[1]; ++y) {
      for (int x = 0; x < lattice.count[0]; ++x) {
        const std::uint32_t from = vertex_of[lattice.id(x, y, z)];
        if (from == kNone) continue;
        for (int dz = -1; dz <= 1; ++dz) {
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
              const int nx = x + dx, ny = y + dy, nz = z + dz;
              if (nx < 0 || ny < 0 || nz < 0 || nx >= lattice.count[0] ||
                  ny >= lattice.count[1] || nz >= lattice.count[2])
                continue;
              const std::uint32_t to = vertex_of[lattice.id(nx, ny, nz)];
              if (to == kNone || to <= from) continue;
              if (!field.link_valid(vertices[from], vertices[to])) continue;
              const auto length = static_cast<float>((vertices[to] - vertices[from]).norm());
              adjacency[from].push_back({to, length});
              adjacency[to].push_back({from, length});
            }
          }
        }
      }
    }
  }
  offsets_.reserve(vertices.size() + 1);
  offsets_.push_back(0);
  for (const auto& list : adjacency) {
    edges_.insert(edges_.end(), list.begin(), list.end());
    offsets_.push_back(static_cast<std::uint32_t>(edges_.size()));
  }
  index_ = std::make_unique<PointIndex>(std::move(vertices));
}

}  // namespace lf::planner
