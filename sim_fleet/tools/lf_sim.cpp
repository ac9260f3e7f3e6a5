// lf-sim: the simulated fleet of an instance over Cyclone DDS (lf/pose out, lf/command in), in
// real time or lock-step, with a summary at the end. Exit: 0 done, 2 bad usage, 3 failure.
#include <exception>
#include <iostream>
#include <string>

#include "base/command_line.hpp"
#include "base/stop_signals.hpp"
#include "base/text_file.hpp"
#include "sim_fleet/tools/sim_node.hpp"
#include "sim_fleet/tools/sim_options.hpp"
#include "sim_fleet/tools/sim_summary.hpp"

namespace {

void write_outputs(const lf::sim::SimNode& node, const lf::sim::SimNodeOptions& options) {
  const nlohmann::json summary = node.summary();
  if (options.record_file) {
    lf::base::write_text_file(*options.record_file, node.simulator().recording_json().dump());
  }
  if (options.summary_file) lf::base::write_text_file(*options.summary_file, summary.dump(2));
  if (options.summary_format == lf::sim::SummaryFormat::markdown) {
    std::cout << lf::sim::summary_markdown(summary);
  } else {
    std::cout << summary.dump(2) << '\n';
  }
}

int run(int argc, char** argv) {
  // Before any thread: SIGINT and SIGTERM stay blocked everywhere and are collected here.
  lf::base::StopSignals stop;
  auto parsed = lf::base::options_or_exit<lf::sim::SimNodeOptions>(
      "lf-sim", lf::sim::kSimUsage, [&] { return lf::sim::parse_sim_options(argc, argv); });
  if (const int* exit = std::get_if<int>(&parsed)) return *exit;
  auto options = std::get<lf::sim::SimNodeOptions>(parsed);
  // A frame's poses of every robot go out together (SimNode flushes once per frame).
  options.domain.write_batching = true;
  lf::sim::SimNode node(options);
  node.run(stop);
  write_outputs(node, options);
  return lf::base::kToolDone;
}

}  // namespace

int main(int argc, char** argv) {
  return lf::base::tool_main("lf-sim", [&] { return run(argc, argv); });
}
