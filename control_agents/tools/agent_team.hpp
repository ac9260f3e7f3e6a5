// The control agents of many robots in one process: routes poses and plans by robot id and decides
// when each controller steps, on the fleet clock (real time) or on pose stamps (lock-step).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "control_agents/agent_parameters.hpp"
#include "control_agents/control_agent.hpp"
#include "control_agents/safety_scene.hpp"
#include "control_agents/tools/static_surroundings.hpp"
#include "fleet_api/robot_messages.hpp"
#include "scenario/scenario.hpp"

namespace lf::control {

struct TeamRobot {
  std::string id;
  fleet::RobotKind kind = fleet::RobotKind::multirotor;
  // A mixed fleet's own body and speed limit, in place of its kind's parameters' radius and
  // safety.max_speed (m, m/s); unset, those apply.
  std::optional<double> radius{};
  std::optional<double> max_speed{};
};

struct TeamOptions {
  // Every robot's state goes out at this rate on the fleet clock, and at once whenever its status
  // or plan id changes.
  double state_rate_hz = 10;
  // Lock-step: a robot whose newest pose is this much older than the newest pose of any robot of
  // the team has lost motion capture; it is stepped on the team's clock instead of its own poses.
  double lost_after = 0.1;  // s
  // s without a server heartbeat, once one was heard, after which every robot stops following
  // its plan and brakes to a stop (ControlAgent::on_server_silent). Measured on the team's clock
  // when the heartbeats are taken.
  double server_timeout = 0.5;
};

// What the team has to send after an event: commands, robot states and one-line notes (plans
// ignored or held, for the log).
struct TeamOutput {
  std::vector<fleet::Command> commands;
  std::vector<fleet::RobotState> states;
  std::vector<std::string> notes;
  void clear();
};

// Not thread-safe. A robot is only commanded once it has had a pose: before that there is nothing
// to control (a real robot without pose is in its own failsafe), but its state is reported.
class AgentTeam {
 public:
  // One ControlAgent per robot, with `multirotor` or `ground` parameters by its kind (their kind
  // field is overwritten). Throws std::invalid_argument for bad parameters or repeated ids.
  AgentTeam(const std::vector<TeamRobot>& robots, AgentParameters multirotor,
            AgentParameters ground, const TeamOptions& options);

  // The static world the safety filters keep clear of: the fleet file's workspace, obstacles and
  // map (and its robots' own radii, for robots of other teams). Without one, only robots and the
  // server's obstacles are kept clear of.
  void set_static_world(const scenario::Scenario& world);
  // The controller parameters robot `robot` runs with (its own radius and top speed in a mixed
  // fleet), or null when it is not one of the team's.
  const AgentParameters* parameters_of(const std::string& robot) const;

  // The newest states of robots of other teams (the team's own are ignored): the safety filters
  // keep clear of them. States that cannot be a robot's (fleet_api/state_plausibility.hpp), and
  // states stamped more than a second after `now` (the team's clock, 0 when not known yet), are
  // refused: a future stamp would make every real state after it look older and be dropped,
  // freezing the neighbour where the stamp put it.
  void on_robot_states(const std::vector<fleet::RobotState>& states, fleet::TimeNs now);
  // Heartbeats of the server, taken at `now`: the newest one's obstacles replace the previous
  // ones. A beat stamped more than a second after `wall_now` (the clock the server stamps them
  // on; `now` when not given, as in real time) is refused: it would outrank the real ones, and a
  // rogue beat without the people would take them from the safety filters.
  void on_heartbeats(const std::vector<fleet::ServerHeartbeat>& beats, fleet::TimeNs now,
                     std::optional<fleet::TimeNs> wall_now = std::nullopt);
  // Once a heartbeat was heard: past server_timeout without one, every robot goes to its
  // failsafe; with the next one, back. Notes go to `out`.
  void check_server(fleet::TimeNs now, TeamOutput& out);
  bool server_silent() const { return server_silent_; }

