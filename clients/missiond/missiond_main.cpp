// lf-missiond: the lifelong mission daemon. Keeps a fleet busy with goals over lf-server's TCP
// API, as in the LF paper's experiments (async, sync, follow). Exit: 0 done, 2 bad usage, 3
// failure.
#include "base/command_line.hpp"
#include "base/stop_signals.hpp"
#include "clients/missiond/mission_factory.hpp"
#include "clients/missiond/mission_runner.hpp"
#include "clients/missiond/missiond_options.hpp"

namespace {

int run(int argc, char** argv) {
  // Before any thread (FleetClient's reader): SIGINT and SIGTERM stay blocked and are collected.
  lf::base::StopSignals stop;
  auto parsed = lf::base::options_or_exit<lf::missions::MissiondOptions>(
      "lf-missiond", lf::missions::kMissiondUsage,
      [&] { return lf::missions::parse_missiond_options(argc, argv); });
  if (const int* exit = std::get_if<int>(&parsed)) return *exit;
  const auto& options = std::get<lf::missions::MissiondOptions>(parsed);
  const auto mission = lf::missions::make_mission(options);
  lf::missions::MissionRunner runner(options, *mission, stop);
  return runner.run();
}

}  // namespace

int main(int argc, char** argv) {
  return lf::base::tool_main("lf-missiond", [&] { return run(argc, argv); });
}
