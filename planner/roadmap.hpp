// The coarse roadmap over free space shared by all agents: a lattice whose blocked nodes are
// retracted toward free space, with edges between lattice neighbours whose straight link is clear.
// LF's section "Construction of Agent-Wise and Coarse Roadmap"; agents add their goal on top.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "planner/clearance_field.hpp"
#include "world/point_index.hpp"

namespace lf::planner {

using world::PointIndex;

class Roadmap {
 public:
  struct Edge {
    std::uint32_t to;
    float length;
  };

  Roadmap(const ClearanceField& field, const Workspace& workspace, double spacing);

  double spacing() const { return spacing_; }
  std::size_t size() const { return index_->points().size(); }
  const Vec3& vertex(std::uint32_t v) const { return index_->points()[v]; }
  const PointIndex& index() const { return *index_; }
  // Edges leaving v, as a contiguous range.
  const Edge* edges_begin(std::uint32_t v) const { return edges_.data() + offsets_[v]; }
  const Edge* edges_end(std::uint32_t v) const { return edges_.data() + offsets_[v + 1]; }

 private:
  double spacing_;
  std::unique_ptr<PointIndex> index_;
  std::vector<std::uint32_t> offsets_;  // CSR adjacency
  std::vector<Edge> edges_;
};

// Radius of the neighbourhood N(p, V) for gradients and cost estimates, in lattice steps: enough
// to hold a few vertices around any free point.
constexpr double kNeighbourhoodSteps = 1.5;

// Lattice spacing when the caller sets none: wide enough to stay cheap for large workspaces,
// fine enough to resolve gaps a little wider than one agent.
double default_roadmap_spacing(const Instance& instance);

}  // namespace lf::planner
