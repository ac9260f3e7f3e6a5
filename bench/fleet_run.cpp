// One run of the fleet load test: prepares the output directory and fleet, starts lf-server,
// lf-agent, lf-sim and lf-missiond, waits for the robots, measures for the duration (or until a
// stop signal) while showing progress, and stops everything in order.
#include "bench/fleet_run.hpp"

#include <chrono>
#include <fstream>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "bench/fleet_status_board.hpp"
#include "bench/instance_generator.hpp"
#include "planner/io/instance_json.hpp"
#include "planner/step_dynamics.hpp"
#include "storage/records.hpp"

namespace lf::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr auto kAppearTimeout = 60s;  // DDS discovery and the agents' first states
constexpr auto kTick = 250ms;         // the run loop's period
constexpr auto kPollPeriod = 500ms;   // get_state
constexpr double kProgressPeriodS = 10;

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

// The last non-empty line of a log, for failure messages.
std::string last_log_line(const fs::path& log) {
  std::ifstream stream(log);
  std::string line, last;
  while (std::getline(stream, line))
    if (!line.empty()) last = line;
  return last;
}

std::string exit_text(const FleetProcess& process) {
  std::string text = std::string(process.name()).append(" exited");
  if (process.exit_code()) text.append(" with code ").append(std::to_string(*process.exit_code()));
  text.append(" (log ").append(process.log().string());
  const std::string last = last_log_line(process.log());
  if (!last.empty()) text.append(": ").append(last);
  return text.append(")");
}

planner::Instance generated_fleet(int robots, std::uint64_t seed) {
  ArenaSpec spec;
  spec.agents = robots;
  const GeneratedInstance generated = generate_arena(spec, seed);
  if (!generated.ok())
    throw std::runtime_error(std::string("--robots: cannot generate an arena of ")
                                 .append(std::to_string(robots))
                                 .append(" robots: ")
                                 .append(generated.error));
  // A fleet file's default: plans its robots can fly (docs/instance-format.md).
  planner::Instance fleet = *generated.instance;
  fleet.max_acceleration = planner::default_max_acceleration(fleet.workspace.planar());
  return fleet;
}

// The processes and the live view of one run, torn down in reverse order by RAII.
class FleetRunner {
 public:
  FleetRunner(const FleetRunSetup& setup, base::StopSignals& stop, std::ostream& display)
      : setup_(setup), options_(setup.options), stop_(stop), display_(display) {}

  FleetRunResult run();

 private:
  fs::path out(const std::string& name) const { return setup_.out_dir / name; }
  std::string address() const {
    return std::string("127.0.0.1:").append(std::to_string(options_.port));
  }
  void say(const std::string& line) {
    if (!options_.quiet) display_ << "lf-bench-fleet: " << line << "\n" << std::flush;
  }
  void start(const std::string& name, const std::vector<std::string>& arguments,
             std::chrono::seconds grace) {
    const FleetProcess& process =
        processes_.start(name, arguments, out(std::string(name).append(".log")), grace);
    sampler_.add(name, process.pid());
  }
  void start_server();
  void start_fleet();
  void start_missions();
  bool wait_for_robots();
  void measure();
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

  const FleetRunSetup& setup_;
  const FleetBenchOptions& options_;
  base::StopSignals& stop_;
  std::ostream& display_;
  FleetProcessSet processes_;
  ProcSampler sampler_;
  std::unique_ptr<FleetMonitor> monitor_;
  Clock::time_point sim_started_{}, window_started_{};
  double next_progress_s_ = kProgressPeriodS;
  int board_lines_ = 0;
  FleetRunResult result_;
};

void FleetRunner::start_server() {
  std::vector<std::string> server{setup_.binaries.server.string(),
                                  "--fleet",
                                  setup_.fleet_file.string(),
                                  "--listen",
                                  address(),
                                  "--db",
                                  setup_.db_file.string(),
                                  "--domain",
                                  std::to_string(options_.domain),
                                  "--rate-hz",
                                  std::to_string(options_.rate_hz),
                                  "--goal-mode",
                                  options_.synchronous ? "synchronous" : "asynchronous"};
  if (options_.robot_margin)
    server.insert(server.end(), {"--robot-margin", std::to_string(*options_.robot_margin)});
  if (options_.commit_ahead_s)
    server.insert(server.end(), {"--commit-ahead", std::to_string(*options_.commit_ahead_s)});
  for (const auto& [flag, value] : options_.server_flags)
    server.insert(server.end(), {flag, value});
  if (options_.record_problems)
    server.insert(server.end(), {"--record-problems", out("problems").string()});
  start("lf-server", server, 15s);
}

