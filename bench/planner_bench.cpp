// lf-bench-planner: the paper's stress test. Plans seeded random arena instances single-threaded
// and reports success within the time limit, time to first solution, cost ratio and validity; the
// anytime suite also reports how the cost ratio falls while the planner refines until the limit.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "base/command_line.hpp"
#include "bench/arena_instances.hpp"
#include "bench/bench_env.hpp"
#include "bench/bench_flag_values.hpp"
#include "bench/bench_plot.hpp"
#include "bench/bench_report.hpp"
#include "bench/feasibility_report.hpp"
#include "bench/mixed_report.hpp"
#include "planner/metrics.hpp"
#include "planner/planner.hpp"
#include "planner/step_dynamics.hpp"
#include "planner/validator/validator.hpp"

namespace lf::bench {
namespace {

// One family of instances: a generator spec swept over agent counts, all under one time limit.
struct SuiteConfig {
  std::string name;
  ArenaSpec arena;
  std::vector<int> agent_counts;
  int instances = 0;
  int limit_ms = 0;
  // Seeds instances as this suite would (empty: its own name), so two suites can share instances.
  std::string seeds_of{};
  bool anytime = false;  // PlannerOptions::anytime: refine until the limit
  // Instance::max_acceleration for every instance (0: kinematic steps), at 0.2 s per step.
  double max_acceleration = 0;
  // PlannerOptions::search_share and monte_carlo_samples (anytime suites).
  double search_share = planner::PlannerOptions{}.search_share;
  int monte_carlo_samples = planner::PlannerOptions{}.monte_carlo_samples;