  // Hands each plan for one of the team's robots to its agent; others are not for this team.
  void on_plans(const std::vector<fleet::PlanMessage>& plans, fleet::TimeNs now, TeamOutput& out);

  // Real time: every pose goes to its agent; step_all(now) commands every robot that has had one.
  void on_poses(const std::vector<fleet::Pose>& poses);
  void step_all(fleet::TimeNs now, TeamOutput& out);

  // Lock-step: each new pose steps its robot at the pose's stamp (or, between two steps of the
  // loop period, repeats the held command with that stamp), so a command stamped t answers the
  // pose of time t. A pose not newer than the robot's newest (a retransmission) is answered by the
  // last command sent and the robot's state. Robots that lost motion capture are then stepped at
  // the team's clock.
  void on_poses_lockstep(const std::vector<fleet::Pose>& poses, TeamOutput& out);

  // States of every robot at now (e.g. before the first pose, or at shutdown).
  void report_all(fleet::TimeNs now, TeamOutput& out);

  std::size_t size() const { return members_.size(); }
  // The server's obstacles the safety filters keep clear of: the newest heartbeat's, less the
  // people once the server is silent.
  std::span<const fleet::ObstacleState> server_obstacles() const { return world_.obstacles; }
  // The newest pose stamp of any robot of the team (lock-step time), empty before the first.
  std::optional<fleet::TimeNs> clock() const { return clock_; }

 private:
  struct Member {
    Member(ControlAgent controller, fleet::TimeNs loop_period)
        : agent(std::move(controller)), period(loop_period) {}

    ControlAgent agent;
    fleet::TimeNs period = 0;  // the loop period
    std::optional<fleet::TimeNs> newest_pose;
    std::optional<fleet::TimeNs> last_step;
    std::optional<fleet::Command> last_sent;
    std::optional<fleet::TimeNs> next_state;
    fleet::AgentStatus reported_status = fleet::AgentStatus::idle;
    std::uint64_t reported_plan = 0;
    bool reported = false;
    // Its estimate as the safety filters see it, at one time: taken once per time for every
    // team-mate's scene, dropped with each new pose.
    std::optional<NeighbourState> seen;
  };

  Member* find(const std::string& robot);
  void answer_pose(Member& member, fleet::TimeNs stamp, TeamOutput& out);
  void step(Member& member, fleet::TimeNs now, TeamOutput& out);
  void send(Member& member, fleet::Command command, TeamOutput& out);
  void report_if_due(Member& member, fleet::TimeNs now, TeamOutput& out);
  void report(Member& member, fleet::TimeNs now, TeamOutput& out);
  void step_lost_robots(TeamOutput& out);
  std::span<const SafetyObject> surroundings(Member& member, fleet::TimeNs now);
  const NeighbourState& seen_at(Member& member, fleet::TimeNs now);

  struct SafetyWorld {
    std::unique_ptr<StaticSurroundings> statics;
    std::vector<NeighbourState> remote;  // other teams' robots
    std::unordered_map<std::string, std::size_t> remote_index;
    std::vector<NeighbourState> neighbours;       // remote ones and team-mates now
    std::vector<fleet::ObstacleState> obstacles;  // the newest heartbeat's
    std::vector<SafetyObject> static_objects;     // near the robot being stepped
    // The fleet file's robots' own radii, for robots of other teams (set_static_world).
    std::unordered_map<std::string, double> radii;
    SafetyScene scene;
  };

  std::vector<Member> members_;
  std::unordered_map<std::string, std::size_t> index_;  // robot id -> member
  TeamOptions options_;
  fleet::TimeNs state_period_;
  std::optional<fleet::TimeNs> clock_;
  SafetyWorld world_;
  std::optional<fleet::TimeNs> last_heartbeat_;  // when the newest was taken
  bool server_silent_ = false;
};

}  // namespace lf::control
