// lf-plan: plans one instance file and writes the solution JSON (and optionally an SVG).
// Exit codes: 0 solved, 1 no solution in time, 2 bad input or usage, 3 internal error.
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/command_line.hpp"
#include "base/tool_report.hpp"
#include "planner/io/instance_json.hpp"
#include "planner/io/svg.hpp"
#include "planner/metrics.hpp"
#include "planner/planner.hpp"
#include "planner/replan.hpp"
#include "planner/validator/validator.hpp"

namespace {

using namespace lf::planner;

enum ExitCode : int { kSolved = 0, kUnsolved = 1, kBadInput = 2, kInternalError = 3 };

constexpr const char* kUsage =
    "usage: lf-plan INSTANCE.json [--time-limit-ms N] [--seed S] [-o SOLUTION.json] "
    "[--svg FILE] [--summary] [--anytime] [--replan] [--step-aside]";
// About 31 years: large enough for any use, small enough that now + limit cannot overflow.
constexpr std::uint64_t kMaxTimeLimitMs = 1'000'000'000'000;

struct CliOptions {
  std::string instance_file;
  PlannerOptions planner;
  std::optional<std::string> output_file;
  std::optional<std::string> svg_file;
  bool summary = false;
  // As lf-server plans (a problem it recorded with --record-problems): replan() repairs starts,
  // cuts moving obstacles that came too close, refines to the limit and keeps a prefix on timeout.
  bool replan = false;
};

// lf-server's bound on start repair (server/planning_loop.cpp).
constexpr double kServerMaxRepair = 0.75;

// Every message is one stderr line, as every LF tool writes them.
void report(const std::string& message) {
  lf::base::report_line("lf-plan", message);
}

std::uint64_t unsigned_flag(const lf::base::FlagValue& value, std::uint64_t max,
                            const std::string& what) {
  std::uint64_t number = 0;
  const char* end = value.text.data() + value.text.size();
  const auto [stop, error] = std::from_chars(value.text.data(), end, number);
  if (value.text.empty() || error != std::errc() || stop != end || number > max) {
    value.fail("expected " + what + ", got '" + value.text + "'");
  }
  return number;
}

void add_flags(lf::base::CommandLine& cli, CliOptions& options) {
  cli.value("--time-limit-ms", [&options](const lf::base::FlagValue& v) {
    options.planner.time_limit = std::chrono::milliseconds(
        unsigned_flag(v, kMaxTimeLimitMs, "a non-negative whole number of milliseconds"));
  });
  cli.value("--seed", [&options](const lf::base::FlagValue& v) {
    options.planner.seed = unsigned_flag(v, UINT64_MAX, "a non-negative integer");
  });
  for (const char* flag : {"-o", "--output"}) {
    cli.value(flag, [&options](const lf::base::FlagValue& v) { options.output_file = v.text; });
  }
  cli.value("--svg", [&options](const lf::base::FlagValue& v) { options.svg_file = v.text; });
  cli.on_switch("--summary", [&options] { options.summary = true; });
  cli.on_switch("--replan", [&options] { options.replan = true; });
  cli.on_switch("--anytime", [&options] { options.planner.anytime = true; });
  cli.on_switch("--step-aside", [&options] { options.planner.step_aside_first = true; });
}

// Nothing for --help; throws lf::base::UsageError naming the flag.
std::optional<CliOptions> parse_arguments(int argc, const char* const* argv) {
  CliOptions options;
  lf::base::CommandLine cli(kUsage);
  add_flags(cli, options);
  cli.positional([&options](const lf::base::FlagValue& v) {
    // "-" alone is a file name; any other dash word is a flag lf-plan does not have.
    if (v.text.starts_with("-") && v.text != "-")
      throw lf::base::UsageError("unknown flag '" + v.text + "'");
    if (!options.instance_file.empty()) {
      throw lf::base::UsageError("more than one instance file ('" + options.instance_file + "', '" +
                                 v.text + "')");
    }
    options.instance_file = v.text;
  });
  if (!cli.parse(argc, argv)) return std::nullopt;
  if (options.instance_file.empty()) throw lf::base::UsageError("no instance file given");
  return options;
}

// Violations name the agent in `agent`; make sure the printed sentence does too.
std::string describe(const Violation& violation) {
  std::string text = violation.what;
  if (violation.step >= 0 && text.find("step") == std::string::npos) {
    text = "step " + std::to_string(violation.step) + ": " + text;
  }
  if (!violation.agent.empty() && text.find(violation.agent) == std::string::npos) {
    text = "agent " + violation.agent + ": " + text;
  }
  return text;
}

std::string first_violation(const ValidationReport& report) {
  return report.violations.empty() ? "no details" : describe(report.violations.front());
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string summary_table(const Instance& instance, const PlanResult& result) {
  const bool solved = result.status == PlanStatus::solved;
  const int lower_bound = sum_of_costs_lower_bound(instance);
  const int soc = solved ? sum_of_costs(result.paths) : 0;
  const auto when_solved = [solved](const std::string& text) { return solved ? text : "-"; };
  const std::vector<std::pair<std::string, std::string>> rows = {
      {"agents", std::to_string(instance.agents.size())},
      {"status", solved ? "solved" : "unsolved"},
      {"time to first ms", when_solved(fixed(result.time_to_first_ms, 1))},
      {"elapsed ms", fixed(result.elapsed_ms, 1)},
      {"preprocess ms", fixed(result.preprocess_ms, 1)},
      {"first soc", when_solved(std::to_string(result.initial_sum_of_costs))},
      {"soc", when_solved(std::to_string(soc))},
      {"lower bound", std::to_string(lower_bound)},
      {"soc/lb", when_solved(lower_bound > 0 ? fixed(double(soc) / lower_bound, 3) : "-")},
      {"makespan", when_solved(std::to_string(solved ? makespan(result.paths) : 0))},
      {"HL nodes", std::to_string(result.high_level_nodes)},
      {"refine iterations", std::to_string(result.refine_iterations)},
  };
  std::ostringstream table;
  for (const auto& [name, value] : rows) {
    table << name << std::string(18 - name.size(), ' ') << value << '\n';
  }
  return table.str();
}

// What one run produces; written out only after planning, so a failing write can still be
// reported as the single stderr line.
struct Outcome {
  ExitCode code = kInternalError;
  std::string message;               // for stderr, empty when solved
  std::optional<PlanResult> result;  // set once plan() has run
};

Outcome replan_instance(const Instance& instance, const CliOptions& options) {
  ReplanRequest request;
  request.instance = instance;
  request.options = options.planner;
  request.options.anytime = true;
  request.options.partial_on_timeout = true;
  request.max_repair = kServerMaxRepair;
  const ReplanResult replanned = replan(request);
  PlanResult result = replanned.plan;
  if (result.status == PlanStatus::invalid)
    return {kBadInput, result.message.empty() ? "the instance cannot be solved" : result.message,
            std::move(result)};
  if (result.status != PlanStatus::solved && result.status != PlanStatus::partial)
    return {kUnsolved, result.message, std::move(result)};
  const SolutionScope scope =
      result.status == PlanStatus::solved ? SolutionScope::complete : SolutionScope::prefix;
  if (const ValidationReport check =
          validate_solution(planned_instance(request, replanned), result.paths, scope);
      !check.ok()) {
    return {kInternalError,
            "internal error: replan produced an invalid plan: " + first_violation(check),
            std::nullopt};
  }
  if (result.status == PlanStatus::partial) return {kUnsolved, result.message, std::move(result)};
  return {kSolved, "", std::move(result)};
}

Outcome plan_instance(const Instance& instance, const CliOptions& options) {
  if (options.replan) return replan_instance(instance, options);
  if (const ValidationReport report = validate_instance(instance); !report.ok()) {
    return {kBadInput, first_violation(report), std::nullopt};
  }
  PlanResult result = plan(instance, options.planner);
  switch (result.status) {
    case PlanStatus::invalid:
      return {kBadInput, result.message.empty() ? "the instance cannot be solved" : result.message,
              std::move(result)};
    case PlanStatus::timeout:
    case PlanStatus::partial:
      return {kUnsolved,
              "no solution within " + std::to_string(options.planner.time_limit.count()) + " ms",
              std::move(result)};
    case PlanStatus::solved:
      break;
  }
  // A safety net: never hand out a wrong plan labelled "solved".
  if (const ValidationReport check = validate_solution(instance, result.paths); !check.ok()) {
    return {kInternalError,
            "internal error: planner produced an invalid solution: " + first_violation(check),
            std::nullopt};
  }
  return {kSolved, "", std::move(result)};
}

std::vector<Path> solved_paths(const Outcome& outcome) {
  if (outcome.code != kSolved || !outcome.result) return {};
  return outcome.result->paths;
}

// Writes the requested files and stdout; returns an error message when a file cannot be written.
std::optional<std::string> write_outputs(const Instance& instance, const CliOptions& options,
                                         const Outcome& outcome) {
  try {
    if (options.svg_file)
      write_text_file(*options.svg_file, render_svg(instance, solved_paths(outcome)));
    // A plan that failed validation is not printed at all; invalid instances have no solution.
    if (outcome.code != kSolved && outcome.code != kUnsolved) return std::nullopt;
    const std::string json = solution_to_json(instance, *outcome.result);
    if (options.output_file) write_text_file(*options.output_file, json);
    if (options.summary) {
      std::cout << summary_table(instance, *outcome.result);
    } else if (!options.output_file) {
      std::cout << json;
    }
    std::cout.flush();
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return std::nullopt;
}

int run(const CliOptions& options) {
  Instance instance;
  try {
    instance = read_instance_file(options.instance_file);
  } catch (const FormatError& error) {
    report(error.what());
    return kBadInput;
  }
  const Outcome outcome = plan_instance(instance, options);
  if (const auto write_error = write_outputs(instance, options, outcome)) {
    report(*write_error);
    return kBadInput;
  }
  if (!outcome.message.empty()) report(outcome.message);
  return outcome.code;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    auto parsed = lf::base::options_or_exit<CliOptions>(
        "lf-plan", kUsage, [&] { return parse_arguments(argc, argv); });
    if (const int* exit_code = std::get_if<int>(&parsed)) return *exit_code;
    return run(std::get<CliOptions>(parsed));
  } catch (const std::exception& error) {
    report(std::string("internal error: ") + error.what());
  } catch (...) {
    report("internal error: unknown exception");
  }
  return kInternalError;
}
