// The contracts' one table of names for the goal lifecycle and the agents' status: each name
// reads back as its value, anything else (other case included) is no value, and the names are
// those the API, the history and the tools print.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fleet_api/agent_status.hpp"
#include "fleet_api/goal_state.hpp"

namespace lf::fleet {
namespace {

// Each expected name is its value's and reads back as it; the `others` read as no value.
template <class Enum, class Parse>
void expect_names(const std::vector<std::pair<Enum, std::string>>& expected,
                  const std::vector<std::string>& others, Parse parse) {
  for (const auto& [value, name] : expected) {
    EXPECT_EQ(to_string(value), name);
    EXPECT_EQ(parse(name), value) << name;
  }
  for (const std::string& other : others) EXPECT_EQ(parse(other), std::nullopt) << other;
}

TEST(FleetNames, GoalStatesReadBackByName) {
  expect_names<GoalState>({{GoalState::queued, "queued"},
                           {GoalState::active, "active"},
                           {GoalState::reached, "reached"},
                           {GoalState::cancelled, "cancelled"},
                           {GoalState::failed, "failed"}},
                          {"Queued", "done", ""},
                          [](std::string_view name) { return parse_goal_state(name); });
  EXPECT_STREQ(to_string(static_cast<GoalState>(99)), "unknown");
}

TEST(FleetNames, OnlyQueuedAndActiveGoalsArePending) {
  for (const auto& [state, name] : kGoalStateNames)
    EXPECT_EQ(is_pending(state), state == GoalState::queued || state == GoalState::active) << name;
}

// The names lf-agent's states carry into the API, the history and lf-sim's report.
TEST(FleetNames, AgentStatusesReadBackByName) {
  expect_names<AgentStatus>({{AgentStatus::idle, "idle"},
                             {AgentStatus::tracking, "tracking"},
                             {AgentStatus::holding, "holding"},
                             {AgentStatus::failsafe, "failsafe"}},
                            {"flying", "FAILSAFE"},
                            [](std::string_view name) { return parse_agent_status(name); });
  EXPECT_STREQ(to_string(static_cast<AgentStatus>(7)), "unknown");
}

// The tables are constant expressions: usable where the names must be known at compile time.
static_assert(parse_goal_state("reached") == GoalState::reached);
static_assert(parse_agent_status("holding") == AgentStatus::holding);

}  // namespace
}  // namespace lf::fleet
