// lf-sim: the simulated fleet of an instance over Cyclone DDS (lf/pose out, lf/command in), in
// real time or lock-step, with a summary at the end. Exit: 0 done, 2 bad usage, 3 failure.
#include <exception>
#include <iostream>
#include <string>

#include "control_agents/tools/command_line.hpp"
#include "control_agents/tools/stop_signals.hpp"
#include "planner/io/instance_json.hpp"
#include "sim_fleet/tools/sim_node.hpp"
#include "sim_fleet/tools/sim_options.hpp"
#include "sim_fleet/tools/sim_summary.hpp"

namespace {

enum ExitCode : int { kDone = 0, kBadUsage = 2, kFailure = 3 };

void report(const std::string& message) {
  lf::control::report_line("lf-sim", message);
}

void write_outputs(const lf::sim::SimNode& node, const lf::sim::SimNodeOptions& options) {
  const nlohmann::json summary = node.summary();
  if (options.record_file) {
    lf::planner::write_text_file(*options.record_file, node.simulator().recording_json().dump());
  }
  if (options.summary_file) lf::planner::write_text_file(*options.summary_file, summary.dump(2));
  if (options.summary_format == lf::sim::SummaryFormat::markdown) {
    std::cout << lf::sim::summary_markdown(summary);
  } else {
    std::cout << summary.dump(2) << '\n';
  }
}

int run(int argc, char** argv) {
  // Before any thread: SIGINT and SIGTERM stay blocked everywhere and are collected here.
  lf::control::StopSignals stop;
  std::optional<lf::sim::SimNodeOptions> options;
  try {
    options = lf::sim::parse_sim_options(argc, argv);
  } catch (const lf::control::UsageError& error) {
    report(error.what());
    std::cerr << lf::sim::kSimUsage << '\n';
    return kBadUsage;
  }
  if (!options) {
    std::cout << lf::sim::kSimUsage << '\n';
    return kDone;
  }
  lf::sim::SimNode node(*options);
  node.run(stop);
  write_outputs(node, *options);
  return kDone;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& error) {
    report(error.what());
    return kFailure;
  }
}
