// Expectations that two fleets, as scenario::Scenario or planner::Instance (the same field names),
// have the same agents with their mixed-fleet bodies and the same step and acceleration limits:
// what the file round trips of scenario_file_test and instance_io_test compare.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>

namespace lf::test {

template <class Fleet>
void expect_same_agents_and_limits(const Fleet& a, const Fleet& b) {
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t i = 0; i < a.agents.size(); ++i) {
    SCOPED_TRACE(a.agents[i].id);
    EXPECT_EQ(a.agents[i].id, b.agents[i].id);
    EXPECT_EQ(a.agents[i].start, b.agents[i].start);
    EXPECT_EQ(a.agents[i].goal, b.agents[i].goal);
    EXPECT_EQ(a.agents[i].velocity, b.agents[i].velocity);
    EXPECT_EQ(a.agents[i].radius, b.agents[i].radius);
    EXPECT_EQ(a.agents[i].max_speed, b.agents[i].max_speed);
    EXPECT_EQ(a.agents[i].kind, b.agents[i].kind);
    EXPECT_EQ(a.agents[i].height, b.agents[i].height);
  }
  EXPECT_EQ(a.max_acceleration, b.max_acceleration);
  EXPECT_EQ(a.multirotor_max_acceleration, b.multirotor_max_acceleration);
  EXPECT_EQ(a.ground_max_acceleration, b.ground_max_acceleration);
  EXPECT_EQ(a.step_duration, b.step_duration);
}

}  // namespace lf::test