  const std::string& seed_name() const { return seeds_of.empty() ? name : seeds_of; }
};

struct PlannerBenchOptions {
  std::string suite = "all";
  std::optional<int> instances;
  std::optional<std::vector<int>> agent_counts;
  std::optional<int> limit_ms;
  std::optional<int> large_limit_ms;
  std::optional<double> search_share;
  std::optional<int> monte_carlo_samples;
  std::string out_md, out_svg, out_anytime_svg, out_json;
};

constexpr const char* kUsage =
    "usage: lf-bench-planner [--suite arena|small|large|anytime|arena-flyable|planar|\n"
    "                        planar-flyable|flyable|mixed|mixed-uniform|mixed-flyable|\n"
    "                        mixed-uniform-flyable|all]\n"
    "                        [--instances K]\n"
    "                        [--n N1,N2,...] [--limit-ms T] [--large-limit-ms T] [--out-md FILE]\n"
    "                        [--out-svg FILE] [--out-anytime-svg FILE] [--out-json FILE]\n"
    "                        [--search-share F] [--mc-samples K]\n"
    "  --instances, --n and --limit-ms override every selected suite; --large-limit-ms overrides\n"
    "  the large suite only (and wins over --limit-ms there). Exit status 2 means bad usage (one\n"
    "  line naming the flag) or a bug (invalid solution, valid instance rejected, generation\n"
    "  failure), 1 an output not written.";

// The paper's target for anytime refinement, shown in the table heading and on the plot.
constexpr AnytimeTarget kAnytimeTarget{32, 200, 1.15};

// The paper's suites: the 6x6x2 m arena with 5 poles at two agent sizes, a 14x14x2 m one, and the
// arena's instances again with anytime refinement; then the mixed fleet beside a uniform one.
std::vector<SuiteConfig> default_suites() {
  ArenaSpec arena;  // defaults: 6x6x2, 5 poles of radius 0.2, r=0.2, r_t=0.1, d=0.2
  ArenaSpec small = arena;
  small.agent_radius = 0.1;
  small.target_radius = 0.05;
  small.travel_distance = 0.1;
  small.agents = 100;
  ArenaSpec large = small;
  large.size = planner::Vec3(14, 14, 2);
  large.poles = 27;
  large.agents = 500;
  ArenaSpec planar = arena;  // ground robots among the same poles
  planar.size = planner::Vec3(6, 6, 0);
  return {{"arena", arena, {8, 16, 32, 48, 64}, 100, 200},
          {"small", small, {100}, 100, 250},
          {"large", large, {500}, 5, 1000},
          {.name = "anytime",
           .arena = arena,
           .agent_counts = {16, 32, 64},
           .instances = 100,
           .limit_ms = 200,
           .seeds_of = "arena",
           .anytime = true},
          {.name = "arena-flyable",
           .arena = arena,
           .agent_counts = {8, 16, 32, 48, 64},
           .instances = 100,
           .limit_ms = 200,
           .seeds_of = "arena",
           .max_acceleration = planner::kMultirotorMaxAcceleration},
          {"planar", planar, {8, 16, 32}, 100, 200},
          {.name = "planar-flyable",
           .arena = planar,
           .agent_counts = {8, 16, 32},
           .instances = 100,
           .limit_ms = 200,
           .seeds_of = "planar",
           .max_acceleration = planner::kGroundMaxAcceleration},
          {"mixed", mixed_arena(arena), {40}, 100, 200},
          {"mixed-uniform", arena, {40}, 100, 200},
          {.name = "mixed-uniform-flyable",
           .arena = arena,
           .agent_counts = {40},
           .instances = 100,
           .limit_ms = 200,
           .seeds_of = "mixed-uniform",
           .max_acceleration = planner::kMultirotorMaxAcceleration},
          {.name = "mixed-flyable",
           .arena = mixed_arena(arena),
           .agent_counts = {40},
           .instances = 100,
           .limit_ms = 200,
           .seeds_of = "mixed",
           .max_acceleration = planner::kMultirotorMaxAcceleration}};
}

// "flyable" runs the flyable suites with the kinematic ones of the same instances.
bool in_selection(const std::string& selection, const std::string& suite) {
  if (selection == "all" || selection == suite) return true;
  if (selection == "mixed") return suite.rfind("mixed", 0) == 0;
  return selection == "flyable" && (suite == "arena" || suite == "arena-flyable" ||
                                    suite == "planar" || suite == "planar-flyable");
}

bool known_suite(const std::string& name) {
  if (name == "all" || name == "flyable") return true;
  for (const SuiteConfig& suite : default_suites())
    if (suite.name == name) return true;
  return false;
}

void add_suite_flags(base::CommandLine& cli, PlannerBenchOptions& options) {
  cli.value("--suite", [&](const base::FlagValue& v) {
    if (!known_suite(v.text)) throw base::UsageError("--suite: unknown suite '" + v.text + "'");
    options.suite = v.text;
  });
  const auto positive_int_flag = [&cli](const char* flag, std::optional<int>& target) {
    cli.value(flag, [&target](const base::FlagValue& v) {
      target = positive_int(v, v.flag + " needs a positive integer, got '" + v.text + "'");
    });
  };
  positive_int_flag("--instances", options.instances);
  positive_int_flag("--limit-ms", options.limit_ms);
  positive_int_flag("--large-limit-ms", options.large_limit_ms);
  positive_int_flag("--mc-samples", options.monte_carlo_samples);
  cli.value("--search-share", [&](const base::FlagValue& v) {
    options.search_share = number_between(v, 0, 1, "--search-share needs a number from 0 to 1");
  });
  cli.value("--n", [&](const base::FlagValue& v) {
    options.agent_counts =
        positive_int_list(v, "--n needs a comma-separated list of positive integers");
  });
}

void add_output_flags(base::CommandLine& cli, PlannerBenchOptions& options) {
  cli.value("--out-md", [&](const base::FlagValue& v) { options.out_md = v.text; });
  cli.value("--out-svg", [&](const base::FlagValue& v) { options.out_svg = v.text; });
  cli.value("--out-anytime-svg",
            [&](const base::FlagValue& v) { options.out_anytime_svg = v.text; });
  cli.value("--out-json", [&](const base::FlagValue& v) { options.out_json = v.text; });
}

std::vector<SuiteConfig> selected_suites(const PlannerBenchOptions& command) {
  std::vector<SuiteConfig> suites;
  for (SuiteConfig suite : default_suites()) {
    if (!in_selection(command.suite, suite.name)) continue;
    if (command.instances) suite.instances = *command.instances;
    if (command.agent_counts) suite.agent_counts = *command.agent_counts;
    if (command.limit_ms) suite.limit_ms = *command.limit_ms;
    if (suite.name == "large" && command.large_limit_ms) suite.limit_ms = *command.large_limit_ms;
    if (command.search_share) suite.search_share = *command.search_share;
    if (command.monte_carlo_samples) suite.monte_carlo_samples = *command.monte_carlo_samples;
    suites.push_back(suite);
  }
  return suites;
}

PlotTargets paper_targets() {
  return {{{32, 99}, {64, 95}}, {{32, 20}}};
}

// render(rows, title, caption): the SVG document.
using PlotRenderer = std::function<std::string(const std::vector<SuiteSummary>&, const std::string&,
                                               const std::string&)>;

// A plot of one suite's summaries, requested with `flag`.
struct PlotRequest {
  std::string flag, path, suite;
  PlotRenderer render;
};

std::vector<PlotRequest> plot_requests(const PlannerBenchOptions& command) {
  return {{"--out-svg", command.out_svg, "arena",
           [](const auto& rows, const auto& title, const auto& caption) {
             return arena_plot_svg(rows, paper_targets(), title, caption);
           }},
          {"--out-anytime-svg", command.out_anytime_svg, "anytime",
           [](const auto& rows, const auto& title, const auto& caption) {
             return anytime_plot_svg(rows, kAnytimeTarget, title, caption);
           }}};
}

// Problems with the requested outputs that would otherwise surface only after a long run.
std::string output_problem(const PlannerBenchOptions& command) {
  for (const PlotRequest& plot : plot_requests(command))
    if (!plot.path.empty() && command.suite != "all" && command.suite != plot.suite)
      return plot.flag + " plots the " + plot.suite + " suite, which --suite " + command.suite +
             " does not run";
  for (const std::string& path :
       {command.out_md, command.out_svg, command.out_anytime_svg, command.out_json}) {
    if (path.empty()) continue;
    const std::filesystem::path directory = std::filesystem::path(path).parent_path();
    if (access(directory.empty() ? "." : directory.c_str(), W_OK) != 0)
      return "cannot write " + path + " (directory missing or not writable)";
  }
  return {};
}

void record_plan_result(InstanceRecord& record, const planner::Instance& instance,
                        const planner::PlanResult& result) {
  record.status = planner::to_string(result.status);
  record.message = result.message;
  record.time_to_first_ms = result.time_to_first_ms;
  record.elapsed_ms = result.elapsed_ms;
  record.preprocess_ms = result.preprocess_ms;
  record.high_level_nodes = result.high_level_nodes;
  record.low_level_nodes = result.low_level_nodes;
  if (result.status != planner::PlanStatus::solved) return;
  // Every solution is checked: the success rate means nothing if solutions can be wrong.
  const planner::ValidationReport report = planner::validate_solution(instance, result.paths);
  record.valid = report.ok();
  if (!report.ok()) record.violations = report.summary();
  record.sum_of_costs = planner::sum_of_costs(result.paths);
  record.makespan = planner::makespan(result.paths);
  record.cost_trace = result.cost_trace;
  record.refine_iterations = result.refine_iterations;
}

InstanceRecord run_instance(const SuiteConfig& suite, int agents, int index) {
  InstanceRecord record;
  record.suite = suite.name;
  record.agents = agents;
  record.index = index;
  record.instance_seed = instance_seed(suite.seed_name(), agents, index);
  record.limit_ms = suite.limit_ms;
  record.anytime = suite.anytime;

  ArenaSpec spec = suite.arena;
  spec.agents = agents;
  GeneratedInstance generated = generate_arena(spec, record.instance_seed);
  if (!generated.ok()) {
    record.status = "generation_failed";
    record.message = generated.error;
    return record;
  }
  planner::Instance& instance = *generated.instance;
  if (suite.max_acceleration > 0) {
    instance.max_acceleration = suite.max_acceleration;
    instance.step_duration = 0.2;
  }
  record.lower_bound = planner::sum_of_costs_lower_bound(instance);

  planner::PlannerOptions options;
  options.seed = static_cast<std::uint64_t>(index);
  options.time_limit = std::chrono::milliseconds(suite.limit_ms);
  options.anytime = suite.anytime;
  options.search_share = suite.search_share;
  options.monte_carlo_samples = suite.monte_carlo_samples;
  record_plan_result(record, instance, planner::plan(instance, options));
  return record;
}

// Progress on stderr: rewritten in place on a terminal, every tenth of the way in a log file.
class Progress {
 public:
  Progress() : interactive_(isatty(STDERR_FILENO) != 0) {}

