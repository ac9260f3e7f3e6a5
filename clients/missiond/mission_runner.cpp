#include "clients/missiond/mission_runner.hpp"

#include <iostream>
#include <sstream>

#include "base/command_line.hpp"
#include "base/text_file.hpp"
#include "fleet_api/goal_state.hpp"

namespace lf::missions {
namespace {

using namespace std::chrono_literals;
constexpr const char* kTool = "lf-missiond";
constexpr auto kTick = 100ms;             // the loop's period
constexpr Seconds kResyncEvery = 10;      // get_state now and then, in case events were missed
constexpr Seconds kPollWhileWaiting = 1;  // get_state while robots are missing
constexpr double kPositionRateHz = 2;     // robot_states: positions for distances and spacing

RobotObservation observation(const clients::RobotSnapshot& robot) {
  RobotObservation seen;
  seen.id = robot.id;
  seen.seen = robot.seen;
  seen.lost = robot.lost;
  seen.position = robot.position;
  if (robot.goal && fleet::parse_goal_state(robot.goal->state) == fleet::GoalState::active) {
    seen.goal_id = robot.goal->goal_id;
    seen.goal = robot.goal->position;
  }
  return seen;
}

// Refusals that a retry cannot fix: the server does not know the robots or does not let us in.
// The centre and velocity of an upserted obstacle; nullopt for removals and other shapes.
std::optional<ObstacleSeen> obstacle_seen(const clients::ObstacleChange& change) {
  if (change.change != "upserted" || !change.obstacle.is_object()) return std::nullopt;
  const nlohmann::json& centre = change.obstacle["shape"].value("center", nlohmann::json());
  if (!centre.is_array() || centre.size() < 2) return std::nullopt;
  ObstacleSeen seen{change.id, Vec3(centre[0].get<double>(), centre[1].get<double>(),
                                    centre.size() > 2 ? centre[2].get<double>() : 0.0)};
  const nlohmann::json velocity = change.obstacle.value("velocity", nlohmann::json());
  if (velocity.is_array() && velocity.size() == 3)
    seen.velocity =
        Vec3(velocity[0].get<double>(), velocity[1].get<double>(), velocity[2].get<double>());
  return seen;
}

bool hopeless(const clients::ApiFailure& failure) {
  return failure.code() == "unauthorized" || failure.code() == "forbidden" ||
         failure.code() == "unknown_robot";
}

std::string seconds_text(double seconds) {
  std::ostringstream text;
  text << seconds << " s";
  return text.str();
}

std::string server_name(const MissiondOptions& options) {
  return std::string(options.host).append(":").append(std::to_string(options.port));
}

}  // namespace

MissionRunner::MissionRunner(const MissiondOptions& options, Mission& mission,
                             base::StopSignals& stop)
    : options_(options),
      mission_(mission),
      stop_(stop),
      started_(std::chrono::steady_clock::now()) {}

MissionRunner::~MissionRunner() = default;

Seconds MissionRunner::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

void MissionRunner::note_down(Seconds at) {
  if (down_since_) return;
  down_since_ = at;
  if (!options_.quiet)
    std::cout << "lf-missiond: lf-server connection lost, reconnecting" << std::endl;
}

int MissionRunner::run() {
  int exit_code = base::kToolDone;
  if (!connect(exit_code)) {
    if (exit_code != base::kToolDone) return exit_code;
    return finish("signal", now());
  }
  subscribe();
  next_report_s_ = options_.report_every_s;
  while (true) {
    if (stop_.wait_for(kTick)) return finish("signal", now());
    const Seconds t = now();
    drain_inbox(t);
    if (!keep_connection(t)) return base::kToolFailure;
    if (down_since_) {  // the client reconnects meanwhile
      report(t);
      if (const auto end = finished(t)) return finish(*end, t);
      continue;
    }
    if (resync_due_ || t - last_resync_s_ >= kResyncEvery) resync(t);
    if (!mission_.started()) wait_for_robots(t);
    if (!down_since_ && !send_orders(t)) return base::kToolFailure;
    report(t);
    if (const auto end = finished(t)) return finish(*end, t);
  }
}

bool MissionRunner::connect(int& exit_code) {
  clients::ClientOptions client;
  client.host = options_.host;
  client.port = options_.port;
  client.token = options_.token;
  client.client_name = "lf-missiond 0.1.0";
  client.reconnect = true;
  client.backoff.max = 2000ms;  // a restarted server is found within a couple of seconds
  client.backoff.seed = options_.seed;
  bool said_waiting = false;
  while (true) {
    try {
      client_ = std::make_unique<clients::FleetClient>(client);
      return true;
    } catch (const clients::ApiFailure& failure) {
      base::report_line(kTool, std::string("lf-server at ")
                                   .append(server_name(options_))
                                   .append(" refused hello: ")
                                   .append(failure.what()));
      exit_code = base::kToolFailure;
      return false;
    } catch (const clients::ConnectionLost& lost) {
      if (now() > options_.patience_s) {
        base::report_line(kTool, std::string("gave up after ")
                                     .append(seconds_text(options_.patience_s))
                                     .append(": ")
                                     .append(lost.what()));
        exit_code = base::kToolFailure;
        return false;
      }
      if (!said_waiting && !options_.quiet) {
        std::cout << "lf-missiond: waiting for lf-server at " << server_name(options_) << std::endl;
        said_waiting = true;
      }
    }
    if (stop_.wait_for(500ms)) return false;
  }
}

void MissionRunner::subscribe() {
  // Every robot's goals and positions: the others' goals and places must be kept clear of.
  const auto subscribe_all = [&] {
    client_->on_connection([this](bool up) { inbox_.push(ConnectionChange{up}); });
    client_->on_dropped([this](const clients::DroppedNotice&) { inbox_.push(EventsDropped{}); });
    client_->on_goal_event([this](const clients::GoalEvent& event) {
      inbox_.push(
          GoalTransition{event.robot, event.goal_id, event.position, event.to, event.reason});
    });
    client_->on_robot_state(
        [this](const clients::RobotState& state) {
          inbox_.push(PositionUpdate{state.robot, state.position, state.lost});
        },
        kPositionRateHz);
    if (!options_.target.empty())
      client_->on_obstacle_change([this](const clients::ObstacleChange& change) {
        if (auto seen = obstacle_seen(change)) inbox_.push(std::move(*seen));
      });
  };
  try {
    subscribe_all();
  } catch (const clients::ConnectionLost&) {
    note_down(now());  // kept by the client and renewed when the connection is back
  }
}

void MissionRunner::drain_inbox(Seconds t) {
  for (InboxItem& item : inbox_.take()) {
    if (auto* transition = std::get_if<GoalTransition>(&item)) {
      mission_.observe_transition(*transition, t);
    } else if (auto* position = std::get_if<PositionUpdate>(&item)) {
      mission_.observe_position(position->robot, position->position, position->lost);
    } else if (auto* obstacle = std::get_if<ObstacleSeen>(&item)) {
      mission_.observe_obstacle(obstacle->id, obstacle->centre, obstacle->velocity);
    } else if (auto* change = std::get_if<ConnectionChange>(&item)) {
      if (change->up) {
        resync_due_ = true;
      } else {
        note_down(t);
      }
    } else {
      resync_due_ = true;  // events were dropped: what they said is in get_state
    }
  }
}

bool MissionRunner::keep_connection(Seconds t) {
  if (client_->connected()) {
    if (down_since_) {
      down_since_.reset();
      resync_due_ = true;
      if (!options_.quiet) std::cout << "lf-missiond: lf-server is back" << std::endl;
    }
    return true;
  }
  note_down(t);
  if (t - *down_since_ <= options_.patience_s) return true;
  base::report_line(kTool, std::string("lf-server at ")
                               .append(server_name(options_))
                               .append(" gone for more than ")
                               .append(seconds_text(options_.patience_s))
                               .append("; giving up"));
  return false;
}

void MissionRunner::resync(Seconds t) {
  try {
    const clients::FleetSnapshot fleet = client_->get_state();
    drain_inbox(t);  // the events that came before the reply, so that the snapshot is newest
    std::vector<RobotObservation> robots;
    for (const auto& robot : fleet.robots) robots.push_back(observation(robot));
    mission_.observe_fleet(robots, t);
    resync_due_ = false;
    last_resync_s_ = t;
  } catch (const clients::ConnectionLost&) {
    note_down(t);
  } catch (const clients::ApiFailure& failure) {
    base::report_line(kTool, std::string("get_state refused: ").append(failure.what()));
    last_resync_s_ = t;
  }
}

void MissionRunner::wait_for_robots(Seconds t) {
  const std::vector<std::string> missing = mission_.book().missing();
  if (missing.empty()) {
    mission_.start(t);
    if (!options_.quiet)
      std::cout << "lf-missiond: " << mission_.name() << " mission started with "
                << options_.robots.size() << " robots" << std::endl;
    next_report_s_ = t + options_.report_every_s;
    return;
  }
  if (t >= next_poll_s_) {
    resync_due_ = true;  // robots appear in get_state with their agent's first state
    next_poll_s_ = t + kPollWhileWaiting;
  }
  if (t >= next_report_s_) {
    if (!options_.quiet)
      std::cout << "lf-missiond: " << waiting_line(missing, options_.robots.size(), t) << std::endl;
    next_report_s_ = t + options_.report_every_s;
  }
}

bool MissionRunner::send_orders(Seconds t) {
  const std::vector<GoalOrder> orders = mission_.orders(t);
  if (orders.empty()) return true;
  std::vector<clients::GoalRequest> goals;
  for (const GoalOrder& order : orders) goals.push_back({order.robot, order.position});
  try {
    std::vector<GoalAccepted> accepted;
    for (const clients::GoalAck& ack : client_->set_goals(goals))
      accepted.push_back({ack.robot, ack.goal_id});
    mission_.accepted(accepted, t);
  } catch (const clients::ApiFailure& failure) {
    base::report_line(kTool, std::string("set_goals refused: ").append(failure.what()));
    if (hopeless(failure)) return false;
    mission_.refused(orders, t);
  } catch (const clients::ConnectionLost&) {
    // Made or not: the next get_state tells (the orders stay requested until then).
    note_down(t);
    resync_due_ = true;
  }
  return true;
}

void MissionRunner::report(Seconds t) {
  if (!mission_.started() || t < next_report_s_) return;
  next_report_s_ = t + options_.report_every_s;
  if (!options_.quiet) std::cout << "lf-missiond: " << progress_line(mission_, t) << std::endl;
}

std::optional<std::string> MissionRunner::finished(Seconds t) const {
  if (options_.duration_s && t >= *options_.duration_s) return "duration";
  if (options_.goals && mission_.statistics().counts().reached >= *options_.goals) return "goals";
  return std::nullopt;
}

int MissionRunner::finish(const std::string& ended_by, Seconds t) {
  RunFacts facts;
  facts.ended_by = ended_by;
  facts.elapsed_s = t;
  if (client_) {
    facts.reconnections = client_->reconnections();
    facts.dropped_events = client_->dropped_events();
  }
  client_.reset();  // stops the reader thread: nothing changes the mission from here on
  const nlohmann::ordered_json summary = summary_json(options_, mission_, t, facts);
  std::cout << summary_text(summary) << std::flush;
  if (options_.summary_file) base::write_text_file(*options_.summary_file, summary.dump(2) + "\n");
  return base::kToolDone;
}

}  // namespace lf::missions
