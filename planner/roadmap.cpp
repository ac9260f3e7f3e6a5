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
  Vec3 position(int x, int y, int z) const { return origin + step.cwiseProduct(Vec3(x, y, z)); }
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
// Gradient ascent on the clearance, within the cell around `node`, to the middle of a gap: the
// vertex with the most room makes the links through the gap least likely to graze.
std::optional<Vec3> climb_clearance(const ClearanceField& field, Vec3 p, const Vec3& node,
                                    const Vec3& half) {
  double clearance = field.exact_clearance(p);
  double stride = std::max(field.agent_radius() - clearance, half.maxCoeff() / 4);
  const double finest = std::max(1e-3, half.maxCoeff() / 64);
  for (int iteration = 0; iteration < 24 && clearance > 0 && stride >= finest; ++iteration) {
    const Vec3 gradient = field.clearance_gradient(p);
    if (gradient.isZero()) break;
    const Vec3 next =
        field.clamp_to_workspace(p + stride * gradient).cwiseMax(node - half).cwiseMin(node + half);
    const double next_clearance = field.exact_clearance(next, clearance + 2 * stride);
    if (next_clearance > clearance) {
      p = next, clearance = next_clearance;
    } else {
      stride /= 2;  // stepped over the ridge (or into the cell wall)
    }
  }
  if (field.position_roomy(p)) return p;
  return std::nullopt;
}

std::optional<Vec3> retract(const ClearanceField& field, const Vec3& node, const Vec3& step) {
  if (field.position_roomy(node)) return node;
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
  const double by_count =
      planar ? std::sqrt(volume / kTargetVertices) : std::cbrt(volume / kTargetVertices);
  const double by_size = 2 * std::max(instance.agent_radius, instance.travel_distance);
  return std::max(by_size, by_count);
}

namespace {

// Places the lattice's vertices and links them; a blocked link of a stranded moved vertex (one
// that sits in a gap) gets one via point, so that gaps off the lattice's rows are still threaded.
class RoadmapBuilder {
 public:
  static constexpr std::uint32_t kNone = UINT32_MAX;

  RoadmapBuilder(const ClearanceField& field, const Lattice& lattice)
      : field_(field), lattice_(lattice), vertex_of_(lattice.nodes(), kNone) {}

  void place_vertices() {
    for_each_node([&](int x, int y, int z) {
      const Vec3 node = lattice_.position(x, y, z);
      if (auto p = retract(field_, node, lattice_.step)) {
        vertex_of_[lattice_.id(x, y, z)] = add_vertex(*p, *p != node);
      }
    });
  }

  // Undirected links to the 26 (planar: 8) lattice neighbours, each pair once; then via points
  // for the blocked links of moved vertices left with almost no links (those in gaps).
  void connect_neighbours() {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> blocked;
    for_each_node([&](int x, int y, int z) {
      const std::uint32_t from = vertex_of_[lattice_.id(x, y, z)];
      if (from == kNone) return;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const std::uint32_t to = vertex_at(x + dx, y + dy, z + dz);
            if (to == kNone || to <= from) continue;
            if (field_.link_valid(vertices[from], vertices[to])) {
              link(from, to);
            } else if (moved_[from] || moved_[to]) {
              blocked.emplace_back(from, to);
            }
          }
    });
    constexpr std::size_t kFewLinks = 3;
    std::vector<std::size_t> direct_links(vertices.size());
    for (std::size_t v = 0; v < vertices.size(); ++v) direct_links[v] = adjacency[v].size();
    for (const auto& [from, to] : blocked) {
      const bool stranded = (moved_[from] && direct_links[from] < kFewLinks) ||
                            (moved_[to] && direct_links[to] < kFewLinks);
      if (stranded) link_through_via(from, to);
    }
  }

  std::vector<Vec3> vertices;
  std::vector<std::vector<Roadmap::Edge>> adjacency;

 private:
  template <class Visit>
  void for_each_node(Visit&& visit) const {
    for (int z = 0; z < lattice_.count[2]; ++z)
      for (int y = 0; y < lattice_.count[1]; ++y)
        for (int x = 0; x < lattice_.count[0]; ++x) visit(x, y, z);
  }

  std::uint32_t vertex_at(int x, int y, int z) const {
    if (x < 0 || y < 0 || z < 0 || x >= lattice_.count[0] || y >= lattice_.count[1] ||
        z >= lattice_.count[2])
      return kNone;
    return vertex_of_[lattice_.id(x, y, z)];
  }

  std::uint32_t add_vertex(const Vec3& p, bool moved) {
    vertices.push_back(p);
    moved_.push_back(moved);
    adjacency.emplace_back();
    return static_cast<std::uint32_t>(vertices.size() - 1);
  }

  void link(std::uint32_t a, std::uint32_t b) {
    const auto length = static_cast<float>((vertices[a] - vertices[b]).norm());
    adjacency[a].push_back({b, length});
    adjacency[b].push_back({a, length});
  }

  void link_through_via(std::uint32_t from, std::uint32_t to) {
    const Vec3 middle = (vertices[from] + vertices[to]) / 2;
    const auto via = climb_clearance(field_, middle, middle, lattice_.step / 4);
    if (!via || !field_.link_valid(vertices[from], *via) || !field_.link_valid(*via, vertices[to]))
      return;
    const std::uint32_t v = add_vertex(*via, true);
    link(from, v);
    link(v, to);
  }

  const ClearanceField& field_;
  const Lattice& lattice_;
  std::vector<std::uint32_t> vertex_of_;
  std::vector<char> moved_;
};

}  // namespace

Roadmap::Roadmap(const ClearanceField& field, const Workspace& workspace, double spacing)
    : spacing_(spacing) {
  const Lattice lattice = make_lattice(workspace, field.agent_radius(), field.planar(), spacing);
  RoadmapBuilder builder(field, lattice);
  builder.place_vertices();
  builder.connect_neighbours();
  offsets_.reserve(builder.vertices.size() + 1);
  offsets_.push_back(0);
  for (const auto& list : builder.adjacency) {
    edges_.insert(edges_.end(), list.begin(), list.end());
    offsets_.push_back(static_cast<std::uint32_t>(edges_.size()));
  }
  index_ = std::make_unique<PointIndex>(std::move(builder.vertices));
}

}  // namespace lf::planner
