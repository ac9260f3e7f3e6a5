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
#include <string_view>
#include <vector>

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

constexpr std::string_view kUsage =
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

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Every message is one stderr line, as every LF tool writes them.
void report(const std::string& message) {
  lf::base::report_line("lf-plan", message);
}

std::optional<std::uint64_t> parse_unsigned(std::string_view text) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return {};
  return value;
}

// Takes the value of a flag given as "--flag VALUE" or "--flag=VALUE".
class ArgumentCursor {
 public:
  ArgumentCursor(int argc, char** argv) : arguments_(argv + 1, argv + argc) {}
  bool done() const { return next_ >= arguments_.size(); }
  std::string take() { return arguments_[next_++]; }
  std::string value_of(const std::string& flag, const std::optional<std::string>& inline_value) {
    if (inline_value) return *inline_value;
    if (done()) throw UsageError(flag + " needs a value");
    return take();
  }

 private:
  std::vector<std::string> arguments_;
  std::size_t next_ = 0;
};

std::uint64_t unsigned_flag(const std::string& flag, const std::string& value, std::uint64_t max,
                            const std::string& what) {
  const auto number = parse_unsigned(value);
  if (!number || *number > max) {
    throw UsageError(flag + ": expected " + what + ", got '" + value + "'");
  }
  return *number;
}

CliOptions parse_arguments(int argc, char** argv) {
  CliOptions options;
  ArgumentCursor cursor(argc, argv);
  while (!cursor.done()) {
    std::string flag = cursor.take();
    std::optional<std::string> inline_value;
    if (const auto equals = flag.find('='); flag.starts_with("--") && equals != flag.npos) {
      inline_value = flag.substr(equals + 1);
      flag.erase(equals);
    }
    if (flag == "--time-limit-ms") {
      const auto ms = unsigned_flag(flag, cursor.value_of(flag, inline_value), kMaxTimeLimitMs,
                                    "a non-negative whole number of milliseconds");
      options.planner.time_limit = std::chrono::milliseconds(ms);
    } else if (flag == "--seed") {
      options.planner.seed = unsigned_flag(flag, cursor.value_of(flag, inline_value), UINT64_MAX,
                                           "a non-negative integer");
    } else if (flag == "-o" || flag == "--output") {
      options.output_file = cursor.value_of(flag, inline_value);
    } else if (flag == "--svg") {
      options.svg_file = cursor.value_of(flag, inline_value);
    } else if (flag == "--summary") {
      if (inline_value) throw UsageError("--summary takes no value");
      options.summary = true;
    } else if (flag == "--replan") {
      if (inline_value) throw UsageError("--replan takes no value");
      options.replan = true;
    } else if (flag == "--anytime") {
      if (inline_value) throw UsageError("--anytime takes no value");
      options.planner.anytime = true;
    } else if (flag == "--step-aside") {
      if (inline_value) throw UsageError("--step-aside takes no value");
      options.planner.step_aside_first = true;
    } else if (flag.starts_with("-") && flag != "-") {
      throw UsageError("unknown option '" + flag + "'");
    } else if (options.instance_file.empty()) {
      options.instance_file = flag;
    } else {
      throw UsageError("more than one instance file ('" + options.instance_file + "', '" + flag +
                       "')");
    }
  }
  if (options.instance_file.empty()) throw UsageError("no instance file given");
  return options;
}

bool wants_help(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view argument = argv[i];
    if (argument == "-h" || argument == "--help") return true;
  }
  return false;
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
    if (wants_help(argc, argv)) {
      std::cout << kUsage << '\n';
      return kSolved;
    }
    CliOptions options;
    try {
      options = parse_arguments(argc, argv);
    } catch (const UsageError& error) {
      return lf::base::report_usage_error("lf-plan", error.what());
    }
    return run(options);
  } catch (const std::exception& error) {
    report(std::string("internal error: ") + error.what());
  } catch (...) {
    report("internal error: unknown exception");
  }
  return kInternalError;
}
