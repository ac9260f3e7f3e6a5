// lf-bench-fleet's target-following measures from a recording (bench/follow_metrics): slots round
// the target's true position, each robot on its own by the least squared distance, the radius
// error and the gap to the target after the settling time; and what it says without a target.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "bench/follow_metrics.hpp"

namespace lf::test {
namespace {

using nlohmann::json;

// Two robots and a target walking along x at 0.1 m per sample; the robots are on the circle of
// radius 1 at +x and -x, robot a 0.1 m further out than its slot, robot b 0.2 m behind in y.
json recording(int samples) {
  json times = json::array(), a = json::array(), b = json::array(), target = json::array();
  for (int k = 0; k < samples; ++k) {
    const double x = 1 + 0.1 * k;
    times.push_back(100.0 * k);
    target.push_back({x, 3});
    a.push_back({x + 1.1, 3, 0});
    b.push_back({x - 1, 2.8, 0});
  }
  return {{"times_ms", times},
          {"paths", {{{"id", "a"}, {"path", a}}, {{"id", "b"}, {"path", b}}}},
          {"instance", {{"agent_radius", 0.2}}},
          {"scripted_obstacles",
           {{{"id", "leader"}, {"type", "cylinder"}, {"radius", 0.25}, {"positions", target}}}}};
}

TEST(FollowMetrics, EachRobotAgainstItsSlotRoundTheTargetAfterSettling) {
  const nlohmann::ordered_json follow =
      bench::follow_metrics_json(recording(20), {"leader", 1.0, 0.5});
  ASSERT_EQ(follow["error"], "") << follow.dump(2);
  EXPECT_EQ(follow["samples"], 15);  // from 0.5 s on: samples 5 to 19
  EXPECT_NEAR(follow["robots"][0]["p95"].get<double>(), 0.1, 1e-9);
  EXPECT_NEAR(follow["robots"][1]["max"].get<double>(), 0.2, 1e-9);
  EXPECT_NEAR(follow["slot_error_m"]["max"].get<double>(), 0.2, 1e-9);
  EXPECT_NEAR(follow["radius_error_m"]["p50"].get<double>(), 0.02, 1e-3);  // sqrt(1.04) - 1
  EXPECT_NEAR(follow["radius_error_m"]["max"].get<double>(), 0.1, 1e-9);
  // Robot b's centre is sqrt(1.04) m from the target's: less both radii.
  EXPECT_NEAR(follow["min_target_gap_m"].get<double>(), std::sqrt(1.04) - 0.45, 1e-3);
}

TEST(FollowMetrics, SaysWhyNothingWasMeasured) {
  EXPECT_NE(bench::follow_metrics_json(recording(5), {"nobody", 1.0, 0})["error"], "");
  EXPECT_NE(bench::follow_metrics_json(recording(5), {"leader", 1.0, 60})["error"], "");
  EXPECT_NE(bench::follow_metrics_json(std::string("/nonexistent/recording.json"), {"leader"})
                .value("error", ""),
            "");
}

}  // namespace
}  // namespace lf::test
