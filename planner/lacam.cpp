#include "planner/lacam.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "planner/braking_tail.hpp"
#include "world/plan_reference.hpp"

namespace lf::planner {

using world::pieces_clear;
using world::ReferencePiece;

namespace {

// A fallback prefix should cover several replanning periods.
constexpr int kMinPrefixSteps = 10;
// How far ahead an agent resting where it is must be hit to be served first.
// An agent is endangered when a moving obstacle would reach it resting within this many steps
// (and at least this much plan time).
constexpr int kDangerSteps = 5;
constexpr double kDangerSeconds = 1.0;

}  // namespace

Lacam::Lacam(const Instance& instance, SuccessorCache& successors, std::uint64_t seed,
             double duplicate_cell, LacamOptions options)
    : instance_(instance),
      successors_(successors),
      rng_(seed),
      options_(options),
      perturbation_rng_(seed ^ 0x5851f42d4c957f2dull),
      duplicate_cell_(duplicate_cell),
      agents_(static_cast<int>(instance.agents.size())),
      moving_(instance),
      pibt_(instance.workspace, successors.classes(), moving_, options.step_aside_first),
      prefix_depth_cap_(std::max(kMinPrefixSteps, moving_.horizon_steps())) {
  for (int i = 0; i < agents_; ++i) {
    const AgentTask& agent = instance.agents[i];
    root_previous_.push_back(
        successors.dynamics(i).previous_of(agent.start, agent.velocity, instance.step_duration));
  }
}

ConfigKey Lacam::key_of(const std::vector<Vec3>& config, const std::vector<Vec3>& previous,
                        int depth) const {
  if (!successors_.limited()) return make_config_key(config, duplicate_cell_, time_key(depth));
  std::vector<Vec3> both(config);
  both.insert(both.end(), previous.begin(), previous.end());
  return make_config_key(both, duplicate_cell_, time_key(depth));
}

bool Lacam::all_stoppable(const HNode& node) const {
  if (!successors_.limited()) return true;
  const std::vector<Vec3>& previous = previous_of(node);
  for (int i = 0; i < agents_; ++i)
    if (!successors_.dynamics(i).stoppable(previous[i], node.config[i])) return false;
  return true;
}

bool Lacam::can_rest(const HNode& node) const {
  if (!successors_.limited()) return true;
  if (!all_stoppable(node)) return false;
  const std::vector<Vec3>& previous = previous_of(node);
  const AgentClasses& classes = successors_.classes();
  const double near = classes.contact_reach() + 2 * classes.max_step();
  const auto piece = [&](int i) {
    const ReferencePiece whole{previous[i], node.config[i], node.config[i]};
    return node.parent ? whole : whole.later_half();  // the root's earlier half is flown
  };
  for (int i = 0; i < agents_; ++i) {
    const ReferencePiece mine = piece(i);
    for (int j = 0; j < i; ++j) {
      if ((node.config[i] - node.config[j]).norm() > near) continue;
      if (!pieces_apart(classes.body(i), mine, classes.body(j), piece(j))) return false;
    }
  }
  return true;
}

bool Lacam::at_goal(int agent, const Vec3& position) const {
  return (position - instance_.agents[agent].goal).norm() <= instance_.target_radius;
}

bool Lacam::all_at_goals(const std::vector<Vec3>& config) const {
  for (int i = 0; i < agents_; ++i) {
    if (!at_goal(i, config[i])) return false;
  }
  return true;
}

bool Lacam::finished(const HNode& node) const {
  if (!all_at_goals(node.config) || !can_rest(node)) return false;
  if (moving_.empty()) return true;
  return resting_clear(node);
}

HNode* Lacam::make_node(std::vector<Vec3> config, const HNode* parent) {
  auto node = std::make_unique<HNode>();
  node->parent = parent;
  node->depth = parent ? parent->depth + 1 : 0;
  node->cost = parent ? parent->cost + step_cost(parent->config, config) : 0;
  node->priorities.resize(agents_);
  for (int i = 0; i < agents_; ++i) {
    if (!parent) {
      // Initial ties broken by distance to go, scaled into [0, 1).
      const double remaining = (instance_.agents[i].goal - config[i]).norm();
      node->priorities[i] = remaining / (1.0 + remaining);
    } else if (at_goal(i, config[i])) {
      node->priorities[i] = parent->priorities[i] - std::floor(parent->priorities[i]);
    } else {
      node->priorities[i] = parent->priorities[i] + 1;
    }
  }
  node->order.resize(agents_);
  std::iota(node->order.begin(), node->order.end(), 0);
  // Agents a moving obstacle will reach if they stay go first, so that the others make room for
  // their escape (priority inheritance) instead of boxing them in.
  std::vector<char> endangered(agents_, 0);
  if (!moving_.empty() && node->depth < moving_.horizon_steps()) {
    const int danger_steps = moving_.look_ahead_steps(kDangerSteps, kDangerSeconds);
    for (int i = 0; i < agents_; ++i)
      endangered[i] = !moving_.rest_clear(i, config[i], node->depth, node->depth + danger_steps);
  }
  std::stable_sort(node->order.begin(), node->order.end(), [&](int a, int b) {
    if (endangered[a] != endangered[b]) return endangered[a] > endangered[b];
    return node->priorities[a] > node->priorities[b];
  });
  node->config = std::move(config);
  node->search_tree.push_back(LNodeArena::kRoot);
  nodes_.push_back(std::move(node));
  ++stats_.high_level_nodes;
  consider_for_prefix(*nodes_.back());
  return nodes_.back().get();
}

bool Lacam::resting_clear(const HNode& node) const {
  for (int i = 0; i < agents_; ++i) {
    if (!moving_.rest_clear(i, node.config[i], node.depth)) return false;
  }
  return true;
}

bool Lacam::has_trapped_agent(const HNode& node) {
  if (moving_.empty() || node.depth >= moving_.horizon_steps()) return false;
  const std::vector<Vec3>& previous = previous_of(node);
  const auto clear_step = [&](int agent) {
    const Vec3& from = node.config[agent];
    return successors_.any_step(agent, previous[agent], from, [&](const Candidate& c) {
      return moving_.move_clear(agent, from, c.position, node.depth);
    });
  };
  for (int i = 0; i < agents_; ++i) {
    if (!clear_step(i)) return true;
  }
  return false;
}

// Steps from the root until a moving obstacle would reach an agent resting at the node's end
// (the horizon when none would).
int Lacam::clear_until(const HNode& node) const {
  const int horizon = moving_.horizon_steps();
  if (moving_.empty() || node.depth >= horizon) return std::max(horizon, node.depth);
  int until = horizon;
  for (int i = 0; i < agents_ && until > node.depth; ++i)
    until = node.depth + moving_.steps_clear_resting(i, node.config[i], node.depth, until);
  return until;
}

// Best first: an end where the robots may wait for the next plan without a moving obstacle
// reaching them, then depth (up to the cap), then the distance still to go. Among ends where
// they may not, the one where an obstacle arrives latest: the next plan has the most time.
void Lacam::consider_for_prefix(const HNode& node) {
  double remaining = 0;
  for (int i = 0; i < agents_; ++i) remaining += successors_.estimate(i, node.config[i]);
  const int depth = std::min(node.depth, prefix_depth_cap_);
  bool further = true;
  if (best_prefix_ != nullptr) {
    const int best_depth = std::min(best_prefix_->depth, prefix_depth_cap_);
    further = depth > best_depth || (depth == best_depth && remaining < best_prefix_remaining_);
    // Safety is checked only where it could change the choice: it costs a look along the horizon.
    if (!further && best_prefix_safe_) return;
  }
  const int clear = clear_until(node);
  const bool safe = clear >= moving_.horizon_steps();
  if (best_prefix_ != nullptr) {
    if (best_prefix_safe_ && !safe) return;
    if (!best_prefix_safe_ && !safe &&
        (clear < best_prefix_clear_ || (clear == best_prefix_clear_ && !further)))
      return;
  }
  best_prefix_ = &node;
  best_prefix_remaining_ = remaining;
  best_prefix_safe_ = safe;
  best_prefix_clear_ = clear;
}

// An agent resting at its goal costs nothing, as in the sum of costs of the finished paths.
int Lacam::step_cost(const std::vector<Vec3>& from, const std::vector<Vec3>& to) const {
  int cost = 0;
  for (int i = 0; i < agents_; ++i) cost += !(to[i] == from[i] && at_goal(i, from[i]));
  return cost;
}

// Straight-line steps of length d_i to within r_t of each goal: no path arrives sooner.
int Lacam::cost_lower_bound(const std::vector<Vec3>& config) const {
  int bound = 0;
  for (int i = 0; i < agents_; ++i) {
    const double gap = (config[i] - instance_.agents[i].goal).norm() - instance_.target_radius;
    if (gap > 0) bound += static_cast<int>(std::ceil(gap / instance_.step_of(i) - 1e-9));
  }
  return bound;
}

double Lacam::estimated_cost_to_go(const std::vector<Vec3>& config) {
  double total = 0;
  for (int i = 0; i < agents_; ++i) total += successors_.estimate(i, config[i]);
  return total;
}

bool Lacam::generate_successor(const HNode& node, const Pibt::CandidateSource& source,
                               const std::vector<Pibt::Constraint>& constraints,
                               Clock::time_point deadline, std::vector<Vec3>& next) {
  // More ways out for agents a moving obstacle is coming for (PIBT asks only for those).
  const std::vector<Vec3>& previous = previous_of(node);
  const Pibt::CandidateSource escapes = [&](int agent) -> const std::vector<Candidate>& {
    return successors_.escapes(agent, previous[agent], node.config[agent]);
  };
  const Pibt::CandidateSource* escape_source = moving_.empty() ? nullptr : &escapes;
  bool found = pibt_.generate(node.config, source, node.order, constraints, node.depth, next,
                              deadline, nullptr, escape_source, &previous);
  if (options_.monte_carlo_samples <= 1) return found;
  double best = found ? estimated_cost_to_go(next) : std::numeric_limits<double>::infinity();
  for (int sample = 1; sample < options_.monte_carlo_samples; ++sample) {
    if (!pibt_.generate(node.config, source, node.order, constraints, node.depth, sample_, deadline,
                        &perturbation_rng_, escape_source, &previous))
      continue;
    const double estimate = estimated_cost_to_go(sample_);
    if (estimate < best) {
      best = estimate;
      std::swap(next, sample_);
      found = true;
    }
  }
  return found;
}

std::vector<std::vector<Vec3>> Lacam::best_prefix() const {
  std::vector<std::vector<Vec3>> configs;
  for (const HNode* n = best_prefix_; n; n = n->parent) configs.push_back(n->config);
  std::reverse(configs.begin(), configs.end());
  if (!successors_.limited() || configs.empty()) return configs;
  // With inertia the robots cannot stop where the prefix ends: it goes on with every robot
  // braking to rest (PIBT's braking motions checked those pair by pair on the way there). Ends
  // whose braking runs into a moving obstacle are cut back until one does not.
  while (true) {
    std::vector<std::vector<Vec3>> braked = configs;
    if (append_braking(braked) || configs.size() == 1) return braked;
    configs.pop_back();
  }
}

bool Lacam::append_braking(std::vector<std::vector<Vec3>>& configs) const {
  std::vector<Vec3> previous = configs.size() > 1 ? configs[configs.size() - 2] : root_previous_;
  bool clear = true;
  for (int step = 0; step < BrakingMotion::kMaxPoints; ++step) {
    const std::vector<Vec3>& last = configs.back();
    bool stopped = true;
    for (int i = 0; i < agents_; ++i)
      stopped = stopped && successors_.dynamics(i).stoppable(previous[i], last[i]);
    if (stopped) break;
    std::vector<Vec3> next(agents_);
    const int depth = static_cast<int>(configs.size()) - 1;
    for (int i = 0; i < agents_; ++i) {
      next[i] = successors_.dynamics(i).brake(previous[i], last[i]);
      if (!moving_.empty() && !moving_.move_clear(i, last[i], next[i], depth)) clear = false;
    }
    previous = last;
    configs.push_back(std::move(next));
  }
  return clear;
}

void Lacam::expand_search_tree(HNode& node, std::int32_t low) {
  const int depth = low_nodes_.depth(low);
  if (depth >= agents_) return;
  // A search stuck on an infeasible prefix would grow the arena without bound: past the cap it
  // only revisits what it has.
  if (low_nodes_.size() >= kMaxLowLevelNodes) return;
  const int agent = node.order[depth];
  std::vector<Vec3> options;
  for (const auto& candidate : candidates(node, agent)) {
    options.push_back(candidate.position);
  }
  std::shuffle(options.begin(), options.end(), rng_);
  for (const auto& position : options) {
    node.search_tree.push_back(low_nodes_.add(low, agent, position));
    ++stats_.low_level_nodes;
  }
}

// A node whose successor failed goes to the bottom of the open stack: its parent tries another
// way first. Its remaining constraints stay, so it is tried again once the rest is set aside or
// exhausted. Enumerating a dead end's constraints instead (a person walking at robots that cannot
// all get away, which no single agent's trap test shows) holds the search until the deadline
// (docs/planner.md has the measurement).
void Lacam::set_aside(std::vector<HNode*>& open) {
  if (open.size() < 2) return;
  HNode* failed = open.back();
  open.pop_back();
  open.insert(open.begin(), failed);
  ++stats_.set_aside;
}

std::optional<std::vector<std::vector<Vec3>>> Lacam::solve(Clock::time_point deadline,
                                                           Clock::time_point stalled) {
  stalled_ = false;
  std::vector<Vec3> starts;
  for (const auto& agent : instance_.agents) starts.push_back(agent.start);
  HNode* root = make_node(starts, nullptr);
  explored_.emplace(key_of(root->config, root_previous_, 0), root);
  std::vector<HNode*> open{root};
  std::vector<Vec3> next;
  std::vector<Pibt::Constraint> constraints;
  const Pibt::CandidateSource source = [&](int agent) -> const std::vector<Candidate>& {
    return candidates(*open.back(), agent);
  };

  while (!open.empty()) {
    const auto now = Clock::now();
    if (now >= deadline) return std::nullopt;
    if (nodes_.size() == 1 && now >= stalled) {
      stalled_ = true;
      return std::nullopt;
    }
    HNode& node = *open.back();
    if (finished(node)) {
      std::vector<std::vector<Vec3>> configs;
      for (const HNode* n = &node; n; n = n->parent) configs.push_back(n->config);
      std::reverse(configs.begin(), configs.end());
      return configs;
    }
    if (node.search_tree.empty()) {
      open.pop_back();
      continue;
    }
    const std::int32_t low = node.search_tree.front();
    node.search_tree.pop_front();
    expand_search_tree(node, low);
    low_nodes_.constraints(low, constraints);
    if (!generate_successor(node, source, constraints, deadline, next)) {
      if (!node.checked_for_traps) {
        node.checked_for_traps = true;
        if (has_trapped_agent(node)) {
          node.search_tree.clear();
          ++stats_.trapped;
        }
      }
      set_aside(open);
      continue;
    }
    if (options_.cost_bound != std::numeric_limits<int>::max() &&
        node.cost + step_cost(node.config, next) + cost_lower_bound(next) >= options_.cost_bound) {
      ++stats_.pruned;
      continue;
    }
    ConfigKey key = key_of(next, node.config, node.depth + 1);
    auto found = explored_.find(key);
    if (found != explored_.end()) {
      open.push_back(found->second);  // revisit, as LaCAM does, to keep the search complete
      continue;
    }
    HNode* child = make_node(next, &node);
    explored_.emplace(std::move(key), child);
    open.push_back(child);
  }
  return std::nullopt;
}

}  // namespace lf::planner
