// lf-allocator-example: a task allocator in a page, the FleetClient documentation by example.
// Connects, prints the fleet, sends each robot to the next one's place, prints goal events.
#include <algorithm>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "base/command_line.hpp"
#include "base/stop_signals.hpp"
#include "clients/fleet_client.hpp"

namespace {

using namespace std::chrono_literals;

constexpr const char* kUsage =
    "usage: lf-allocator-example [--server HOST:PORT] [--token TOKEN] [--robots N|ID,ID,...]\n"
    "                            [--wait-s S] [--timeout-s S]\n"
    "  Gives each chosen robot the place of the next one (of its kind) as its goal and prints\n"
    "  the goal events until every goal is reached. --server defaults to 127.0.0.1:7700,\n"
    "  --robots to the whole fleet; robots must report a state within --wait-s (10),\n"
    "  goals be reached within --timeout-s (60). Exit: 0 all reached, 2 bad usage, 3 failure.";

struct Options {
  lf::clients::ClientOptions client;
  std::size_t robot_count = 0;  // 0: every robot (unless ids are given)
  std::vector<std::string> robot_ids;
  std::chrono::duration<double> wait{10.0};
  std::chrono::duration<double> timeout{60.0};
};

std::optional<Options> parse_options(int argc, char** argv) {
  Options options;
  options.client.client_name = "lf-allocator-example";
  lf::base::CommandLine cli(kUsage);
  cli.value("--server", [&](const lf::base::FlagValue& v) {
    const auto colon = v.text.rfind(':');
    if (colon == std::string::npos || colon == 0)
      v.fail(std::string("expected HOST:PORT, got '").append(v.text).append("'"));
    options.client.host = v.text.substr(0, colon);
    options.client.port = static_cast<unsigned short>(
        lf::base::FlagValue{v.flag, v.text.substr(colon + 1)}.integer(1, 65535));
  });
  cli.value("--token", [&](const lf::base::FlagValue& v) { options.client.token = v.text; });
  cli.value("--robots", [&](const lf::base::FlagValue& v) {
    if (v.text.find_first_not_of("0123456789") == std::string::npos) {
      options.robot_count = static_cast<std::size_t>(v.integer(1, 10000));
    } else {
      options.robot_ids = v.list();
    }
  });
  cli.value("--wait-s", [&](const lf::base::FlagValue& v) {
    options.wait = decltype(options.wait)(v.positive());
  });
  cli.value("--timeout-s", [&](const lf::base::FlagValue& v) {
    options.timeout = decltype(options.timeout)(v.positive());
  });
  if (!cli.parse(argc, argv)) return std::nullopt;
  return options;
}

std::string seconds(std::chrono::duration<double> duration) {
  std::ostringstream out;
  out << duration.count() << " s";
  return out.str();
}

std::string text(const Eigen::Vector3d& p) {
  std::ostringstream out;
  out.precision(3);
  out << '[' << p.x() << ", " << p.y() << ", " << p.z() << ']';
  return out.str();
}

// The robots the options name, in fleet order.
std::vector<lf::clients::RobotSnapshot> chosen(const lf::clients::FleetSnapshot& fleet,
                                               const Options& options) {
  std::vector<lf::clients::RobotSnapshot> robots;
  for (const std::string& id : options.robot_ids) {
    const auto* robot = fleet.robot(id);
    if (!robot)
      throw lf::base::UsageError(
          std::string("--robots: no robot '").append(id).append("' in the fleet"));
    robots.push_back(*robot);
  }
  if (options.robot_ids.empty()) robots = fleet.robots;
  if (options.robot_count > 0) robots.resize(std::min(robots.size(), options.robot_count));
  return robots;
}

// Polls the fleet until every chosen robot has reported a state with a pose, or `wait` has passed:
// an agent that has no pose yet (lf-sim not started) reports failsafe at the origin, which is no
// place to send another robot.
std::vector<lf::clients::RobotSnapshot> wait_for_robots(lf::clients::FleetClient& client,
                                                        const Options& options,
                                                        lf::base::StopSignals& stop) {
  const auto deadline = std::chrono::steady_clock::now() + options.wait;
  for (;;) {
    auto robots = chosen(client.get_state(), options);
    const auto unseen = std::find_if(robots.begin(), robots.end(), [](const auto& r) {
      return !r.seen || r.status == "failsafe";
    });
    if (unseen == robots.end()) return robots;
    if (std::chrono::steady_clock::now() > deadline) {
      throw std::runtime_error(std::string("robot ")
                                   .append(unseen->id)
                                   .append(" reported no state within ")
                                   .append(seconds(options.wait))
                                   .append(" (are lf-agent and lf-sim running?)"));
    }
    if (stop.wait_for(200ms)) return {};
  }
}

// Robot i goes to where robot i+1 of the same kind is (its own place if it is alone).
std::vector<lf::clients::GoalRequest> rotated_goals(
    const std::vector<lf::clients::RobotSnapshot>& robots) {
  std::vector<lf::clients::GoalRequest> goals;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    std::size_t next = (i + 1) % robots.size();
    while (robots[next].kind != robots[i].kind) next = (next + 1) % robots.size();
    goals.push_back({robots[i].id, robots[next].position});
  }
  return goals;
}

