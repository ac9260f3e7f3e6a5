// One launch of the fleet: prepares the output directory and fleet, starts lf-server, lf-agent,
// lf-sim and lf-missiond in process groups of their own, waits for the robots, runs for the
// duration (or until a stop signal) while showing the board or progress and the logs, and stops
// everything in order: lf-missiond, lf-sim, lf-agent, lf-server.
#include "launcher/fleet_launch.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <ostream>
#include <stdexcept>

#include "launcher/fleet_status_board.hpp"
#include "launcher/log_tail.hpp"
#include "planner/io/instance_json.hpp"

namespace lf::launcher {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr auto kAppearTimeout = 60s;  // DDS discovery and the agents' first states
constexpr auto kTick = 250ms;         // the run loop's period
constexpr auto kPollPeriod = 500ms;   // get_state
constexpr double kProgressPeriodS = 10;
constexpr std::size_t kBoardWidth = 110;  // log lines under the board are cut to this

storage::TimeMs unix_ms_now() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

json read_json_or_null(const fs::path& file) {
  std::ifstream stream(file);
  if (!stream) return nullptr;
  try {
    return json::parse(stream);
  } catch (const json::exception&) {
    return nullptr;
  }
}

std::string exit_text(const FleetProcess& process) {
  std::string text = std::string(process.name()).append(" exited");
  if (process.exit_code()) text.append(" with code ").append(std::to_string(*process.exit_code()));
  text.append(" (log ").append(process.log().string());
  const std::vector<std::string> last = last_lines(process.log(), 1);
  if (!last.empty()) text.append(": ").append(last.front());
  return text.append(")");
}

// The processes and the live view of one launch, torn down in reverse order by RAII.
class FleetRunner {
 public:
  FleetRunner(const FleetLaunch& launch, base::StopSignals& stop, std::ostream& display)
      : launch_(launch), options_(launch.options), stop_(stop), display_(display) {}

  LaunchResult run();

 private:
  fs::path out(const std::string& name) const { return launch_.out_dir / name; }
  std::string address() const {
    return std::string("127.0.0.1:").append(std::to_string(options_.port));
  }
  void say(const std::string& line) {
    if (!options_.quiet) display_ << launch_.tool << ": " << line << "\n" << std::flush;
  }
  void start(const std::string& name, const std::vector<std::string>& arguments,
             std::chrono::seconds grace);
  // Appends --dds-network FILE when the launch has one.
  void add_network(std::vector<std::string>& arguments) const;
  void start_server();
  void start_fleet();
  void start_missions();
  bool wait_for_robots();
  void measure();
  void follow_logs();
  void show(double elapsed_s);
  void finish();
  bool failed() {
    if (const FleetProcess* exited = processes_.first_exited()) {
      result_.stopped_by = "failure";
      result_.failure = exit_text(*exited);
      return true;
    }
    return false;
  }

