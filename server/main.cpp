// lf-server: the fleet server. Reads the fleet (an instance file: workspace, obstacles, map and
// the robots as agents), then plans, dispatches over DDS and serves the TCP/JSON API until SIGINT.
#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "base/command_line.hpp"
#include "base/text_file.hpp"
#include "base/tool_report.hpp"
#include "fleet_api/api_limits.hpp"
#include "fleet_api/domain_flags.hpp"
#include "planner/io/instance_json.hpp"
#include "server/fleet_server.hpp"
#include "server/server_flags.hpp"

namespace {

constexpr const char* kUsage =
    "usage: lf-server --fleet FILE [--listen ADDR:PORT] [--http ADDR:PORT] [--web-root DIR]\n"
    "                 [--db FILE] [--domain N]\n"
    "                 [--dds-network FILE] [--dds-identity NAME] [--max-participant-index N]\n"
    "                 [--rate-hz R] [--goal-mode asynchronous|synchronous] [--tokens FILE]\n"
    "                 [--record-problems DIR] [--robot-margin M] [--commit-ahead S]\n"
    "                 [--moving-margin M] [--moving-growth V] [--hold-seconds S]\n"
    "                 [--hold-spread F] [--turn-back-seconds S] [--prediction-horizon S]\n"
    "                 [--turn-back-spread F] [--stop-at-sides on|off]\n"
    "                 [--walk-back-from-sides on|off] [--step-aside on|off]\n"
    "                 [--refuges on|off] [--token-pause S] [--heartbeat-ms MS]\n"
    "                 [--telemetry-retention-h H] [--max-clients N]\n"
    "  --fleet    instance file (docs/instance-format.md): its agents are the robots\n"
    "  --listen   API address, default 127.0.0.1:7700 (loopback)\n"
    "  --http     the web view's address (docs/web.md): its page over HTTP and the API's\n"
    "             JSON lines over a WebSocket at /api; none by default\n"
    "  --web-root the web view's files, default those installed with lf-server\n"
    "  --db       SQLite mission history, default lf-missions.db (restored at start)\n"
    "  --telemetry-retention-h  hours of telemetry (robots' recorded states) the history keeps:\n"
    "             older ones are deleted every minute; default 168 (a week), from 0 to 87600\n"
    "             (0: kept for ever)\n"
    "  --domain   DDS domain id of the fleet, default 0\n"
    "  --dds-network  the DDS network (docs/deployment.md): interfaces, peers, multicast,\n"
    "             participant indices, security; default CYCLONEDDS_URI when set, else\n"
    "             loopback. --dds-identity: this participant's certificate in a secure one\n"
    "  --heartbeat-ms  longest time between two heartbeats on lf/heartbeat (the live obstacles;\n"
    "             agents take a server silent for 0.5 s as gone): 10 to 100, default 100\n"
    "  --rate-hz  replanning rate, default 10 (from 0.1 to 50, as set_planner)\n"
    "  --trigger  periodic (default: a replan every 1/rate), event (on goal, obstacle and\n"
    "             tracking changes, at most at the rate) or one_shot (each goal set planned\n"
    "             once and flown without replanning: the LF paper's one-shot baseline)\n"
    "  --goal-mode  asynchronous (default: a new goal becomes active at once) or synchronous\n"
    "             (new goals wait until every active goal is reached, then start together)\n"
    "  --tokens   token file ({\"tokens\": [{\"name\", \"token\", \"role\"}]}); none: open "
    "access\n"
    "  --max-clients  API clients at once, TCP and WebSocket together (docs/api.md, Limits):\n"
    "             one more is refused with rate_limited; default 1000, from 1 to 100000\n"
    "  --token-pause  seconds token checks are refused after too many wrong tokens on a\n"
    "             connection or from an address (docs/api.md, Limits); default 30, from 0.1\n"
    "             to 3600\n"
    "  --robot-margin  metres added to the fleet's radius for planning: room for tracking\n"
    "             error (default 0.05; less when a goal would not fit)\n"
    "  --commit-ahead  seconds a new plan keeps the current one after the planner's deadline,\n"
    "             so that it does not change what the agents' references are already steering\n"
    "             for (they read plans ahead: lf-agent 0.33 s for multirotors, 0.67 s for ground\n"
    "             robots); default 0.2, 0.5 for a planar fleet (ground robots), from 0 to 2\n"
    "  --moving-margin  metres added to reported moving obstacles (people): room for the\n"
    "             robots' tracking error around them (default 0.05, from 0 to 1)\n"
    "  --moving-growth  m/s a moving obstacle's radius grows along the plan, the uncertainty of\n"
    "             its constant-velocity prediction (default 0.05, from 0 to 2)\n"
    "  --hold-seconds  seconds a still copy of each moving obstacle stays where it is, in case\n"
    "             it stops (default 1, from 0 to 10; 0: none)\n"
    "  --hold-spread  the still copy's radius grows at this fraction of the obstacle's speed:\n"
    "             where it may be by then if it turns (default 0, from 0 to 2)\n"
    "  --turn-back-seconds  seconds a copy walking back lasts for one heading for a side of the\n"
    "             workspace (default 0.6, from 0 to 10; 0: none)\n"
    "  --turn-back-spread  the copy walking back grows at this fraction of the obstacle's\n"
    "             speed: people turn back at an angle (default 0.5, from 0 to 2)\n"

