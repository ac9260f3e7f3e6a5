// lf-bench-loop: the planner in a closed loop with a kinematic executor, or with double
// integrators behind the agents' safety filter. Robots replan 5-20 times a second from their
// executed positions, with lifelong goals and pedestrians to dodge.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "base/command_line.hpp"
#include "bench/bench_env.hpp"
#include "bench/bench_flag_values.hpp"
#include "bench/closed_loop.hpp"
#include "bench/loop_failure_dump.hpp"
#include "bench/loop_plot.hpp"
#include "bench/loop_recording.hpp"
#include "bench/loop_report.hpp"
#include "bench/loop_summary.hpp"
#include "planner/io/instance_json.hpp"

namespace lf::bench {
namespace {

constexpr const char* kUsage =
    "usage: lf-bench-loop [--n N1,N2,...] [--rate-hz R1,R2,...] [--cycles C] [--pedestrians P]\n"
    "                     [--seed S] [--mode full|no-reuse|no-refine|all]\n"
    "                     [--executor kinematic|filtered] [--out-md FILE]\n"
    "                     [--out-json FILE] [--out-svg FILE] [--record FILE]\n"
    "                     [--horizon-s T] [--reuse-threshold M] [--pedestrian-margin M]\n"
    "                     [--dump-failures DIR]\n"
    "                     [--dump-max K]\n"
    "  --n and --rate-hz pair up element by element (a single value goes with every one of the\n"
    "  other list): --n 32,64 --rate-hz 20,10 runs 32 robots at 20 Hz and 64 at 10 Hz. Each\n"
    "  (n, rate) runs in every selected mode. --record writes the first run's executed\n"
    "  trajectories. --horizon-s: how far ahead pedestrians are predicted (default 5 s).\n"
    "  --executor: kinematic (default: the next waypoint plus tracking noise) or filtered\n"
    "  (double integrators at 100 Hz through the control agents' safety filter).\n"
    "  --dump-failures writes the first K (--dump-max, default 10) replans of each run that\n"
    "  timed out, returned invalid, or returned an invalid plan, as files.\n"
    "  Exit status 2: bad usage (one line naming the flag) or a bug (invalid plan, arena not\n"
    "  generated); 3: a target configuration missed its target; 1: an output not written.";

constexpr int kProgressEvery = 100;

// The 1-minute load average, or "unknown".
std::string load_average() {
  std::ifstream file("/proc/loadavg");
  std::string one_minute;
  return file >> one_minute ? one_minute : "unknown";
}

struct LoopBenchOptions {
  std::vector<int> robots{32};
  std::vector<double> rates_hz{20};
  int cycles = 2000;
  int pedestrians = 2;
  std::uint64_t seed = 1;
  double horizon_s = LoopConfig{}.prediction_horizon_s;
  double reuse_threshold = LoopConfig{}.reuse_threshold;
  double pedestrian_margin = LoopConfig{}.pedestrian_margin;
  std::vector<LoopMode> modes{LoopMode::full};
  LoopExecutor executor = LoopExecutor::kinematic;
  std::string out_md, out_json, out_svg, record, dump_failures;
  int dump_max = 10;
};

std::vector<LoopMode> modes_named(const base::FlagValue& v) {
  if (v.text == "all") return {LoopMode::full, LoopMode::no_reuse, LoopMode::no_refine};
  const auto mode = parse_mode(v.text);
  if (!mode)
    throw base::UsageError("unknown mode '" + v.text + "' (full, no-reuse, no-refine or all)");
  return {*mode};
}

LoopExecutor executor_named(const base::FlagValue& v) {
  const auto executor = parse_executor(v.text);
  if (!executor)
    throw base::UsageError("--executor needs kinematic or filtered, not '" + v.text + "'");
  return *executor;
}

void add_run_flags(base::CommandLine& cli, LoopBenchOptions& options) {
  cli.value("--n", [&](const base::FlagValue& v) {
    options.robots = positive_int_list(v, "--n needs a comma-separated list of positive integers");
  });
  cli.value("--rate-hz", [&](const base::FlagValue& v) {
    options.rates_hz =
        positive_number_list(v, "--rate-hz needs a comma-separated list of positive numbers");
  });
  cli.value("--cycles", [&](const base::FlagValue& v) {
    options.cycles = positive_int(v, "--cycles needs a positive integer");
  });
  cli.value("--pedestrians", [&](const base::FlagValue& v) {
    options.pedestrians = non_negative_int(v, "--pedestrians needs a non-negative integer");
  });
  cli.value("--horizon-s", [&](const base::FlagValue& v) {
    options.horizon_s = positive_number(v, "--horizon-s needs a positive number of seconds");
  });
  cli.value("--pedestrian-margin", [&](const base::FlagValue& v) {
    options.pedestrian_margin =
        non_negative_number(v, "--pedestrian-margin needs a non-negative number of metres");
  });
  cli.value("--reuse-threshold", [&](const base::FlagValue& v) {
    options.reuse_threshold =
        positive_number(v, "--reuse-threshold needs a positive number of metres");
  });
  cli.value("--seed", [&](const base::FlagValue& v) {
    options.seed = seed_number(v, "--seed needs a non-negative integer");
  });
  cli.value("--mode", [&](const base::FlagValue& v) { options.modes = modes_named(v); });
  cli.value("--executor", [&](const base::FlagValue& v) { options.executor = executor_named(v); });
}

void add_output_flags(base::CommandLine& cli, LoopBenchOptions& options) {
  cli.value("--out-md", [&](const base::FlagValue& v) { options.out_md = v.text; });
  cli.value("--out-json", [&](const base::FlagValue& v) { options.out_json = v.text; });
  cli.value("--out-svg", [&](const base::FlagValue& v) { options.out_svg = v.text; });
  cli.value("--record", [&](const base::FlagValue& v) { options.record = v.text; });
  cli.value("--dump-failures", [&](const base::FlagValue& v) { options.dump_failures = v.text; });
  cli.value("--dump-max", [&](const base::FlagValue& v) {
    options.dump_max = positive_int(v, "--dump-max needs a positive integer");
  });
}

// (n, rate) pairs: lists of equal length pair up, a single value goes with every other one.
std::optional<std::vector<std::pair<int, double>>> configurations(const LoopBenchOptions& command) {
  const std::size_t n = command.robots.size(), r = command.rates_hz.size();
  if (n != r && n != 1 && r != 1) return std::nullopt;
  std::vector<std::pair<int, double>> pairs;
  for (std::size_t i = 0; i < std::max(n, r); ++i)
    pairs.push_back({command.robots[n == 1 ? 0 : i], command.rates_hz[r == 1 ? 0 : i]});
  return pairs;
}

std::vector<LoopConfig> loop_configs(const LoopBenchOptions& command,
                                     const std::vector<std::pair<int, double>>& pairs) {
  std::vector<LoopConfig> configs;
  for (const auto& [robots, rate_hz] : pairs) {
    for (const LoopMode mode : command.modes) {
      LoopConfig config;
      config.robots = robots;
      config.rate_hz = rate_hz;
      config.cycles = command.cycles;
      config.pedestrians = command.pedestrians;
      config.seed = command.seed;
      config.prediction_horizon_s = command.horizon_s;
      config.reuse_threshold = command.reuse_threshold;
      config.pedestrian_margin = command.pedestrian_margin;
      config.mode = mode;
      config.executor = command.executor;
      configs.push_back(config);
    }
  }
  return configs;
}

// Problems with the requested outputs that would otherwise surface only after a long run.
std::string output_problem(const LoopBenchOptions& command) {
  if (!command.dump_failures.empty() && !std::filesystem::is_directory(command.dump_failures))
    return "--dump-failures: " + command.dump_failures + " is not a directory";
  for (const std::string& path :
       {command.out_md, command.out_json, command.out_svg, command.record}) {
    if (path.empty()) continue;
    const std::filesystem::path directory = std::filesystem::path(path).parent_path();
    if (access(directory.empty() ? "." : directory.c_str(), W_OK) != 0)
      return "cannot write " + path + " (directory missing or not writable)";
  }
  return {};
}

// A line on stderr every kProgressEvery cycles.
class ProgressLine : public LoopObserver {
 public:
  explicit ProgressLine(std::string label) : label_(std::move(label)) {}

