#include "fleet_api/api_requests.hpp"

#include <array>
#include <utility>

#include "fleet_api/api_names.hpp"

namespace lf::api {
namespace {

template <class... Alternatives>
constexpr std::array<std::string_view, sizeof...(Alternatives)> type_names(
    const std::variant<Alternatives...>*) {
  return {Alternatives::kType...};
}

constexpr auto kRequestTypes = type_names(static_cast<const Request*>(nullptr));

constexpr detail::NameTable<HistoryKind, 4> kHistoryKindNames{{
    {HistoryKind::goals, "goals"},
    {HistoryKind::plans, "plans"},
    {HistoryKind::events, "events"},
    {HistoryKind::telemetry, "telemetry"},
}};

constexpr detail::NameTable<PlannerTrigger, 3> kTriggerNames{{
    {PlannerTrigger::periodic, "periodic"},
    {PlannerTrigger::event, "event"},
    {PlannerTrigger::one_shot, "one_shot"},
}};

constexpr detail::NameTable<GoalMode, 2> kGoalModeNames{{
    {GoalMode::synchronous, "synchronous"},
    {GoalMode::asynchronous, "asynchronous"},
}};

constexpr detail::NameTable<StopMode, 2> kStopModeNames{{
    {StopMode::hold, "hold"},
    {StopMode::land, "land"},
}};

}  // namespace

std::string_view request_type(const Request& request) {
  return kRequestTypes[request.index()];
}

std::span<const std::string_view> request_types() {
  return kRequestTypes;
}

std::string_view to_string(HistoryKind kind) {
  return detail::name_in(kHistoryKindNames, kind);
}
std::string_view to_string(PlannerTrigger trigger) {
  return detail::name_in(kTriggerNames, trigger);
}
std::string_view to_string(GoalMode mode) {
  return detail::name_in(kGoalModeNames, mode);
}
std::string_view to_string(StopMode mode) {
  return detail::name_in(kStopModeNames, mode);
}

std::optional<HistoryKind> parse_history_kind(std::string_view name) {
  return detail::value_in(kHistoryKindNames, name);
}
std::optional<PlannerTrigger> parse_planner_trigger(std::string_view name) {
  return detail::value_in(kTriggerNames, name);
}
std::optional<GoalMode> parse_goal_mode(std::string_view name) {
  return detail::value_in(kGoalModeNames, name);
}
std::optional<StopMode> parse_stop_mode(std::string_view name) {
  return detail::value_in(kStopModeNames, name);
}

std::string history_kind_names() {
  return detail::names_of(kHistoryKindNames);
}
std::string planner_trigger_names() {
  return detail::names_of(kTriggerNames);
}
std::string goal_mode_names() {
  return detail::names_of(kGoalModeNames);
}
std::string stop_mode_names() {
  return detail::names_of(kStopModeNames);
}

}  // namespace lf::api
