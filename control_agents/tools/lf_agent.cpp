// lf-agent: the control agents of one or many robots in one process, over Cyclone DDS (lf/pose
// and lf/plan in, lf/command and lf/robot_state out). Exit: 0 stopped, 2 bad usage, 3 failure.
#include <exception>
#include <iostream>
#include <string>

#include "control_agents/tools/agent_node.hpp"
#include "control_agents/tools/agent_options.hpp"
#include "control_agents/tools/command_line.hpp"
#include "control_agents/tools/stop_signals.hpp"

namespace {

enum ExitCode : int { kStopped = 0, kBadUsage = 2, kFailure = 3 };

void report(const std::string& message) {
  lf::control::report_line("lf-agent", message);
}

int run(int argc, char** argv) {
  // Before any thread: SIGINT and SIGTERM stay blocked everywhere and are collected here.
  lf::control::StopSignals stop;
  std::optional<lf::control::AgentNodeOptions> options;
  try {
    options = lf::control::parse_agent_options(argc, argv);
  } catch (const lf::control::UsageError& error) {
    report(error.what());
    std::cerr << lf::control::kAgentUsage << '\n';
    return kBadUsage;
  }
  if (!options) {
    std::cout << lf::control::kAgentUsage << '\n';
    return kStopped;
  }
  lf::control::AgentNode node(*options);
  const lf::control::AgentRunStats stats = node.run(stop);
  if (!options->quiet) {
    std::cerr << "lf-agent: stopped after " << stats.wall_s << " s: " << stats.poses << " poses, "
              << stats.steps << " commands, " << stats.rejected << " samples rejected\n";
  }
  return kStopped;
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