  void cycled(const LoopRun& run) override {
    const CycleSample& last = run.cycles.back();
    solved_ += last.status == planner::PlanStatus::solved;
    misses_ += last.replan_ms > run.config.period_ms() + run.config.deadline_slack_ms;
    const int done = static_cast<int>(run.cycles.size());
    if (done % kProgressEvery != 0 && done != run.config.cycles) return;
    std::cerr << label_ << ": cycle " << done << "/" << run.config.cycles << ", solved " << solved_
              << ", invalid " << run.invalid_plans.size() << ", misses " << misses_ << ", goals "
              << last.goals_reached << "\n";
  }

 private:
  std::string label_;
  int solved_ = 0;
  int misses_ = 0;
};

bool write_output(const std::string& path, const std::string& text) {
  try {
    planner::write_text_file(path, text);
    return true;
  } catch (const std::exception& error) {
    std::cerr << "lf-bench-loop: " << error.what() << "\n";
    return false;
  }
}

// "full_n32_20hz": a file-name prefix for the run.
std::string run_file_stem(const LoopConfig& config) {
  std::ostringstream stem;
  stem << mode_name(config.mode) << "_n" << config.robots << "_" << config.rate_hz << "hz";
  if (config.executor == LoopExecutor::filtered) stem << "_filtered";
  return stem.str();
}

// The runs in order; the first one is recorded when `recorder` is given, failures dumped into
// `dump_directory` unless it is empty.
std::vector<LoopRun> run_all(const std::vector<LoopConfig>& configs, LoopRecorder* recorder,
                             const std::string& dump_directory, int dump_max) {
  std::vector<LoopRun> runs;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    ProgressLine progress(run_label(configs[i]));
    std::vector<LoopObserver*> observers{&progress};
    if (i == 0 && recorder != nullptr) observers.push_back(recorder);
    std::optional<FailureDump> dump;
    if (!dump_directory.empty()) {
      dump.emplace(dump_directory, run_file_stem(configs[i]), dump_max);
      observers.push_back(&*dump);
    }
    runs.push_back(run_closed_loop(configs[i], observers));
    if (!runs.back().setup_error.empty())
      std::cerr << "lf-bench-loop: " << run_label(configs[i])
                << ": arena not generated: " << runs.back().setup_error << "\n";
  }
  return runs;
}

std::string plot_title(const LoopConfig& c) {
  std::ostringstream title;
  title << "LF closed loop: " << c.arena.size.x() << "x" << c.arena.size.y() << "x"
        << c.arena.size.z() << " m arena, " << c.arena.poles << " poles, r=" << c.arena.agent_radius
        << " m, d=" << c.arena.travel_distance << " m, ";
  if (c.executor == LoopExecutor::filtered) {
    title << "filtered executor, disturbance " << c.filtered.position_gain * c.noise.sigma
          << " m/s^2";
  } else {
    title << "tracking noise " << 100 * c.noise.sigma << " cm";
  }
  return title.str();
}

bool write_outputs(const LoopBenchOptions& command, const Provenance& provenance,
                   const std::vector<LoopRun>& runs, const std::vector<LoopSummary>& summaries,
                   const std::string& report, const LoopRecorder* recorder) {
  bool ok = true;
  if (!command.out_md.empty())
    ok &= write_output(command.out_md, loop_markdown_document(provenance, report, runs));
  if (!command.out_json.empty())
    ok &= write_output(command.out_json, loop_results_json(provenance, runs, summaries));
  if (!command.out_svg.empty()) {
    const std::string caption =
        provenance.machine + " | " + provenance.date + " | commit " + provenance.commit;
    ok &= write_output(command.out_svg,
                       loop_plot_svg(runs, plot_title(runs.front().config), caption));
  }
  if (recorder != nullptr) ok &= write_output(command.record, recorder->to_json());
  return ok;
}

int exit_status(const std::vector<LoopRun>& runs, const std::vector<LoopSummary>& summaries,
                bool wrote) {
  bool bug = false, missed = false;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    bug |= !runs[i].invalid_plans.empty() || !runs[i].setup_error.empty();
    if (const auto target = target_for(summaries[i]))
      missed |= !target_shortfalls(summaries[i], *target).empty();
  }
  if (bug) std::cerr << "lf-bench-loop: BUGS FOUND (see PROBLEMS FOUND in the report)\n";
  if (bug) return 2;
  if (!wrote) return 1;
  return missed ? 3 : 0;
}

