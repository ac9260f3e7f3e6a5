// Internal: one parser per request type, from the request's JSON object to its struct.
// Implements the field rules of docs/api.md; each throws FieldError naming the field.
#pragma once

#include <initializer_list>
#include <string_view>

#include "fleet_api/api_fields.hpp"
#include "fleet_api/api_requests.hpp"

namespace lf::api::detail {

// The fields of a request object: the envelope's "type", "id" and "token" plus `own`.
ObjectFields request_fields(const json& request, std::initializer_list<std::string_view> own);

// api_parse_session.cpp
HelloRequest parse_hello(const json& request);
SubscribeRequest parse_subscribe(const json& request);
UnsubscribeRequest parse_unsubscribe(const json& request);

// api_parse_goals.cpp
SetGoalsRequest parse_set_goals(const json& request);
CancelGoalsRequest parse_cancel_goals(const json& request);

// api_parse_obstacles.cpp
ReportObstaclesRequest parse_report_obstacles(const json& request);
RemoveObstaclesRequest parse_remove_obstacles(const json& request);

// api_parse_queries.cpp
GetStateRequest parse_get_state(const json& request);
GetPlanRequest parse_get_plan(const json& request);
GetMapSliceRequest parse_get_map_slice(const json& request);
GetHistoryRequest parse_get_history(const json& request);

// api_parse_control.cpp
SetPlannerRequest parse_set_planner(const json& request);
PauseRequest parse_pause(const json& request);
ResumeRequest parse_resume(const json& request);
EmergencyStopRequest parse_emergency_stop(const json& request);

}  // namespace lf::api::detail