void FleetRunner::start_fleet() {
  std::vector<std::string> agent = {setup_.binaries.agent.string(),  "--fleet",
                                    setup_.fleet_file.string(),      "--domain",
                                    std::to_string(options_.domain), "--quiet"};
  agent.insert(agent.end(), options_.agent_flags.begin(), options_.agent_flags.end());
  start("lf-agent", agent, 10s);
  std::vector<std::string> sim = {setup_.binaries.sim.string(),
                                  setup_.fleet_file.string(),
                                  "--domain",
                                  std::to_string(options_.domain),
                                  "--seed",
                                  std::to_string(options_.seed),
                                  "--record",
                                  out("recording.json").string(),
                                  "--summary-out",
                                  out("sim-summary.json").string(),
                                  "--quiet"};
  if (options_.pedestrians > 0)
    sim.insert(sim.end(), {"--random-pedestrians", std::to_string(options_.pedestrians),
                           "--pedestrian-accel", std::to_string(options_.pedestrian_accel)});
  if (!options_.pedestrian_file.empty())
    sim.insert(sim.end(), {"--pedestrians", fs::absolute(options_.pedestrian_file).string()});
  if (options_.pedestrians > 0 || !options_.pedestrian_file.empty())
    sim.insert(sim.end(), {"--report-obstacles", address()});
  const std::vector<std::string> faults = sim_fault_arguments(options_.sim_faults);
  sim.insert(sim.end(), faults.begin(), faults.end());
  for (const auto& [flag, value] : options_.sim_flags) sim.insert(sim.end(), {flag, value});
  // Writing the recording of a long run takes a while after SIGINT.
  start("lf-sim", sim, 60s);
  sim_started_ = Clock::now();
}

void FleetRunner::start_missions() {
  result_.goal_source = "lf-missiond";
  std::vector<std::string> missiond = {setup_.binaries.missiond.string(),
                                       "--server",
                                       address(),
                                       "--fleet",
                                       setup_.fleet_file.string(),
                                       "--mode",
                                       options_.mode_name(),
                                       "--seed",
                                       std::to_string(options_.seed),
                                       "--summary-out",
                                       out("missiond-summary.json").string(),
                                       "--quiet"};
  if (!options_.target.empty()) missiond.insert(missiond.end(), {"--target", options_.target});
  if (options_.follow_radius)
    missiond.insert(missiond.end(), {"--follow-radius", std::to_string(*options_.follow_radius)});
  for (const auto& [flag, value] : options_.missiond_flags)
    missiond.insert(missiond.end(), {flag, value});
  start("lf-missiond", missiond, 10s);
}

bool FleetRunner::wait_for_robots() {
  const auto deadline = Clock::now() + kAppearTimeout;
  const int robots = static_cast<int>(setup_.fleet.agents.size());
  int seen = -1;
  while (Clock::now() < deadline) {
    if (stop_.wait_for(kTick)) {
      result_.stopped_by = "signal";
      return false;
    }
    if (failed()) return false;
    const std::optional<json> state = monitor_->poll();
    if (!state) continue;
    const int now_seen = FleetMonitor::robots_seen(*state);
    if (now_seen != seen && !options_.quiet && !options_.live)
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
                        .append(setup_.out_dir.string())
                        .append(")");
  return false;
}

void FleetRunner::show(double elapsed_s) {
  if (options_.quiet) return;
  const LiveStatus& status = monitor_->status();
  if (options_.live) {
    const std::string board = status_board(
        status, sampler_.usage(),
        {options_.mode_name(), options_.rate_hz, options_.duration_s, setup_.out_dir.string()});
    display_ << redraw(board, board_lines_) << std::flush;
    board_lines_ = static_cast<int>(std::count(board.begin(), board.end(), '\n'));
  } else if (elapsed_s >= next_progress_s_) {
    next_progress_s_ += kProgressPeriodS;
    display_ << progress_line(status) << std::flush;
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
  result_.processes = processes_.stop_all();
  result_.sim_summary = read_json_or_null(out("sim-summary.json"));
  result_.missiond_summary = read_json_or_null(out("missiond-summary.json"));
}

FleetRunResult FleetRunner::run() {
  try {
    say(std::string("logs and report in ").append(setup_.out_dir.string()));
    start_server();
    monitor_ = std::make_unique<FleetMonitor>(static_cast<unsigned short>(options_.port),
                                              setup_.fleet.agent_radius, 15s);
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

FleetRunSetup prepare_fleet_run(const FleetBenchOptions& options) {
  FleetRunSetup setup;
  setup.options = options;
  setup.binaries = find_fleet_binaries(own_directory());
  setup.out_dir = fs::absolute(options.out_dir);
  fs::create_directories(setup.out_dir);
  if (options.robots) {
    setup.fleet = generated_fleet(*options.robots, options.seed);
    setup.fleet_file = setup.out_dir / "fleet.json";
    planner::write_instance_file(setup.fleet, setup.fleet_file);
  } else {
    setup.fleet_file = fs::absolute(options.fleet_file);
    setup.fleet = planner::read_instance_file(setup.fleet_file);
  }
  if (setup.fleet.agents.empty())
    throw std::runtime_error(setup.fleet_file.string().append(": the fleet has no robots"));
  check_sim_fault_robots(options.sim_faults, setup.fleet);
  if (options.db_file.empty()) {
    // The run's own database: a fresh history each run (a given --db is kept and added to).
    setup.db_file = setup.out_dir / "missions.db";
    for (const char* suffix : {"", "-wal", "-shm"})
      fs::remove(setup.db_file.string().append(suffix));
  } else {
    setup.db_file = fs::absolute(options.db_file);
    if (setup.db_file.has_parent_path()) fs::create_directories(setup.db_file.parent_path());
  }
  for (const char* stale : {"sim-summary.json", "missiond-summary.json", "recording.json",
                            "lf-server.log", "lf-agent.log", "lf-sim.log", "lf-missiond.log"})
    fs::remove(setup.out_dir / stale);
  return setup;
}

FleetRunResult run_fleet(const FleetRunSetup& setup, base::StopSignals& stop,
                         std::ostream& display) {
  FleetRunner runner(setup, stop, display);
  return runner.run();
}

}  // namespace lf::bench
