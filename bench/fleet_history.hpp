// What the load test reads back from the server's SQLite history after the run, read-only: each
// plan's time and solve time, and the goals reached, within the measured window.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "storage/records.hpp"

namespace lf::bench {

struct PlanTiming {
  storage::TimeMs time_ms = 0;
  double solve_ms = 0;
  std::string status;
};

struct FleetHistory {
  std::vector<PlanTiming> plans;  // oldest first
  long long goals_reached = 0;    // transitions into reached
  long long goals_failed = 0;     // transitions into failed
  long long goals_created = 0;    // goals created
};

// Rows with time in [from_ms, to_ms). Throws storage::StorageError (naming the file) when the
// file cannot be read.
FleetHistory read_fleet_history(const std::filesystem::path& db, storage::TimeMs from_ms,
                                storage::TimeMs to_ms);

}  // namespace lf::bench