  const FleetLaunch& launch_;
  const LaunchOptions& options_;
  base::StopSignals& stop_;
  std::ostream& display_;
  FleetProcessSet processes_;
  ProcSampler sampler_;
  std::vector<LogFollower> logs_;
  std::unique_ptr<FleetMonitor> monitor_;
  Clock::time_point sim_started_{}, window_started_{};
  double next_progress_s_ = kProgressPeriodS;
  int board_lines_ = 0;
  LaunchResult result_;
};

void FleetRunner::start(const std::string& name, const std::vector<std::string>& arguments,
                        std::chrono::seconds grace) {
  const fs::path log = out(std::string(name).append(".log"));
  const FleetProcess& process = processes_.start(name, arguments, log, grace);
  sampler_.add(name, process.pid());
  logs_.emplace_back(name, log);
  say(std::string("started ")
          .append(name)
          .append(" (pid ")
          .append(std::to_string(process.pid()))
          .append(", log ")
          .append(log.string())
          .append(")"));
}

void FleetRunner::add_network(std::vector<std::string>& arguments) const {
  if (!options_.dds_network.empty())
    arguments.insert(arguments.end(), {"--dds-network", options_.dds_network});
}

void FleetRunner::start_server() {
  std::vector<std::string> server{launch_.binaries.server.string(),
                                  "--fleet",
                                  launch_.fleet_file.string(),
                                  "--listen",
                                  address(),
                                  "--db",
                                  launch_.db_file.string(),
                                  "--domain",
                                  std::to_string(options_.domain),
                                  "--rate-hz",
                                  std::to_string(options_.rate_hz),
                                  "--goal-mode",
                                  options_.server_goal_mode()};
  add_network(server);
  server.insert(server.end(), options_.server_arguments.begin(), options_.server_arguments.end());
  start("lf-server", server, 15s);
}

void FleetRunner::start_fleet() {
  std::vector<std::string> agent = {launch_.binaries.agent.string(), "--fleet",
                                    launch_.fleet_file.string(),     "--domain",
                                    std::to_string(options_.domain), "--quiet"};
  add_network(agent);
  agent.insert(agent.end(), options_.agent_arguments.begin(), options_.agent_arguments.end());
  start("lf-agent", agent, 10s);
  std::vector<std::string> sim = {launch_.binaries.sim.string(), launch_.fleet_file.string(),
                                  "--domain", std::to_string(options_.domain), "--seed",
                                  std::to_string(options_.seed), "--summary-out",
                                  out("sim-summary.json").string(),
                                  // The log gets the summary's table; the file keeps the JSON.
                                  "--summary-format", "markdown", "--quiet"};
  if (options_.pedestrians > 0)
    sim.insert(sim.end(), {"--random-pedestrians", std::to_string(options_.pedestrians),
                           "--pedestrian-accel", std::to_string(options_.pedestrian_accel)});
  if (!options_.pedestrian_file.empty())
    sim.insert(sim.end(), {"--pedestrians", fs::absolute(options_.pedestrian_file).string()});
  if (options_.pedestrians > 0 || !options_.pedestrian_file.empty())
    sim.insert(sim.end(), {"--report-obstacles", address()});
  add_network(sim);
  sim.insert(sim.end(), options_.sim_arguments.begin(), options_.sim_arguments.end());
  // Writing the recording of a long run takes a while after SIGINT.
  start("lf-sim", sim, 60s);
  sim_started_ = Clock::now();
}

void FleetRunner::start_missions() {
  result_.goal_source = "lf-missiond";
  std::vector<std::string> missiond = {launch_.binaries.missiond.string(),
                                       "--server",
                                       address(),
                                       "--fleet",
                                       launch_.fleet_file.string(),
                                       "--mode",
                                       missions::to_string(options_.mode),
                                       "--seed",
                                       std::to_string(options_.seed),
                                       "--summary-out",
                                       out("missiond-summary.json").string(),
                                       "--quiet"};
  missiond.insert(missiond.end(), options_.missiond_arguments.begin(),
                  options_.missiond_arguments.end());
  start("lf-missiond", missiond, 10s);
}

bool FleetRunner::wait_for_robots() {
  const auto deadline = Clock::now() + kAppearTimeout;
  const int robots = static_cast<int>(launch_.fleet.agents.size());
  int seen = -1;
  while (Clock::now() < deadline) {
    if (stop_.wait_for(kTick)) {
      result_.stopped_by = "signal";
      return false;
    }
    if (failed()) return false;
    const std::optional<clients::FleetSnapshot> state = monitor_->poll();
    if (!state) continue;
    const int now_seen = FleetMonitor::robots_seen(*state);
    if (now_seen != seen && !options_.live)
      say(std::to_string(now_seen).append("/").append(std::to_string(robots)).append(" robots up"));
    seen = now_seen;
    if (seen == robots) {
      monitor_->start_measurement(*state);
      return true;
    }
  }
  result_.stopped_by = "failure";
  result_.failure = std::string("only ")
                        .append(std::to_string(std::max(seen, 0)))
                        .append(" of ")
                        .append(std::to_string(robots))
                        .append(" robots appeared in get_state within 60 s (logs in ")
                        .append(launch_.out_dir.string())
                        .append(")");
  return false;
}

// --logs: new log lines as they come, or under the board the newest of each log.
void FleetRunner::follow_logs() {
  if (!options_.logs || options_.quiet) return;
  for (LogFollower& log : logs_)
    for (const std::string& line : log.new_lines())
      if (!options_.live) display_ << "[" << log.name() << "] " << line << "\n";
  display_ << std::flush;
}

void FleetRunner::show(double elapsed_s) {
  if (options_.quiet) return;
  follow_logs();
  const LiveStatus& status = monitor_->status();
  if (options_.live) {
    BoardContext context{
        missions::to_string(options_.mode),
        options_.rate_hz,
        options_.duration_s,
        std::string("Ctrl-C stops the fleet; logs in ").append(launch_.out_dir.string()),
        {}};
    if (options_.logs)
      for (const LogFollower& log : logs_)
        context.log_lines.push_back(
            clipped(std::string("[")
                        .append(log.name())
                        .append("] ")
                        .append(log.newest().empty() ? std::string("(nothing yet)") : log.newest()),
                    kBoardWidth));
    const std::string board = status_board(status, sampler_.usage(), context);
    display_ << redraw(board, board_lines_) << std::flush;
    board_lines_ = static_cast<int>(std::count(board.begin(), board.end(), '\n'));
  } else if (elapsed_s >= next_progress_s_) {
    next_progress_s_ += kProgressPeriodS;
    display_ << progress_line(launch_.tool, status) << std::flush;
  }
}

void FleetRunner::measure() {
  window_started_ = Clock::now();
  result_.window_start_ms = unix_ms_now();
  result_.sim_started_before_window_s =
      std::chrono::duration<double>(window_started_ - sim_started_).count();
  if (!options_.live)
    say("measuring" + (options_.duration_s > 0
                           ? std::string(" for ").append(clock_text(options_.duration_s))
                           : std::string(" until Ctrl-C")));
  auto next_poll = Clock::now(), next_sample = Clock::now();
  result_.stopped_by = "duration";
  for (;;) {
    if (stop_.wait_for(kTick)) {
      result_.stopped_by = "signal";
      break;
    }
    if (failed()) break;
    const double elapsed_s = seconds_since(window_started_);
    if (Clock::now() >= next_poll) {
      next_poll += kPollPeriod;
      monitor_->poll();
      result_.pedestrians_seen_max =
          std::max(result_.pedestrians_seen_max, monitor_->status().pedestrians);
    }
    if (Clock::now() >= next_sample) {
      next_sample += 1s;
      sampler_.sample(seconds_since(sim_started_));
      show(elapsed_s);
    }
    if (options_.duration_s > 0 && elapsed_s >= options_.duration_s) break;
  }
}

void FleetRunner::finish() {
  result_.measured_s = window_started_ == Clock::time_point{} ? 0 : seconds_since(window_started_);
  result_.window_end_ms = result_.window_start_ms > 0 ? unix_ms_now() : 0;
  if (monitor_ && result_.window_start_ms > 0) {
    monitor_->poll();  // the counters at the end of the window, before anything stops
    result_.live = monitor_->status();
    result_.planner = result_.live.planner;
  }
  result_.usage = sampler_.usage();
  monitor_.reset();
  if (!options_.quiet) {
    if (options_.live) display_ << "\n";
    say(std::string("stopping (")
            .append(result_.stopped_by)
            .append("): lf-missiond, lf-sim, lf-agent, lf-server"));
  }
  result_.processes = processes_.stop_all([this](const ProcessOutcome& process) {
    say(std::string("stopped ")
            .append(process.name)
            .append(process.exit_code ? " (exit " + std::to_string(*process.exit_code) + ")"
                                      : std::string(" (not reaped)")));
  });
  follow_logs();  // what they wrote while stopping
  result_.sim_summary = read_json_or_null(out("sim-summary.json"));
  result_.missiond_summary = read_json_or_null(out("missiond-summary.json"));
}

LaunchResult FleetRunner::run() {
  try {
    say(std::string("logs in ").append(launch_.out_dir.string()));
    start_server();
    monitor_ = std::make_unique<FleetMonitor>(static_cast<unsigned short>(options_.port),
                                              launch_.fleet.agent_radius, 15s);
    start_fleet();
    if (wait_for_robots()) {
      start_missions();
      measure();
    }
  } catch (const std::exception& error) {
    result_.stopped_by = "failure";
    result_.failure = error.what();
    if (const FleetProcess* exited = processes_.first_exited())
      result_.failure.append("; ").append(exit_text(*exited));
  }
  finish();
  return result_;
}

}  // namespace

