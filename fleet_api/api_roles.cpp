#include "fleet_api/api_roles.hpp"

#include "fleet_api/api_names.hpp"

namespace lf::api {
namespace {

constexpr detail::NameTable<Role, 3> kRoleNames{{
    {Role::viewer, "viewer"},
    {Role::allocator, "allocator"},
    {Role::operator_, "operator"},
}};

// One overload per request type: adding a type without deciding its role does not compile.
struct RequiredRole {
  Role operator()(const HelloRequest&) const { return Role::viewer; }
  Role operator()(const GetStateRequest&) const { return Role::viewer; }
  Role operator()(const GetPlanRequest&) const { return Role::viewer; }
  Role operator()(const GetMapSliceRequest&) const { return Role::viewer; }
  Role operator()(const GetHistoryRequest&) const { return Role::viewer; }
  Role operator()(const SubscribeRequest&) const { return Role::viewer; }
  Role operator()(const UnsubscribeRequest&) const { return Role::viewer; }
  Role operator()(const SetGoalsRequest&) const { return Role::allocator; }
  Role operator()(const CancelGoalsRequest&) const { return Role::allocator; }
  Role operator()(const ReportObstaclesRequest&) const { return Role::allocator; }
  Role operator()(const RemoveObstaclesRequest&) const { return Role::allocator; }
  Role operator()(const SetPlannerRequest&) const { return Role::operator_; }
  Role operator()(const PauseRequest&) const { return Role::operator_; }
  Role operator()(const ResumeRequest&) const { return Role::operator_; }
  Role operator()(const EmergencyStopRequest&) const { return Role::operator_; }
};

}  // namespace

std::string_view to_string(Role role) {
  return detail::name_in(kRoleNames, role);
}

std::optional<Role> parse_role(std::string_view name) {
  return detail::value_in(kRoleNames, name);
}

Role required_role(const Request& request) {
  return std::visit(RequiredRole{}, request);
}

bool role_allows(Role role, Role required) {
  return static_cast<int>(role) >= static_cast<int>(required);
}

}  // namespace lf::api
