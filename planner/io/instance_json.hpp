// Reading and writing LF's instance and solution files (JSON; see docs/instance-format.md) for the
// planner. Instances are read and written by scenario/scenario_file.hpp, the format's one reader,
// and converted (instance_scenario.hpp); solutions are the planner's own and read here. Readers
// check structure and numbers and name the offending field; geometry is the validator's.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "base/text_file.hpp"
#include "planner/instance.hpp"
#include "planner/planner.hpp"

namespace lf::planner {

// A file that cannot be read or does not follow the format. what() is one line naming the
// field, e.g. "agents[3] (cf04).start[2]: expected a finite number, got string \"nan\"".
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InstanceError : public FormatError {
 public:
  using FormatError::FormatError;
};

class SolutionError : public FormatError {
 public:
  using FormatError::FormatError;
};

// Parses instance JSON text. A relative "octomap" path is resolved against `base_dir`.
Instance parse_instance(std::string_view json_text, const std::filesystem::path& base_dir = {});

// Reads an instance file; its own directory is the base of a relative "octomap" path. Messages
// about the content are prefixed with the file name: "arena.json: agent_radius: ...".
Instance read_instance_file(const std::filesystem::path& file);

struct InstanceWriteOptions {
  // Written as "octomap" verbatim; required when the instance has a map, since the map itself
  // lives in its own file (write it with OcTree::writeBinary).
  std::string octomap_file;
};

// Instance JSON that parse_instance reads back to an equal instance (numbers round-trip).
std::string instance_to_json(const Instance& instance, const InstanceWriteOptions& options = {});
void write_instance_file(const Instance& instance, const std::filesystem::path& file,
                         const InstanceWriteOptions& options = {});

// A solution file as written by solution_to_json: metrics are absent when unsolved.
struct Solution {
  bool solved = false;
  std::size_t agents = 0;
  std::optional<double> time_to_first_ms;
  std::optional<double> elapsed_ms;
  std::optional<int> soc;
  std::optional<int> makespan;
  std::vector<std::string> ids;  // ids[i] belongs to paths[i]
  std::vector<Path> paths;       // one per agent in instance order when solved, else empty
};

// {"status": "solved"|"unsolved", "agents", "time_to_first_ms", "elapsed_ms", "soc", "makespan",
// then extras (preprocess_ms, soc_lower_bound, node counts) and "paths": [{"id", "path"}...]}.
// A solved result must hold one path per agent (std::invalid_argument otherwise).
std::string solution_to_json(const Instance& instance, const PlanResult& result);

Solution parse_solution(std::string_view json_text);
Solution read_solution_file(const std::filesystem::path& file);

// Writes text to a file, replacing it (base/text_file.hpp).
using base::write_text_file;

}  // namespace lf::planner