    "  --prediction-horizon  seconds moving obstacles are predicted ahead; a plan ends only\n"
    "             where resting stays clear that long (default 3, from 0.2 to 30)\n"
    "  --stop-at-sides  on (default): a moving obstacle heading for a side of the workspace is\n"
    "             predicted to stop there; off: to walk on through it\n"
    "  --refuges  on (default): a goal a moving obstacle will pass over is replaced, for the\n"
    "             plan, by the nearest clear spot in sight of it (a refuge); off: kept\n"
    "  --walk-back-from-sides  on (default): where a robot waits (its goal, or a refuge from\n"
    "             a person) also keeps clear of each one heading for a side walking back from\n"
    "             there the way they came; off: of the way there only\n"
    "  --step-aside  on: of a robot's steps that a person reaches anyway, the planner tries\n"
    "             those out of their way first and those towards them last; off: by the way to\n"
    "             the goal. Default: on for a planar fleet (ground robots), off for multirotors\n"
    "  --record-problems  write the problem of every replan that does not end solved to\n"
    "             DIR/problem-<plan id>.json (the first 10000), for post-mortems";

struct Arguments {
  std::string fleet, listen = "127.0.0.1:7700", db = "lf-missions.db", tokens, goal_mode,
                     record_problems, http, web_root;
  lf::server::PlanTrigger trigger = lf::server::LoopSettings{}.trigger;
  lf::dds::DomainConfig dds;
  double rate_hz = lf::server::LoopSettings{}.rate_hz;
  double robot_margin = lf::server::LoopSettings{}.robot_margin;
  double commit_ahead_s = lf::server::LoopSettings{}.commit_ahead_s;
  lf::server::MovingPrediction moving = lf::server::LoopSettings{}.moving;
  lf::planner::RefugeSettings refuge = lf::server::LoopSettings{}.refuge;
  double heartbeat_ms = static_cast<double>(lf::server::HeartbeatSettings{}.period.count());
  double telemetry_retention_h = 24 * 7;
  double max_clients = static_cast<double>(lf::server::ConnectionLimits{}.max_clients);
  double token_pause_s =
      std::chrono::duration<double>(lf::server::TokenAttemptLimits{}.pause).count();
  bool commit_ahead_given = false;  // else default_commit_ahead of the fleet
  std::optional<bool> step_aside;   // else default_step_aside_first of the fleet
};

// A flag whose value is a number within bounds, and where it goes.
struct NumericFlag {
  const char* flag;
  double low, high;
  const char* unit;
  double* value;
  bool whole = false;     // a count: fractions are refused
  bool* given = nullptr;  // set when the flag is given, for defaults that depend on the fleet
};

std::vector<NumericFlag> numeric_flags(Arguments& args) {
  return {
      {"--rate-hz", lf::api::kMinPlannerRateHz, lf::api::kMaxPlannerRateHz, "Hz", &args.rate_hz},
      {"--token-pause", 0.1, 3600, "seconds", &args.token_pause_s},
      {"--telemetry-retention-h", 0, 87600, "hours", &args.telemetry_retention_h},
      {"--max-clients", 1, 100000, "a whole number of clients", &args.max_clients, true},
      {"--robot-margin", 0, 1, "metres", &args.robot_margin},
      {"--commit-ahead", 0, 2, "seconds", &args.commit_ahead_s, false, &args.commit_ahead_given},
      {"--moving-margin", 0, 1, "metres", &args.moving.margin},
      {"--moving-growth", 0, 2, "m/s", &args.moving.radius_growth},
      {"--hold-seconds", 0, 10, "seconds", &args.moving.hold_seconds},
      {"--hold-spread", 0, 2, "a fraction of the speed", &args.moving.hold_spread},
      {"--turn-back-seconds", 0, 10, "seconds", &args.moving.turn_back_seconds},
      {"--turn-back-spread", 0, 2, "a fraction of the speed", &args.moving.turn_back_spread},
      {"--prediction-horizon", 0.2, 30, "seconds", &args.moving.horizon_s},
      // At most the 100 ms the agents are promised (fleet_api/README.md): faster only.
      {"--heartbeat-ms", 10, 100, "a whole number of milliseconds", &args.heartbeat_ms, true}};
}

// `value` as a number from low to high, or nothing.
std::optional<double> number_between(const std::string& value, double low, double high) {
  char* end = nullptr;
  const double number = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !(number >= low && number <= high)) return std::nullopt;
  return number;
}

