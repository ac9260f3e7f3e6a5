#include "planner/io/instance_json.hpp"

#include "base/json_format.hpp"
#include "planner/io/instance_scenario.hpp"
#include "planner/metrics.hpp"
#include "scenario/file_fields.hpp"
#include "scenario/scenario_file.hpp"

namespace lf::planner {
namespace {

using base::ordered_json;
using scenario::detail::describe;
using scenario::detail::element;
using scenario::detail::fail;
using scenario::detail::FieldError;
using scenario::detail::finite_number;
using scenario::detail::fixed_vector;
using scenario::detail::json;
using scenario::detail::member;
using scenario::detail::required;

ordered_json to_json(const Vec3& v) {
  return ordered_json::array({v.x(), v.y(), v.z()});
}

// ---- Solutions ----

ordered_json path_to_json(const Path& path) {
  ordered_json points = ordered_json::array();
  for (const Vec3& point : path) points.push_back(to_json(point));
  return points;
}

ordered_json paths_to_json(const Instance& instance, const PlanResult& result) {
  ordered_json paths = ordered_json::array();
  if (result.status != PlanStatus::solved) return paths;
  if (result.paths.size() != instance.agents.size()) {
    throw std::invalid_argument("solution_to_json: " + std::to_string(result.paths.size()) +
                                " paths for " + std::to_string(instance.agents.size()) + " agents");
  }
  for (std::size_t i = 0; i < result.paths.size(); ++i) {
    paths.push_back({{"id", instance.agents[i].id}, {"path", path_to_json(result.paths[i])}});
  }
  return paths;
}

std::optional<double> optional_number(const json& document, std::string_view key) {
  const json* value = scenario::detail::optional(document, key);
  if (value == nullptr) return std::nullopt;
  return finite_number(*value, std::string(key));
}

std::optional<int> optional_count(const json& document, std::string_view key) {
  const json* value = scenario::detail::optional(document, key);
  if (value == nullptr) return std::nullopt;
  return static_cast<int>(scenario::detail::non_negative_integer(*value, std::string(key)));
}

bool parse_status(const json& value) {
  if (value == "solved") return true;
  if (value == "unsolved") return false;
  fail("status", "expected \"solved\" or \"unsolved\", got " + scenario::detail::describe(value));
}

void parse_solution_paths(const json& value, Solution& solution) {
  const json& array = scenario::detail::require_array(value, "paths");
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string where = element("paths", i);
    scenario::detail::require_object(array[i], where);
    const std::string id =
        scenario::detail::non_empty_string(required(array[i], "id", where), member(where, "id"));
    const std::string labelled = base::fields::labelled(where, id);
    const json& points = scenario::detail::require_array(required(array[i], "path", labelled),
                                                         member(labelled, "path"));
    Path path;
    path.reserve(points.size());
    for (std::size_t t = 0; t < points.size(); ++t) {
      path.push_back(fixed_vector<3>(points[t], element(member(labelled, "path"), t)));
    }
    solution.ids.push_back(id);
    solution.paths.push_back(std::move(path));
  }
}

Solution parse_solution_document(const json& document) {
  scenario::detail::require_object(document, "solution");
  Solution solution;
  solution.solved = parse_status(required(document, "status", ""));
  solution.agents =
      scenario::detail::non_negative_integer(required(document, "agents", ""), "agents");
  solution.time_to_first_ms = optional_number(document, "time_to_first_ms");
  solution.elapsed_ms = optional_number(document, "elapsed_ms");
  solution.soc = optional_count(document, "soc");
  solution.makespan = optional_count(document, "makespan");
  parse_solution_paths(required(document, "paths", ""), solution);
  if (solution.solved && solution.paths.size() != solution.agents) {
    fail("paths", "expected " + std::to_string(solution.agents) + " entries (one per agent), got " +
                      std::to_string(solution.paths.size()));
  }
  return solution;
}

// Runs a reader, turning field errors into the public error type, prefixed for files.
template <class Error, class Read>
auto rethrow_as(const std::string& prefix, Read read) {
  try {
    return read();
  } catch (const FieldError& error) {
    throw Error(prefix + error.what());
  }
}

std::string read_text(const std::filesystem::path& file) {
  try {
    return base::read_text_file(file, file.string());
  } catch (const base::FileReadError& error) {
    fail("", error.what());
  }
}

// Runs a scenario reader or writer, turning its errors into InstanceError (the same line).
template <class Run>
auto as_instance_error(Run run) {
  try {
    return run();
  } catch (const scenario::ScenarioError& error) {
    throw InstanceError(error.what());
  }
}

}  // namespace

Instance parse_instance(std::string_view json_text, const std::filesystem::path& base_dir) {
  return as_instance_error(
      [&] { return to_instance(scenario::parse_scenario(json_text, base_dir)); });
}

Instance read_instance_file(const std::filesystem::path& file) {
  return as_instance_error([&] { return to_instance(scenario::read_scenario_file(file)); });
}

std::string instance_to_json(const Instance& instance, const InstanceWriteOptions& options) {
  return as_instance_error(
      [&] { return scenario::scenario_to_json(to_scenario(instance), {options.octomap_file}); });
}

void write_instance_file(const Instance& instance, const std::filesystem::path& file,
                         const InstanceWriteOptions& options) {
  write_text_file(file, instance_to_json(instance, options));
}

std::string solution_to_json(const Instance& instance, const PlanResult& result) {
  const bool solved = result.status == PlanStatus::solved;
  // Unsolved results have no meaningful first-solution time or costs: null, not a fake 0.
  const auto when_solved = [solved](const auto& value) {
    return solved ? ordered_json(value) : ordered_json(nullptr);
  };
  ordered_json document;
  document["status"] = solved ? "solved" : "unsolved";
  document["agents"] = instance.agents.size();
  document["time_to_first_ms"] = when_solved(result.time_to_first_ms);
  document["elapsed_ms"] = result.elapsed_ms;
  document["soc"] = when_solved(solved ? sum_of_costs(result.paths) : 0);
  document["makespan"] = when_solved(solved ? makespan(result.paths) : 0);
  document["soc_lower_bound"] = sum_of_costs_lower_bound(instance);
  document["preprocess_ms"] = result.preprocess_ms;
  document["high_level_nodes"] = result.high_level_nodes;
  document["low_level_nodes"] = result.low_level_nodes;
  document["paths"] = paths_to_json(instance, result);
  return base::format_json(document);
}

Solution parse_solution(std::string_view json_text) {
  return rethrow_as<SolutionError>(
      "", [&] { return parse_solution_document(scenario::detail::parse_json_text(json_text)); });
}

Solution read_solution_file(const std::filesystem::path& file) {
  const std::string text = rethrow_as<SolutionError>("", [&] { return read_text(file); });
  return rethrow_as<SolutionError>(file.string() + ": ", [&] {
    return parse_solution_document(scenario::detail::parse_json_text(text));
  });
}

}  // namespace lf::planner
