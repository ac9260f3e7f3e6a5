// The server's replanning loop: at the configured rate (or on events) it plans the whole fleet
// from the newest states with replan(), behind the committed prefix (plan_commitment.hpp), keeps
// or holds on failure (fallback_plan.hpp, hold_plan.hpp), and hands plans to a sink.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "fleet_api/api_requests.hpp"
#include "planner/replan.hpp"
#include "server/fleet_model.hpp"
#include "server/fleet_plan.hpp"
#include "server/plan_commitment.hpp"
#include "server/planning_problem.hpp"

namespace lf::server {

// periodic: every period; event: on goal, obstacle and tracking changes, at most at the rate;
// one_shot: once per goal set, not while the robots fly it (docs/server.md, "One-shot").
using PlanTrigger = api::PlannerTrigger;

struct LoopSettings {
  double rate_hz = 10;
  PlanTrigger trigger = PlanTrigger::periodic;
  // 0: the period less a tenth (the loop must also dispatch within the period).
  std::chrono::milliseconds time_limit{0};
  MovingPrediction moving;  // how reported moving obstacles are predicted
  // m added to the fleet's radius for planning: room for tracking error (planning_problem; what
  // it costs and saves: docs/server.md, "Loop").
  double robot_margin = 0.05;
  // s that a new plan keeps the current one's waypoints beyond the deadline before it takes over:
  // the agents' references read their plans ahead, and taking over sooner would change the part
  // a reference is already steering for (docs/server.md, "Why commit_ahead_s").
  double commit_ahead_s = 0.2;
  planner::RefugeSettings refuge;  // where robots wait when a person will pass over their goals
  // planner::PlannerOptions::step_aside_first: of a robot's steps a person reaches anyway, those
  // out of their way first and those towards them last.
  bool step_aside_first = false;
  std::chrono::milliseconds deadline() const;
};

// The commitment lf-server uses for `fleet` unless told otherwise: ground robots (a planar
// workspace, as lf-agent decides) read their plans 2/3 s ahead (bandwidth 6), so a new plan takes
// over later (docs/server.md, "Why commit_ahead_s").
double default_commit_ahead(const planner::Instance& fleet);

// Whether lf-server plans robots to step out of a person's way first (LoopSettings::
// step_aside_first) for `fleet` unless told otherwise: for ground robots (a planar workspace),
// not for multirotors, whose goals it cost more than it kept them clear (docs/planner.md,
// "Stepping out of the way").
bool default_step_aside_first(const planner::Instance& fleet);

struct LoopStatistics {
  std::uint64_t replans = 0, solved = 0, partial = 0, failed = 0, kept = 0, held = 0;
  std::uint64_t deadline_misses = 0;  // replans that took longer than the period
  std::uint64_t hedges_dropped = 0;   // planned without the hedges (planner ReplanResult)
  double last_solve_ms = 0;
  double achieved_rate_hz = 0;  // over the last ~2 s
  std::string last_status;
  std::string last_message;
  std::vector<std::string> last_refuges;  // FleetPlan::refuges of the last plan
  std::uint64_t failed_in_a_row = 0;      // replans that failed (kept or hold) since one did not
  // Failing this many replans in a row is a degraded planner (get_state, server_events): robots
  // are safe, held or on a plan still clear, but goals are no longer being pursued.
  static constexpr std::uint64_t kDegradedAfter = 10;
  bool degraded() const { return failed_in_a_row >= kDegradedAfter; }
};

class PlanningLoop {
 public:
  using PlanSink = std::function<void(const FleetPlan&)>;
  using Clock = std::chrono::system_clock;  // the fleet clock: plans carry unix times

  PlanningLoop(planner::Instance base, FleetModel& fleet, PlanSink sink, LoopSettings settings);
  ~PlanningLoop();
  PlanningLoop(const PlanningLoop&) = delete;
  PlanningLoop& operator=(const PlanningLoop&) = delete;

  void start();
  void stop();
  void notify();  // something changed: an event-triggered loop replans now
  void set_settings(const LoopSettings& settings);
  LoopSettings settings() const;
  void pause();  // no more replans; robots keep their last plans
  void resume();
  // Pauses and commands every robot to hold where it is (or to land, descending straight down);
  // returns how many robots were told.
  std::size_t emergency_stop(bool land);
  bool paused() const;
  LoopStatistics statistics() const;
  // Plan ids continue after a restart from what the mission history last recorded.
  void continue_plan_ids_after(std::uint64_t last);
  FleetPlan current_plan() const;

  // One replan now, on the caller's thread (the loop's body; public for tests).
  FleetPlan replan_once();
  // One-shot: whether the goals active now were all in the last solved plan (then the loop does
  // not replan). False until a plan was solved.
  bool goal_set_planned();

  // For post-mortems: every replan that does not end solved writes the problem it was given
  // (instance JSON, starts and moving obstacles as planned from) to DIR/problem-<plan id>.json,
  // up to `limit` files. Call before start().
  void record_problems(std::filesystem::path dir, std::size_t limit);

 private:
  void run(std::stop_token stop);
  planner::ReplanRequest request_for(const planner::Instance& problem,
                                     const PlanningSnapshot& snapshot, const LoopSettings& settings,
                                     const std::optional<Commitment>& committed,
                                     const FleetPlan& current) const;
  FleetPlan dispatched(const planner::ReplanResult& result, const planner::ReplanRequest& request,
                       const PlanningSnapshot& snapshot,
                       const std::optional<Commitment>& committed) const;
  void publish(FleetPlan& plan);                         // gives it its plan id
  void note_goal_set(const PlanningSnapshot& snapshot);  // one-shot: its goals are planned
  void record(const FleetPlan& plan, double elapsed_ms);
  void write_problem(const planner::Instance& problem, std::uint64_t plan_id);
  static TimeMs now_ms();

  planner::Instance base_;
  FleetModel& fleet_;
  PlanSink sink_;
  // One plan dispatched at a time, a replan's or an emergency stop's, in plan id order.
  std::mutex dispatch_mutex_;
  mutable std::mutex mutex_;  // settings_, paused_, plan_, stats_
  std::condition_variable_any wake_;
  LoopSettings settings_;
  bool paused_ = false;
  bool woken_ = false;
  FleetPlan plan_;
  std::uint64_t next_plan_id_ = 1;
  LoopStatistics stats_;
  std::vector<TimeMs> recent_starts_;
  // The active goals of the last solved plan (one-shot), and whether one was solved.
  std::vector<std::int64_t> planned_goals_;
  bool goal_set_solved_ = false;
  std::filesystem::path problems_dir_;  // empty: none recorded
  std::size_t problems_left_ = 0;
  std::jthread thread_;
};

}  // namespace lf::server