  void update(const std::string& label, int done, int total, int successes) const {
    const bool milestone = done == total || (done * 10 / total) != ((done - 1) * 10 / total);
    if (!interactive_ && !milestone) return;
    std::cerr << (interactive_ ? "\r" : "") << label << ": " << done << "/" << total << " ("
              << successes << " ok)" << (interactive_ && done < total ? "" : "\n") << std::flush;
  }

 private:
  bool interactive_;
};

std::vector<InstanceRecord> run_suites(const std::vector<SuiteConfig>& suites) {
  const Progress progress;
  std::vector<InstanceRecord> records;
  for (const SuiteConfig& suite : suites) {
    for (const int agents : suite.agent_counts) {
      const std::string label = suite.name + " n=" + std::to_string(agents);
      int successes = 0;
      for (int index = 0; index < suite.instances; ++index) {
        records.push_back(run_instance(suite, agents, index));
        successes += records.back().success();
        progress.update(label, index + 1, suite.instances, successes);
      }
    }
  }
  return records;
}

struct Provenance {
  std::string machine, date, commit, command;
};

Provenance collect_provenance(int argc, char** argv) {
  return {machine_description(), utc_timestamp(), git_commit(LF_BENCH_SOURCE_DIR),
          shell_command(argc, argv)};
}

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

// The trace as [elapsed ms, sum of costs] pairs and the cost in effect at each checkpoint.
void add_anytime_json(nlohmann::json& json, const InstanceRecord& record) {
  json["refine_iterations"] = record.refine_iterations;
  json["cost_trace"] = nlohmann::json::array();
  for (const planner::CostSample& sample : record.cost_trace)
    json["cost_trace"].push_back({sample.elapsed_ms, sample.sum_of_costs});
  json["cost_at_checkpoints"] = nlohmann::json::array();
  for (const double at_ms : anytime_checkpoints(record.limit_ms)) {
    const std::optional<int> cost = cost_at(record.cost_trace, at_ms);
    json["cost_at_checkpoints"].push_back(
        {{"at_ms", at_ms}, {"sum_of_costs", cost ? nlohmann::json(*cost) : nlohmann::json()}});
  }
}

nlohmann::json record_json(const InstanceRecord& record) {
  nlohmann::json json = {
      {"suite", record.suite},
      {"n", record.agents},
      {"index", record.index},
      {"planner_seed", record.index},
      {"instance_seed", record.instance_seed},
      {"limit_ms", record.limit_ms},
      {"status", record.status},
      {"message", record.message},
      {"success", record.success()},
      {"valid", record.valid ? nlohmann::json(*record.valid) : nlohmann::json(nullptr)},
      {"violations", record.violations},
      {"time_to_first_ms",
       record.solved() ? nlohmann::json(record.time_to_first_ms) : nlohmann::json(nullptr)},
      {"elapsed_ms", record.elapsed_ms},
      {"preprocess_ms", record.preprocess_ms},
      {"sum_of_costs",
       record.solved() ? nlohmann::json(record.sum_of_costs) : nlohmann::json(nullptr)},
      {"lower_bound", record.lower_bound},
      {"makespan", record.solved() ? nlohmann::json(record.makespan) : nlohmann::json(nullptr)},
      {"high_level_nodes", record.high_level_nodes},
      {"low_level_nodes", record.low_level_nodes},
      {"anytime", record.anytime}};
  if (record.anytime) add_anytime_json(json, record);
  return json;
}

// Infinite medians (half or more unsolved) are null, as JSON has no infinity.
nlohmann::json anytime_summary_json(const AnytimeSummary& anytime) {
  const auto finite = [](const std::optional<double>& value) {
    return value && std::isfinite(*value) ? optional_json(value) : nlohmann::json(nullptr);
  };
  nlohmann::json checkpoints = nlohmann::json::array();
  for (const CheckpointRatio& checkpoint : anytime.checkpoints)
    checkpoints.push_back(
        {{"at_ms", checkpoint.at_ms}, {"median_cost_ratio", finite(checkpoint.median)}});
  return {{"median_cost_ratio_first", finite(anytime.median_ratio_first)},
          {"checkpoints", checkpoints},
          {"p95_cost_ratio_at_limit", finite(anytime.p95_ratio_at_limit)},
          {"median_refine_iterations", optional_json(anytime.median_refine_iterations)}};
}

nlohmann::json summary_json(const SuiteSummary& summary) {
  nlohmann::json json = {
      {"suite", summary.suite},
      {"n", summary.agents},
      {"limit_ms", summary.limit_ms},
      {"instances", summary.instances},
      {"successes", summary.successes},
      {"success_rate", summary.success_rate()},
      {"solved", summary.solved},
      {"invalid", summary.invalid},
      {"rejected", summary.rejected},
      {"generation_failures", summary.generation_failures},
      {"median_time_to_first_ms", optional_json(summary.median_time_to_first_ms)},
      {"p95_time_to_first_ms", optional_json(summary.p95_time_to_first_ms)},
      {"median_cost_ratio", optional_json(summary.median_cost_ratio)},
      {"median_preprocess_ms", optional_json(summary.median_preprocess_ms)}};
  if (summary.anytime) json["anytime"] = anytime_summary_json(*summary.anytime);
  return json;
}

std::string results_json(const Provenance& provenance, const std::vector<SuiteSummary>& summaries,
                         const std::vector<InstanceRecord>& records) {
  nlohmann::json document;
  document["machine"] = provenance.machine;
  document["date_utc"] = provenance.date;
  document["commit"] = provenance.commit;
  document["command"] = provenance.command;
  document["summaries"] = nlohmann::json::array();
  for (const SuiteSummary& summary : summaries)
    document["summaries"].push_back(summary_json(summary));
  document["records"] = nlohmann::json::array();
  for (const InstanceRecord& record : records) document["records"].push_back(record_json(record));
  return document.dump(1) + "\n";
}

// The line above the anytime table: how to read "inf", and the target.
std::string anytime_heading(const AnytimeTarget& target) {
  std::ostringstream heading;
  heading << "Anytime suite: SoC/LB while the planner refines until the limit (inf: half or more "
             "unsolved by then). Target: n = "
          << target.agents << " within " << target.max_ratio << " of the lower bound at "
          << target.at_ms << " ms.\n\n";
  return heading.str();
}

// Flyable suites beside the kinematic ones of the same instances; the makespan target is issue
// 27's, for arena n = 32 (the arena's other counts and the ground robots are reported).
const std::vector<FeasibilityPair> kFeasibilityPairs{
    {"arena-flyable", "arena", planner::kMultirotorMaxAcceleration, 1.10, 32},
    {"planar-flyable", "planar", planner::kGroundMaxAcceleration}};

std::string feasibility_heading() {
  return "What flyable plans cost: the same instances planned with each kind's acceleration "
         "limit (each step changes the velocity by at most a_max * 0.2 s) and with kinematic "
         "steps. Makespan ratio: median over instances both solved. Target (issue 27): success "
         "unchanged, makespan at most 10 % longer on arena n = 32, first solutions within the "
         "limit.\n\n";
}

// The tables as printed, then any bugs, loudly.
std::string markdown_report(const std::vector<SuiteSummary>& summaries,
                            const std::vector<InstanceRecord>& records,
                            const std::string& problems) {
  std::string report = markdown_table(summaries);
  if (const std::string anytime = anytime_markdown_table(summaries); !anytime.empty())
    report += "\n" + anytime_heading(kAnytimeTarget) + anytime;
  const std::string feasibility = feasibility_markdown_table(records, kFeasibilityPairs);
  if (feasibility.find("\n|", feasibility.find("|---")) != std::string::npos)
    report += "\n" + feasibility_heading() + feasibility;
  if (const std::string mixed = mixed_markdown_table(
          summaries, {{"mixed", "mixed-uniform"}, {"mixed-flyable", "mixed-uniform-flyable"}});
      !mixed.empty())
    report += "\n" + mixed_heading() + mixed;
  if (!problems.empty()) report += "\n**BUGS FOUND:**\n\n" + problems;
  return report;
}

std::string markdown_document(const Provenance& provenance, const std::string& report) {
  return "# LF planner benchmark\n\nMachine: " + provenance.machine +
         " | Date (UTC): " + provenance.date + " | Commit: " + provenance.commit + " | Command: `" +
         provenance.command + "`\n\n" + report +
         "\nSuccess = a solution that passes validate_solution with time to first <= the limit. "
         "Times in ms over solved instances; p95 is nearest-rank. Anytime SoC/LB at a time is "
         "the cost in effect then, over all instances. See bench/README.md.\n";
}

// "LF planner, arena suite: 6x6x2 m, 5 poles, r=0.2 m, d=0.2 m, 100 instances per n".
std::string plot_title(const std::vector<SuiteConfig>& suites, const std::string& name) {
  for (const SuiteConfig& suite : suites) {
    if (suite.name != name) continue;
    const ArenaSpec& a = suite.arena;
    std::ostringstream title;
    title << "LF planner, " << name << " suite: " << a.size.x() << "x" << a.size.y() << "x"
          << a.size.z() << " m, " << a.poles << " poles, r=" << a.agent_radius
          << " m, d=" << a.travel_distance << " m, " << suite.instances << " instances per n";
    return title.str();
  }
  return "LF planner, " + name + " suite";
}

bool write_file(const std::string& path, const std::string& contents) {
  std::ofstream file(path);
  file << contents;
  file.close();
  if (file) return true;
  std::cerr << "lf-bench-planner: cannot write " << path << "\n";
  return false;
}

// Writes the requested plot of its suite; false when the suite did not run or writing failed.
bool write_plot(const PlotRequest& plot, const std::vector<SuiteConfig>& suites,
                const Provenance& provenance, const std::vector<SuiteSummary>& summaries) {
  std::vector<SuiteSummary> rows;
  for (const SuiteSummary& summary : summaries)
    if (summary.suite == plot.suite) rows.push_back(summary);
  if (rows.empty()) {
    std::cerr << "lf-bench-planner: " << plot.flag << " plots the " << plot.suite
              << " suite, which did not run\n";
    return false;
  }
  const std::string caption =
      provenance.machine + " | " + provenance.date + " | commit " + provenance.commit;
  return write_file(plot.path, plot.render(rows, plot_title(suites, plot.suite), caption));
}

// Writes the requested output files; false when any of them failed.
bool write_outputs(const PlannerBenchOptions& command, const std::vector<SuiteConfig>& suites,
                   const Provenance& provenance, const std::vector<SuiteSummary>& summaries,
                   const std::vector<InstanceRecord>& records, const std::string& report) {
  bool ok = true;
  if (!command.out_md.empty())
    ok &= write_file(command.out_md, markdown_document(provenance, report));
  if (!command.out_json.empty())
    ok &= write_file(command.out_json, results_json(provenance, summaries, records));
  for (const PlotRequest& plot : plot_requests(command))
    if (!plot.path.empty()) ok &= write_plot(plot, suites, provenance, summaries);
  return ok;
}

// Nothing for --help; throws base::UsageError naming the flag.
std::optional<PlannerBenchOptions> parse_options(int argc, const char* const* argv) {
  PlannerBenchOptions options;
  base::CommandLine cli(kUsage);
  add_suite_flags(cli, options);
  add_output_flags(cli, options);
  if (!cli.parse(argc, argv)) return std::nullopt;
  if (const std::string problem = output_problem(options); !problem.empty())
    throw base::UsageError(problem);
  return options;
}

int run(int argc, char** argv) {
  auto parsed = base::options_or_exit<PlannerBenchOptions>(
      "lf-bench-planner", kUsage, [&] { return parse_options(argc, argv); });
  if (const int* exit_code = std::get_if<int>(&parsed)) return *exit_code;
  const PlannerBenchOptions& command = std::get<PlannerBenchOptions>(parsed);
  const Provenance provenance = collect_provenance(argc, argv);
  const std::vector<SuiteConfig> suites = selected_suites(command);
  const std::vector<InstanceRecord> records = run_suites(suites);
  const std::vector<SuiteSummary> summaries = summarize(records);
  const std::string problems = problem_report(records);
  const std::string report = markdown_report(summaries, records, problems);
  std::cout << report << std::flush;
  const bool wrote = write_outputs(command, suites, provenance, summaries, records, report);
  if (!problems.empty()) {
    std::cerr << "lf-bench-planner: BUGS FOUND (see the report above)\n";
    return 2;
  }
  return wrote ? 0 : 1;
}

}  // namespace
}  // namespace lf::bench

int main(int argc, char** argv) {
  return lf::bench::run(argc, argv);
}
