#include "planner/planner.hpp"
// placeholder until the search lands
namespace lf::planner {
PlanResult plan(const Instance&, const PlannerOptions&) { return {}; }
}  // namespace lf::planner