// Sets the flag's value, or throws naming the flag and its range.
void set_number(const NumericFlag& numeric, const lf::base::FlagValue& value) {
  const auto number = number_between(value.text, numeric.low, numeric.high);
  if (!number || (numeric.whole && std::floor(*number) != *number)) {
    std::ostringstream message;
    message << "expected " << numeric.unit << " from " << numeric.low << " to " << numeric.high
            << ", got '" << value.text << "'";
    value.fail(message.str());
  }
  *numeric.value = *number;
  if (numeric.given) *numeric.given = true;
}

// An on/off flag's value.
bool on_off(const lf::base::FlagValue& value) {
  if (value.text != "on" && value.text != "off")
    value.fail("expected on or off, got '" + value.text + "'");
  return value.text == "on";
}

void add_text_flags(lf::base::CommandLine& cli, Arguments& args) {
  const auto text = [&cli](const char* flag, std::string& into) {
    cli.value(flag, [&into](const lf::base::FlagValue& v) { into = v.text; });
  };
  text("--fleet", args.fleet);
  text("--listen", args.listen);
  text("--db", args.db);
  text("--record-problems", args.record_problems);
  text("--tokens", args.tokens);
  text("--http", args.http);
  text("--web-root", args.web_root);
}

void add_choice_flags(lf::base::CommandLine& cli, Arguments& args) {
  const auto on_off_flag = [&cli](const char* flag, bool& into) {
    cli.value(flag, [&into](const lf::base::FlagValue& v) { into = on_off(v); });
  };
  on_off_flag("--stop-at-sides", args.moving.stop_at_sides);
  on_off_flag("--refuges", args.refuge.move_goals);
  on_off_flag("--walk-back-from-sides", args.refuge.walk_back_from_sides);
  cli.value("--step-aside", [&args](const lf::base::FlagValue& v) { args.step_aside = on_off(v); });
  cli.value("--trigger", [&args](const lf::base::FlagValue& v) {
    const auto trigger = lf::api::parse_planner_trigger(v.text);
    if (!trigger) v.fail("expected " + lf::api::planner_trigger_names() + ", got '" + v.text + "'");
    args.trigger = *trigger;
  });
  cli.value("--goal-mode", [&args](const lf::base::FlagValue& v) {
    if (v.text != "asynchronous" && v.text != "synchronous")
      v.fail("expected asynchronous or synchronous, got '" + v.text + "'");
    args.goal_mode = v.text;
  });
}

// Nothing for --help; throws lf::base::UsageError naming the flag.
std::optional<Arguments> parse(int argc, const char* const* argv) {
  Arguments args;
  lf::base::CommandLine cli(kUsage);
  lf::dds::add_domain_flags(cli, args.dds);
  for (const NumericFlag& numeric : numeric_flags(args)) {
    cli.value(numeric.flag, [numeric](const lf::base::FlagValue& v) { set_number(numeric, v); });
  }
  add_text_flags(cli, args);
  add_choice_flags(cli, args);
  if (!cli.parse(argc, argv)) return std::nullopt;
  if (args.fleet.empty()) throw lf::base::UsageError("--fleet: required");
  return args;
}