int run(int argc, char** argv) {
  lf::base::StopSignals stop;  // before any thread: FleetClient starts one
  auto parsed = lf::base::options_or_exit<Options>("lf-allocator-example", kUsage,
                                                   [&] { return parse_options(argc, argv); });
  if (const int* exit = std::get_if<int>(&parsed)) return *exit;
  const Options& options = std::get<Options>(parsed);

  // 1. Connect (hello with the token) and print the fleet.
  lf::clients::FleetClient client(options.client);
  const lf::clients::SessionInfo session = client.session();
  std::cout << "connected to " << session.server << ' ' << session.version << " as " << session.role
            << ": " << session.fleet.robots << " robots, planner " << session.fleet.planner << '\n';
  std::vector<lf::clients::RobotSnapshot> robots;
  try {
    robots = wait_for_robots(client, options, stop);
  } catch (const lf::base::UsageError& error) {  // --robots names a robot the fleet does not have
    return lf::base::report_usage_error("lf-allocator-example", error.what());
  }
  if (robots.empty()) return lf::base::kToolDone;  // stopped by a signal
  for (const auto& robot : robots) {
    std::cout << "  " << robot.id << "  " << robot.kind << "  " << robot.status << "  at "
              << text(robot.position) << '\n';
  }

  // 2. Watch goal events (callbacks run on the client's reader thread), then set the goals.
  std::mutex mutex;
  std::map<std::int64_t, std::string> ended;  // goal id -> reached, failed or cancelled
  std::vector<std::string> ids;
  for (const auto& robot : robots) ids.push_back(robot.id);
  client.on_goal_event(
      [&](const lf::clients::GoalEvent& event) {
        std::cout << "goal " << event.goal_id << " of " << event.robot << ": "
                  << event.from.value_or("new") << " -> " << event.to
                  << (event.reason.empty() ? "" : " ") << event.reason << std::endl;
        const std::lock_guard lock(mutex);
        if (event.to == "reached" || event.to == "failed" || event.to == "cancelled") {
          ended[event.goal_id] = event.to;
        }
      },
      ids);
  client.on_connection([](bool up) {
    std::cout << (up ? "reconnected to lf-server" : "lost lf-server; reconnecting") << std::endl;
  });
  const auto acks = client.set_goals(rotated_goals(robots));
  for (const auto& ack : acks) {
    std::cout << "goal " << ack.goal_id << " for " << ack.robot << " (" << ack.state << ")\n";
  }

  // 3. Wait until every goal has ended (or a timeout, or SIGINT/SIGTERM).
  const auto deadline = std::chrono::steady_clock::now() + options.timeout;
  for (;;) {
    std::size_t reached = 0;
    {
      const std::lock_guard lock(mutex);
      for (const auto& ack : acks) {
        const auto found = ended.find(ack.goal_id);
        if (found == ended.end()) continue;
        if (found->second != "reached") {
          throw std::runtime_error(std::string("goal ")
                                       .append(std::to_string(ack.goal_id))
                                       .append(" of ")
                                       .append(ack.robot)
                                       .append(" ")
                                       .append(found->second));
        }
        ++reached;
      }
    }
    if (reached == acks.size()) {
      std::cout << "all " << reached << " goals reached\n";
      return lf::base::kToolDone;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      throw std::runtime_error(std::to_string(reached)
                                   .append(" of ")
                                   .append(std::to_string(acks.size()))
                                   .append(" goals reached within ")
                                   .append(seconds(options.timeout))
                                   .append(" (see lfctl status)"));
    }
    if (stop.wait_for(100ms)) return lf::base::kToolDone;
  }
}

}  // namespace

int main(int argc, char** argv) {
  return lf::base::tool_main("lf-allocator-example", [&] { return run(argc, argv); });
}
