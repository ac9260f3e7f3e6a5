// Reading and writing fleet and instance files (JSON; docs/instance-format.md) as a Scenario.
// The one reader of the format: lf-agent, lf-sim, lf-missiond and lf-server read fleets here, and
// the planner's instance reader (planner/io/instance_json.hpp) converts what it gives.
// Readers check structure and numbers and name the offending field; geometry is the validator's.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "scenario/scenario.hpp"

namespace lf::scenario {

// A file that cannot be read or does not follow the format. what() is one line naming the
// field, e.g. "agents[3] (cf04).start[2]: expected a finite number, got string \"nan\"".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses the JSON text of a file. A relative "octomap" path is resolved against `base_dir`.
Scenario parse_scenario(std::string_view json_text, const std::filesystem::path& base_dir = {});

// Reads a file; its own directory is the base of a relative "octomap" path. Messages about the
// content are prefixed with the file name: "arena.json: agent_radius: ...".
Scenario read_scenario_file(const std::filesystem::path& file);

struct ScenarioWriteOptions {
  // Written as "octomap" verbatim; required when the scenario has a map, since the map itself
  // lives in its own file (write it with OcTree::writeBinary).
  std::string octomap_file;
};

// JSON that parse_scenario reads back to an equal scenario (numbers round-trip). An absent
// max_acceleration is left out, so the reader's default applies again.
std::string scenario_to_json(const Scenario& scenario, const ScenarioWriteOptions& options = {});

}  // namespace lf::scenario