// Nothing for --help; throws base::UsageError naming the flag.
std::optional<LoopBenchOptions> parse_options(int argc, const char* const* argv) {
  LoopBenchOptions options;
  base::CommandLine cli(kUsage);
  add_run_flags(cli, options);
  add_output_flags(cli, options);
  if (!cli.parse(argc, argv)) return std::nullopt;
  if (!configurations(options)) throw base::UsageError("--n and --rate-hz lists differ in length");
  if (const std::string problem = output_problem(options); !problem.empty())
    throw base::UsageError(problem);
  return options;
}

int run(int argc, char** argv) {
  auto parsed = base::options_or_exit<LoopBenchOptions>("lf-bench-loop", kUsage,
                                                        [&] { return parse_options(argc, argv); });
  if (const int* exit_code = std::get_if<int>(&parsed)) return *exit_code;
  const LoopBenchOptions& command = std::get<LoopBenchOptions>(parsed);
  const auto pairs = configurations(command);
  Provenance provenance{machine_description(),     utc_timestamp(), git_commit(LF_BENCH_SOURCE_DIR),
                        shell_command(argc, argv), load_average(),  ""};
  const std::vector<LoopConfig> configs = loop_configs(command, *pairs);
  std::optional<LoopRecorder> recorder;
  if (!command.record.empty()) recorder.emplace(configs.front());
  const std::vector<LoopRun> runs =
      run_all(configs, recorder ? &*recorder : nullptr, command.dump_failures, command.dump_max);
  provenance.load_after = load_average();
  std::vector<LoopSummary> summaries;
  for (const LoopRun& loop_run : runs) summaries.push_back(summarize_loop_run(loop_run));
  const std::string report = loop_markdown_report(runs, summaries);
  std::cout << report << std::flush;
  const bool wrote =
      write_outputs(command, provenance, runs, summaries, report, recorder ? &*recorder : nullptr);
  return exit_status(runs, summaries, wrote);
}

}  // namespace
}  // namespace lf::bench

int main(int argc, char** argv) {
  return lf::bench::run(argc, argv);
}