bool LaunchResult::stopped_cleanly() const {
  return completed() &&
         std::all_of(processes.begin(), processes.end(), [](const ProcessOutcome& process) {
           return process.exit_code == 0 && !process.killed && !process.died_early;
         });
}

FleetLaunch prepare_fleet_launch(const LaunchOptions& options, const std::string& tool) {
  FleetLaunch launch;
  launch.options = options;
  launch.tool = tool;
  launch.binaries = find_fleet_binaries(own_directory());
  launch.out_dir = fs::absolute(options.out_dir);
  fs::create_directories(launch.out_dir);
  launch.fleet_file = fs::absolute(options.fleet_file);
  launch.fleet = planner::read_instance_file(launch.fleet_file);
  if (launch.fleet.agents.empty())
    throw std::runtime_error(launch.fleet_file.string().append(": the fleet has no robots"));
  if (options.db_file.empty()) {
    // The run's own database: a fresh history each run (a given --db is kept and added to).
    launch.db_file = launch.out_dir / "missions.db";
    for (const char* suffix : {"", "-wal", "-shm"})
      fs::remove(launch.db_file.string().append(suffix));
  } else {
    launch.db_file = fs::absolute(options.db_file);
    if (launch.db_file.has_parent_path()) fs::create_directories(launch.db_file.parent_path());
  }
  for (const char* stale : {"sim-summary.json", "missiond-summary.json", "lf-server.log",
                            "lf-agent.log", "lf-sim.log", "lf-missiond.log"})
    fs::remove(launch.out_dir / stale);
  return launch;
}

LaunchResult run_fleet_launch(const FleetLaunch& launch, base::StopSignals& stop,
                              std::ostream& display) {
  FleetRunner runner(launch, stop, display);
  return runner.run();
}

}  // namespace lf::launcher