std::filesystem::path web_root(const Arguments& args) {
  return args.web_root.empty() ? lf::server::default_web_root()
                               : std::filesystem::path(args.web_root);
}

}  // namespace

int main(int argc, char** argv) {
  auto parsed =
      lf::base::options_or_exit<Arguments>("lf-server", kUsage, [&] { return parse(argc, argv); });
  if (const int* exit_code = std::get_if<int>(&parsed)) return *exit_code;
  const Arguments& args = std::get<Arguments>(parsed);
  const auto listen = lf::server::split_address_port(args.listen);
  if (!listen) {
    return lf::base::report_usage_error(
        "lf-server", "--listen: expected ADDRESS:PORT, got '" + args.listen + "'");
  }
  const auto http = lf::server::split_address_port(args.http);
  if (!args.http.empty() && !http) {
    return lf::base::report_usage_error("lf-server",
                                        "--http: expected ADDRESS:PORT, got '" + args.http + "'");
  }
  if (!args.web_root.empty() && args.http.empty())
    return lf::base::report_usage_error("lf-server", "--web-root: only with --http");
  // Signals are taken by a watcher thread with sigwait, not by a handler.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  try {
    lf::server::ServerOptions options;
    options.fleet = lf::planner::read_instance_file(args.fleet);
    options.listen_address = listen->first;
    options.port = listen->second;
    options.database = args.db;
    options.connection_limits.max_clients = static_cast<std::size_t>(args.max_clients);
    options.telemetry_retention =
        std::chrono::milliseconds(std::llround(args.telemetry_retention_h * 3600 * 1000));
    if (http) options.http = lf::server::HttpOptions{http->first, http->second, web_root(args)};
    options.dds = args.dds;
    // A replan's plans go out together (DdsBridge and the heartbeat flush after their writes).
    options.dds.write_batching = true;
    options.heartbeat.period = std::chrono::milliseconds(std::llround(args.heartbeat_ms));
    options.planner.rate_hz = args.rate_hz;
    options.planner.trigger = args.trigger;
    options.record_problems_dir = args.record_problems;
    options.planner.robot_margin = args.robot_margin;
    options.planner.commit_ahead_s = args.commit_ahead_given
                                         ? args.commit_ahead_s
                                         : lf::server::default_commit_ahead(options.fleet);
    options.planner.moving = args.moving;
    options.planner.refuge = args.refuge;
    options.planner.step_aside_first =
        args.step_aside.value_or(lf::server::default_step_aside_first(options.fleet));
    if (args.goal_mode == "synchronous")
      options.model.goal_mode = lf::server::GoalMode::synchronous;
    options.token_attempts.pause =
        std::chrono::milliseconds(std::llround(args.token_pause_s * 1000));
    if (!args.tokens.empty())
      options.access = lf::api::AccessControl(
          lf::api::parse_token_config(lf::base::read_text_file(args.tokens, args.tokens)));
    lf::server::FleetServer server(std::move(options));
    std::cerr << "lf-server: " << args.fleet << ", listening on " << listen->first << ":"
              << server.port() << ", DDS domain " << args.dds.domain_id << " ("
              << lf::dds::describe_network(args.dds) << "), history in " << args.db << "\n";
    if (const auto port = server.http_port())
      std::cerr << "lf-server: web view on http://" << http->first << ":" << *port << "/\n";
    if (args.tokens.empty() && !lf::server::is_loopback(listen->first))
      std::cerr << "lf-server: warning: the API listens on " << listen->first
                << " with open access (no --tokens): anyone who reaches it can command the fleet\n";
    std::thread watcher([&] {
      int signal = 0;
      sigwait(&signals, &signal);
      std::cerr << "lf-server: stopping (signal " << signal << ")\n";
      server.stop();
    });
    server.run();
    pthread_kill(watcher.native_handle(), SIGTERM);  // wakes the watcher if no signal came
    watcher.join();
  } catch (const std::exception& error) {
    std::cerr << "lf-server: " << error.what() << "\n";
    return 2;
  }
  return 0;
}
