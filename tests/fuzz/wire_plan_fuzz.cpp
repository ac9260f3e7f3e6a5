// Fuzz target: a Plan sample as it arrives off the wire, through the path an agent takes with it:
// from_wire (wire validation), plan_rejection (the agent's checks) and, when accepted, the
// reference trajectory that follows it on the agent's clock.
// Promises checked: no crash, hang or undefined behaviour; refusals are one line; a plan the
// agent accepts gives a finite reference at every step.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "control_agents/plan_validation.hpp"
#include "control_agents/reference_trajectory.hpp"
#include "fleet_api/wire_conversions.hpp"
#include "fleet_api/wire_validation.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

constexpr lf::fleet::TimeNs kAgentStart = 1'766'000'000'000'000'000;  // ns, a 2025 clock
constexpr lf::fleet::TimeNs kControlStep = 20'000'000;                // ns, 50 Hz

double any_double(FuzzedDataProvider& input) {
  double value = 0;
  const auto bytes = input.ConsumeBytes<std::uint8_t>(sizeof value);
  if (!bytes.empty()) std::memcpy(&value, bytes.data(), bytes.size());  // NaN, inf, 1e308: any
  return value;
}

lf_dds_Vector3 any_vector(FuzzedDataProvider& input) {
  return {any_double(input), any_double(input), any_double(input)};
}

// The sample's fields from the input; t0 is near the agent's clock or anywhere.
lf_dds_Plan any_plan(FuzzedDataProvider& input, std::vector<lf_dds_Vector3>& waypoints) {
  lf_dds_Plan plan{};
  const auto robot = input.ConsumeBytes<char>(sizeof plan.robot);
  std::copy(robot.begin(), robot.end(), plan.robot);  // not always terminated
  plan.plan_id = input.ConsumeIntegral<std::uint64_t>();
  plan.t0 = input.ConsumeBool() ? kAgentStart + input.ConsumeIntegral<std::int32_t>() * 1000LL
                                : input.ConsumeIntegral<std::int64_t>();
  plan.dt = input.ConsumeBool() ? input.ConsumeFloatingPointInRange(0.0, 2.0) : any_double(input);
  const std::size_t count =
      input.ConsumeIntegralInRange<std::size_t>(0, 2 * lf_dds_PLAN_MAX_WAYPOINTS);
  for (std::size_t k = 0; k < count && input.remaining_bytes() > 0; ++k) {
    waypoints.push_back(input.ConsumeBool()
                            ? lf_dds_Vector3{input.ConsumeFloatingPointInRange(-20.0, 20.0),
                                             input.ConsumeFloatingPointInRange(-20.0, 20.0),
                                             input.ConsumeFloatingPointInRange(0.0, 3.0)}
                            : any_vector(input));
  }
  plan.waypoints._length = static_cast<std::uint32_t>(waypoints.size());
  plan.waypoints._maximum = plan.waypoints._length;
  plan.waypoints._buffer = waypoints.data();
  plan.start_velocity = any_vector(input);
  return plan;
}

void follow_accepted(const lf::fleet::PlanMessage& message, FuzzedDataProvider& input) {
  lf::control::ReferenceTrajectory reference;
  reference.start(kAgentStart, {0, 0, 1});
  reference.follow(message);
  const int steps = input.ConsumeIntegralInRange(1, 500);
  for (int k = 0; k <= steps; ++k) {
    const auto& state = reference.advance(kAgentStart + k * kControlStep);
    if (!(state.position.allFinite() && state.velocity.allFinite()))
      std::fprintf(stderr, "fuzz: step %d of a plan of %zu waypoints, dt %g s, t0 %+g s\n", k,
                   message.waypoints.size(), message.dt,
                   lf::fleet::seconds(message.t0 - kAgentStart));
    lf::fuzz::require(
        state.position.allFinite() && state.velocity.allFinite() && state.acceleration.allFinite(),
        "an accepted plan gives a finite reference");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider input(data, size);
  std::vector<lf_dds_Vector3> waypoints;
  const lf_dds_Plan sample = any_plan(input, waypoints);
  lf::fleet::PlanMessage message;
  try {
    message = lf::dds::from_wire(sample);
  } catch (const lf::dds::InvalidMessage& error) {
    lf::fuzz::require_one_line(error.what(), "wire validation's error is one line");
    return 0;
  }
  const std::string refusal =
      lf::control::plan_rejection(message, message.robot, std::nullopt, kAgentStart);
  if (!refusal.empty()) {
    lf::fuzz::require_one_line(refusal, "the agent's refusal is one line");
    return 0;
  }
  follow_accepted(message, input);
  return 0;
}
