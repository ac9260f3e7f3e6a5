// lf-agent: the control agents of one or many robots in one process, over Cyclone DDS (lf/pose
// and lf/plan in, lf/command and lf/robot_state out). Exit: 0 stopped, 2 bad usage, 3 failure.
#include <exception>
#include <iostream>
#include <string>

#include "base/command_line.hpp"
#include "base/stop_signals.hpp"
#include "control_agents/tools/agent_node.hpp"
#include "control_agents/tools/agent_options.hpp"

namespace {

int run(int argc, char** argv) {
  // Before any thread: SIGINT and SIGTERM stay blocked everywhere and are collected here.
  lf::base::StopSignals stop;
  auto parsed = lf::base::options_or_exit<lf::control::AgentNodeOptions>(
      "lf-agent", lf::control::kAgentUsage,
      [&] { return lf::control::parse_agent_options(argc, argv); });
  if (const int* exit = std::get_if<int>(&parsed)) return *exit;
  auto options = std::get<lf::control::AgentNodeOptions>(parsed);
  // A control tick's commands and states go out together (AgentNode flushes once per tick).
  options.domain.write_batching = true;
  lf::control::AgentNode node(options);
  const lf::control::AgentRunStats stats = node.run(stop);
  if (!options.quiet) {
    std::cerr << "lf-agent: stopped after " << stats.wall_s << " s: " << stats.poses << " poses, "
              << stats.steps << " commands, " << stats.rejected << " samples rejected\n";
  }
  return lf::base::kToolDone;
}

}  // namespace

int main(int argc, char** argv) {
  return lf::base::tool_main("lf-agent", [&] { return run(argc, argv); });
}
