// lf-server's parts wired together: fleet model, mission store, replanning loop, DDS bridge and
// the TCP API, with the event pump that records history and feeds the subscribers' streams.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "fleet_api/api_access.hpp"
#include "fleet_api/domain_config.hpp"
#include "planner/instance.hpp"
#include "server/api_listener.hpp"
#include "server/asio.hpp"
#include "server/connection_registry.hpp"
#include "server/dds_bridge.hpp"
#include "server/fleet_model.hpp"
#include "server/goal_feasibility.hpp"
#include "server/http_listener.hpp"
#include "server/planning_loop.hpp"
#include "server/state_snapshots.hpp"
#include "server/token_attempt_limiter.hpp"
#include "storage/mission_store.hpp"

namespace lf::server {

struct ServerOptions {
  planner::Instance fleet;  // workspace, static obstacles, map, r, r_t, d; agents are the robots
  std::string listen_address = "127.0.0.1";
  unsigned short port = 7700;
  dds::DomainConfig dds;  // the fleet's DDS domain and its network (loopback by default)
  std::filesystem::path database = "lf-missions.db";
  LoopSettings planner;
  FleetModelOptions model;
  std::chrono::milliseconds telemetry_period{500};
  // Telemetry older than this is deleted, checked every retention_period (0: kept for ever). The
  // other kinds of history are small beside it (docs/server.md, "History").
  std::chrono::milliseconds telemetry_retention{std::chrono::hours(24 * 7)};
  std::chrono::milliseconds retention_period{std::chrono::minutes(1)};
  HeartbeatSettings heartbeat;  // lf/heartbeat: the server's id and period
  // A robot this far off its reference (metres) is an event: the loop replans for it.
  double replan_tracking_error = 0.3;
  std::optional<HttpOptions> http;           // set: the web view (page and WebSocket API)
  std::optional<api::AccessControl> access;  // none: open access (loopback setups)
  ConnectionLimits connection_limits;        // per client, and how many at once
  // How old get_state's shared snapshot of the whole fleet may grow (state_snapshots.hpp); 0:
  // every request builds its own.
  std::chrono::milliseconds state_snapshot_period{10};
  TokenAttemptLimits token_attempts;  // failed tokens before token checks pause
  // Not empty: problems of replans that do not end solved are written there (post-mortems).
  std::filesystem::path record_problems_dir;
};

class FleetServer {
 public:
  explicit FleetServer(ServerOptions options);
  ~FleetServer();
  FleetServer(const FleetServer&) = delete;
  FleetServer& operator=(const FleetServer&) = delete;

  unsigned short port() const { return listener_->port(); }
  // The web view's port, when it has one.
  std::optional<unsigned short> http_port() const {
    return http_ ? std::optional<unsigned short>(http_->port()) : std::nullopt;
  }
  // Runs until stop() (from any thread, e.g. a signal watcher).
  void run();
  void stop();

  // For the request handler.
  FleetModel& fleet() { return fleet_; }
  PlanningLoop& loop() { return *loop_; }
  storage::MissionStore& store() { return store_; }
  const ServerOptions& options() const { return options_; }
  const api::AccessControl& access() const { return access_; }
  const GoalFeasibility& goal_feasibility() const { return goal_feasibility_; }
  TokenAttemptLimiter& token_attempts() { return token_attempts_; }
  StateSnapshots& state_snapshots() { return state_snapshots_; }
  bool emergency_stopped() const { return emergency_stopped_; }
  void set_emergency_stopped(bool stopped) { emergency_stopped_ = stopped; }
  void server_event(const std::string& kind, const std::string& message,
                    const std::string& robot = {}, nlohmann::ordered_json detail = nullptr);
  void obstacle_event(const std::string& change, const ReportedObstacle* obstacle,
                      const std::string& id);
  void pump_goal_transitions();

 private:
  void broadcast_server_event(storage::TimeMs now, const std::string& kind,
                              const std::string& robot, const std::string& subject,
                              const std::string& message, nlohmann::ordered_json detail);
  bool record(const char* what, const std::function<bool()>& save);
  void on_plan(const FleetPlan& plan);
  void on_robot_state(const fleet::RobotState& state, FleetModel::Arrival arrival);
  void restore();
  void housekeeping(std::stop_token stop);
  void report_planner_health();
  void apply_retention(storage::TimeMs now);
  bool obstacle_event_due(const std::string& change, const std::string& id, storage::TimeMs now);

  ServerOptions options_;
  GoalFeasibility goal_feasibility_;
  api::AccessControl access_;
  TokenAttemptLimiter token_attempts_;
  StateSnapshots state_snapshots_;
  FleetModel fleet_;
  storage::MissionStore store_;
  boost::asio::io_context io_;
  ConnectionRegistry connections_;  // TCP and WebSocket clients alike
  std::unique_ptr<ApiListener> listener_;
  std::unique_ptr<HttpListener> http_;
  std::unique_ptr<DdsBridge> dds_;
  std::unique_ptr<PlanningLoop> loop_;
  bool planner_degraded_ = false;          // as last reported (housekeeping thread only)
  storage::TimeMs next_retention_ms_ = 0;  // housekeeping thread only
  // When each reported obstacle's change was last recorded as an event: a tracked person is
  // re-reported at 10 Hz, and its history needs no more than one event a second.
  std::mutex obstacle_events_mutex_;
  std::map<std::string, storage::TimeMs> obstacle_recorded_ms_;
  std::atomic<bool> emergency_stopped_{false};
  std::jthread housekeeper_;
};

}  // namespace lf::server
