// lf-play-plan: stands in for the fleet server. Publishes each robot's path of an lf-plan solution
// on lf/plan (transient-local) and stays alive to serve it. Exit: 0 done, 2 bad usage, 3 failure.
#include <chrono>
#include <exception>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

#include "base/command_line.hpp"
#include "base/stop_signals.hpp"
#include "fleet_api/fleet_dds.hpp"
#include "sim_fleet/tools/player_options.hpp"
#include "sim_fleet/tools/solution_plans.hpp"

namespace {

std::vector<lf::fleet::PlanMessage> plans_or_usage_error(const lf::sim::PlayerOptions& options) {
  try {
    return lf::sim::plans_from_solution(options.instance, options.solution, options.timing);
  } catch (const std::invalid_argument& error) {
    throw lf::base::UsageError(
        std::string(options.solution_file).append(": ").append(error.what()));
  }
}

// Serves the plans until a stop signal or the duration: the transient-local writer must live.
void serve(lf::base::StopSignals& stop, const std::optional<double>& duration_s) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point end = duration_s
                                    ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                         std::chrono::duration<double>(*duration_s))
                                    : Clock::time_point::max();
  while (Clock::now() < end) {
    const auto left = std::min<Clock::duration>(end - Clock::now(), std::chrono::seconds(1));
    if (stop.wait_for(left)) return;
  }
}

// The options and the plans they name: a solution that does not fit the instance is bad usage.
struct Loaded {
  lf::sim::PlayerOptions options;
  std::vector<lf::fleet::PlanMessage> plans;
};

std::optional<Loaded> load(int argc, char** argv) {
  std::optional<lf::sim::PlayerOptions> options = lf::sim::parse_player_options(argc, argv);
  if (!options) return std::nullopt;
  std::vector<lf::fleet::PlanMessage> plans = plans_or_usage_error(*options);
  return Loaded{std::move(*options), std::move(plans)};
}

int run(int argc, char** argv) {
  // Before any thread: SIGINT and SIGTERM stay blocked everywhere and are collected here.
  lf::base::StopSignals stop;
  auto parsed = lf::base::options_or_exit<Loaded>("lf-play-plan", lf::sim::kPlayerUsage,
                                                  [&] { return load(argc, argv); });
  if (const int* exit = std::get_if<int>(&parsed)) return *exit;
  const auto& [player, plans] = std::get<Loaded>(parsed);
  lf::dds::Participant participant(player.domain);
  lf::dds::PlanWriter writer(participant);
  for (const lf::fleet::PlanMessage& plan : plans) writer.write(plan);
  if (!player.quiet) {
    std::ostringstream line;
    line << std::fixed << std::setprecision(3) << "published " << plans.size() << " plans (plan_id "
         << player.timing.plan_id << ", t0 " << lf::fleet::seconds(player.timing.t0) << " s, dt "
         << player.timing.dt << " s) on domain " << player.domain.domain_id
         << "; serving until stopped";
    lf::base::report_line("lf-play-plan", line.str());
  }
  serve(stop, player.duration_s);
  return lf::base::kToolDone;
}

}  // namespace

int main(int argc, char** argv) {
  return lf::base::tool_main("lf-play-plan", [&] { return run(argc, argv); });
}
