// Parsers of set_planner, pause, resume and emergency_stop.
#include "fleet_api/api_limits.hpp"
#include "fleet_api/api_request_parsers.hpp"

namespace lf::api::detail {

SetPlannerRequest parse_set_planner(const json& request) {
  const ObjectFields fields = request_fields(
      request,
      {"rate_hz", "trigger", "goal_mode", "time_limit_ms", "commit_ahead_s", "robot_margin"});
  SetPlannerRequest planner;
  if (const json* rate = fields.optional("rate_hz")) {
    planner.rate_hz = number_in_range(*rate, "rate_hz", kMinPlannerRateHz, kMaxPlannerRateHz);
  }
  if (const json* trigger = fields.optional("trigger")) {
    planner.trigger = enum_value<PlannerTrigger>(*trigger, "trigger", parse_planner_trigger,
                                                 planner_trigger_names());
  }
  if (const json* mode = fields.optional("goal_mode")) {
    planner.goal_mode =
        enum_value<GoalMode>(*mode, "goal_mode", parse_goal_mode, goal_mode_names());
  }
  if (const json* limit = fields.optional("time_limit_ms")) {
    planner.time_limit_ms =
        integer_in_range(*limit, "time_limit_ms", kMinPlannerTimeLimitMs, kMaxPlannerTimeLimitMs);
  }
  if (const json* commit = fields.optional("commit_ahead_s"))
    planner.commit_ahead_s = number_in_range(*commit, "commit_ahead_s", 0, kMaxCommitAheadS);
  if (const json* margin = fields.optional("robot_margin"))
    planner.robot_margin = number_in_range(*margin, "robot_margin", 0, kMaxRobotMarginM);
  if (planner == SetPlannerRequest{}) {
    fail("rate_hz",
         "missing required field (give at least one of rate_hz, trigger, goal_mode, "
         "time_limit_ms, commit_ahead_s, robot_margin)");
  }
  return planner;
}

PauseRequest parse_pause(const json& request) {
  request_fields(request, {});
  return PauseRequest{};
}

ResumeRequest parse_resume(const json& request) {
  request_fields(request, {});
  return ResumeRequest{};
}

EmergencyStopRequest parse_emergency_stop(const json& request) {
  const ObjectFields fields = request_fields(request, {"mode"});
  EmergencyStopRequest stop;
  if (const json* mode = fields.optional("mode")) {
    stop.mode = enum_value<StopMode>(*mode, "mode", parse_stop_mode, stop_mode_names());
  }
  return stop;
}

}  // namespace lf::api::detail
