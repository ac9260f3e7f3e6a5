// The roles of API clients and which role each request needs.
// Implements the role table of docs/api.md: viewer reads, allocator adds goals and obstacles.
#pragma once

#include <optional>
#include <string_view>

#include "fleet_api/api_requests.hpp"

namespace lf::api {

// Ordered: each role may do everything the roles before it may.
enum class Role {
  viewer,     // hello, get_state, get_plan, get_map_slice, get_history, subscribe, unsubscribe
  allocator,  // + set_goals, cancel_goals, report_obstacles, remove_obstacles
  operator_,  // + set_planner, pause, resume, emergency_stop ("operator" on the wire)
};

std::string_view to_string(Role role);
std::optional<Role> parse_role(std::string_view name);

Role required_role(const Request& request);
bool role_allows(Role role, Role required);
inline bool role_allows(Role role, const Request& request) {
  return role_allows(role, required_role(request));
}

}  // namespace lf::api
