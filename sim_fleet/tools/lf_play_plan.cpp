// lf-play-plan: stands in for the fleet server. Publishes each robot's path of an lf-plan solution
// on lf/plan (transient-local) and stays alive to serve it. Exit: 0 done, 2 bad usage, 3 failure.
#include <chrono>
#include <exception>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

#include "control_agents/tools/command_line.hpp"
#include "control_agents/tools/stop_signals.hpp"
#include "fleet_api/fleet_dds.hpp"
#include "sim_fleet/tools/player_options.hpp"
#include "sim_fleet/tools/solution_plans.hpp"

namespace {

enum ExitCode : int { kDone = 0, kBadUsage = 2, kFailure = 3 };

void report(const std::string& message) {
  lf::control::report_line("lf-play-plan", message);
}

std::vector<lf::fleet::PlanMessage> plans_or_usage_error(const lf::sim::PlayerOptions& options) {
  try {
    return lf::sim::plans_from_solution(options.instance, options.solution, options.timing);
  } catch (const std::invalid_argument& error) {
    throw lf::control::UsageError(
        std::string(options.solution_file).append(": ").append(error.what()));
  }
}

// Serves the plans until a stop signal or the duration: the transient-local writer must live.
void serve(lf::control::StopSignals& stop, const std::optional<double>& duration_s) {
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

int run(int argc, char** argv) {
  // Before any thread: SIGINT and SIGTERM stay blocked everywhere and are collected here.
  lf::control::StopSignals stop;
  std::optional<lf::sim::PlayerOptions> options;
  std::vector<lf::fleet::PlanMessage> plans;
  try {
    options = lf::sim::parse_player_options(argc, argv);
    if (options) plans = plans_or_usage_error(*options);
  } catch (const lf::control::UsageError& error) {
    report(error.what());
    std::cerr << lf::sim::kPlayerUsage << '\n';
    return kBadUsage;
  }
  if (!options) {
    std::cout << lf::sim::kPlayerUsage << '\n';
    return kDone;
  }
  lf::dds::Participant participant(options->domain);
  lf::dds::PlanWriter writer(participant);
  for (const lf::fleet::PlanMessage& plan : plans) writer.write(plan);
  if (!options->quiet) {
    std::ostringstream line;
    line << std::fixed << std::setprecision(3) << "published " << plans.size() << " plans (plan_id "
         << options->timing.plan_id << ", t0 " << lf::fleet::seconds(options->timing.t0)
         << " s, dt " << options->timing.dt << " s) on domain " << options->domain.domain_id
         << "; serving until stopped";
    report(line.str());
  }
  serve(stop, options->duration_s);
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
