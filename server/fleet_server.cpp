#include "server/fleet_server.hpp"

#include <iostream>

#include "server/record_conversions.hpp"
#include "server/request_handler.hpp"

namespace lf::server {

namespace {

// Enough for a long run's failures; bounded so that a stuck fleet cannot fill the disk.
constexpr std::size_t kRecordedProblems = 10000;

// Each robot of the fleet file with its own kind and radius (docs/instance-format.md).
std::vector<RobotRecord> robots_of(const planner::Instance& fleet) {
  std::vector<RobotRecord> robots;
  for (std::size_t i = 0; i < fleet.agents.size(); ++i) {
    RobotRecord robot;
    robot.id = fleet.agents[i].id;
    robot.kind = fleet.kind_of(i);
    robot.radius = fleet.radius_of(i);
    robots.push_back(std::move(robot));
  }
  return robots;
}

FleetModelOptions model_options(const ServerOptions& options) {
  FleetModelOptions model = options.model;
  model.target_radius = options.fleet.target_radius;
  model.workspace = options.fleet.workspace;
  return model;
}

}  // namespace

FleetServer::FleetServer(ServerOptions options)
    : options_(std::move(options)),
      goal_feasibility_(options_.fleet),
      access_(options_.access ? *options_.access : api::AccessControl::open_access()),
      token_attempts_(options_.token_attempts),
      state_snapshots_(options_.state_snapshot_period),
      fleet_(robots_of(options_.fleet), model_options(options_)),
      store_(storage::MissionStoreOptions{.path = options_.database,
                                          .telemetry_period = options_.telemetry_period}) {
  restore();
  listener_ = std::make_unique<ApiListener>(
      io_, options_.listen_address, options_.port,
      [this](const api::ParsedRequest& request, ClientConnection& connection) {
        return handle_request(*this, request, connection);
      },
      connections_, options_.connection_limits);
  if (options_.http) {
    http_ = std::make_unique<HttpListener>(
        io_, *options_.http,
        [this](const api::ParsedRequest& request, ClientConnection& connection) {
          return handle_request(*this, request, connection);
        },
        connections_, options_.connection_limits);
  }
  loop_ = std::make_unique<PlanningLoop>(
      options_.fleet, fleet_, [this](const FleetPlan& plan) { on_plan(plan); }, options_.planner);
  if (!options_.record_problems_dir.empty())
    loop_->record_problems(options_.record_problems_dir, kRecordedProblems);
  if (auto last = store_.restore(storage::unix_ms_now()).last_plan_id)
    loop_->continue_plan_ids_after(*last);
  dds_ = std::make_unique<DdsBridge>(
      options_.dds, fleet_,
      [this](const fleet::RobotState& state, FleetModel::Arrival arrival) {
        on_robot_state(state, arrival);
      },
      options_.heartbeat);
  store_.save_event({0, storage::unix_ms_now(), storage::EventKind::server_started, "", "",
                     "lf-server listening on " + options_.listen_address + ":" +
                         std::to_string(listener_->port()),
                     nullptr});
}

FleetServer::~FleetServer() {
  stop();
  loop_->stop();
  dds_.reset();
  store_.flush();
}

void FleetServer::restore() {
  const storage::RestoredState restored = store_.restore(storage::unix_ms_now());
  std::vector<Goal> goals;
  std::int64_t next_id = 1;
  for (const auto& record : restored.pending_goals) {
    if (auto goal = from_record(record)) {
      next_id = std::max(next_id, goal->id + 1);
      goals.push_back(*goal);
    }
  }
  storage::HistoryFilter newest;
  newest.limit = 1;
  newest.newest_first = true;
  for (const auto& record : store_.goals(newest).items) {
    if (auto goal = from_record(record)) next_id = std::max(next_id, goal->id + 1);
  }
  std::vector<ReportedObstacle> obstacles;
  for (const auto& record : restored.live_obstacles) obstacles.push_back(from_record(record));
  fleet_.restore(goals, obstacles, next_id);
  if (!goals.empty() || !obstacles.empty())
    std::cerr << "lf-server: restored " << goals.size() << " pending goals and " << obstacles.size()
              << " obstacles from " << options_.database << "\n";
}

void FleetServer::run() {
  loop_->start();
  housekeeper_ = std::jthread([this](std::stop_token stop) { housekeeping(stop); });
  auto guard = boost::asio::make_work_guard(io_);
  io_.run();
}

void FleetServer::stop() {
  if (housekeeper_.joinable()) {
    housekeeper_.request_stop();
    housekeeper_.join();
  }
  if (listener_) listener_->stop();
  if (http_) http_->stop();
  connections_.close_all();
  io_.stop();
}

// History must never take the server down: a record the store refuses (its queue full, or a
// value it rejects) is reported, counted by the store, and the server goes on.
bool FleetServer::record(const char* what, const std::function<bool()>& save) {
  try {
    if (save()) return true;
    std::cerr << "lf-server: mission store queue full: a " << what << " record was dropped\n";
  } catch (const std::exception& error) {
    std::cerr << "lf-server: mission store refused a " << what << " record: " << error.what()
              << "\n";
  }
  return false;
}

void FleetServer::on_plan(const FleetPlan& plan) {
  if (dds_) dds_->dispatch(plan);
  record("plan", [&] { return store_.save_plan(to_record(plan, storage::unix_ms_now())); });
  connections_.broadcast(api::Stream::plans, std::nullopt, plan_json(plan, {}));
  pump_goal_transitions();
}

void FleetServer::on_robot_state(const fleet::RobotState& state, FleetModel::Arrival arrival) {
  // A refused state is no robot's: neither history nor subscribers get it.
  if (arrival == FleetModel::Arrival::unknown_robot || arrival == FleetModel::Arrival::implausible)
    return;
  if (arrival == FleetModel::Arrival::found_again) {
    server_event("robot_found", "its state arrived again: it is planned for once more",
                 state.robot);
  }
  if (state.tracking_error > options_.replan_tracking_error) loop_->notify();
  record("telemetry", [&] {
    return store_.save_telemetry(storage::TelemetryRecord::from_state(state)) !=
           storage::TelemetryOutcome::dropped;
  });
  connections_.broadcast(api::Stream::robot_states, state.robot, robot_state_json(state));
}

void FleetServer::pump_goal_transitions() {
  for (const GoalTransition& transition : fleet_.take_transitions()) {
    record("goal", [&] { return store_.save_goal(to_record(transition.goal)); });
    connections_.broadcast(api::Stream::goal_events, transition.goal.robot,
                           goal_event_json(transition));
  }
}

void FleetServer::broadcast_server_event(storage::TimeMs now, const std::string& kind,
                                         const std::string& robot, const std::string& subject,
                                         const std::string& message,
                                         nlohmann::ordered_json detail) {
  connections_.broadcast(api::Stream::server_events, std::nullopt,
                         {{"time_ms", now},
                          {"kind", kind},
                          {"robot", robot},
                          {"subject", subject},
                          {"message", message},
                          {"detail", std::move(detail)}});
}

void FleetServer::server_event(const std::string& kind, const std::string& message,
                               const std::string& robot, nlohmann::ordered_json detail) {
  const auto now = storage::unix_ms_now();
  const storage::EventKind stored = kind == "robot_lost"    ? storage::EventKind::robot_lost
                                    : kind == "robot_found" ? storage::EventKind::robot_found
                                                            : storage::EventKind::failure;
  if (kind == "robot_lost" || kind == "robot_found" || kind == "failure" ||
      kind == "planner_degraded")
    record("event", [&] {
      return store_.save_event({0, now, stored, robot, "", message, nullptr});
    });
  broadcast_server_event(now, kind, robot, "", message, std::move(detail));
}

// An obstacle's first report, its removal and its expiry are always recorded; its updates at most
// once a second (the obstacles table keeps its newest state, and subscribers get every one).
bool FleetServer::obstacle_event_due(const std::string& change, const std::string& id,
                                     storage::TimeMs now) {
  constexpr storage::TimeMs kUpdateEventPeriodMs = 1000;
  const std::lock_guard lock(obstacle_events_mutex_);
  if (change != "upserted") {
    obstacle_recorded_ms_.erase(id);
    return true;
  }
  const auto [last, first] = obstacle_recorded_ms_.try_emplace(id, now);
  if (first) return true;
  if (now - last->second < kUpdateEventPeriodMs) return false;
  last->second = now;
  return true;
}

void FleetServer::obstacle_event(const std::string& change, const ReportedObstacle* obstacle,
                                 const std::string& id) {
  const auto now = storage::unix_ms_now();
  if (obstacle != nullptr) {
    record("obstacle", [&] { return store_.save_obstacle(to_record(*obstacle)); });
  } else {
    record("obstacle", [&] { return store_.remove_obstacle({id, now}); });
  }
  const auto kind =
      obstacle ? storage::EventKind::obstacle_changed : storage::EventKind::obstacle_removed;
  if (obstacle_event_due(change, id, now))
    record("event", [&] {
      return store_.save_event({0, now, kind, "", id, "obstacle " + change, nullptr});
    });
  nlohmann::ordered_json data = {{"time_ms", now}, {"change", change}, {"id", id}};
  data["obstacle"] = obstacle ? obstacle_json(*obstacle) : nlohmann::ordered_json();
  connections_.broadcast(api::Stream::obstacle_changes, std::nullopt, data);
}

// Lost robots and expired obstacles are noticed here as well as by the planning loop, so that
// they are reported even while the planner is paused.
void FleetServer::housekeeping(std::stop_token stop) {
  while (!stop.stop_requested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const auto now = storage::unix_ms_now();
    for (const auto& robot : fleet_.mark_lost(now))
      server_event("robot_lost",
                   "no state for " + std::to_string(options_.model.lost_after_ms) +
                       " ms: it is an obstacle where it was last seen",
                   robot);
    for (const auto& id : fleet_.expire_obstacles(now)) obstacle_event("expired", nullptr, id);
    fleet_.update_goals(now);
    pump_goal_transitions();
    report_planner_health();
    apply_retention(now);
  }
}

void FleetServer::apply_retention(storage::TimeMs now) {
  if (options_.telemetry_retention.count() <= 0 || now < next_retention_ms_) return;
  next_retention_ms_ = now + options_.retention_period.count();
  record("telemetry retention",
         [&] { return store_.prune_telemetry(now - options_.telemetry_retention.count()); });
}

// Replans failing one after another leave robots safe but goals unpursued: say so once when it
// starts, with the planner's reason, and once when a replan succeeds again.
void FleetServer::report_planner_health() {
  const LoopStatistics stats = loop_->statistics();
  if (stats.degraded() == planner_degraded_) return;
  planner_degraded_ = stats.degraded();
  if (planner_degraded_)
    server_event("planner_degraded", std::to_string(stats.failed_in_a_row) +
                                         " replans in a row failed: " + stats.last_message);
  else
    server_event("planner_recovered", "a replan succeeded again (" + stats.last_status + ")");
}

}  // namespace lf::server
