// Numeric tolerances of the validator, shared by its checks so that instance and solution checks
// agree on what "touching" means.
#pragma once

namespace lf::planner::validation {

// Equalities and bounds on positions, step lengths and pairwise distances.
inline constexpr double kExactTolerance = 1e-9;
// Clearance from obstacles: a sphere of radius r passes when its distance is >= r - this.
inline constexpr double kClearanceTolerance = 1e-6;

}  // namespace lf::planner::validation
