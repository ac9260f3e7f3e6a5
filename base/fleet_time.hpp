// The fleet's one time base across processes: nanoseconds on the fleet clock, as an int64. In real
// time that is the unix epoch (CLOCK_REALTIME, base/fleet_clock.hpp); in the simulator's lock-step
// mode it is simulated time, carried by the pose stamps (fleet_api/README.md, "Time base").
#pragma once

#include <cstdint>

namespace lf::base {

// Nanoseconds on the fleet clock: every stamp and t0 on the wire.
using TimeNs = std::int64_t;

inline constexpr double seconds(TimeNs t) {
  return static_cast<double>(t) * 1e-9;
}
inline constexpr TimeNs nanoseconds(double s) {
  return static_cast<TimeNs>(s * 1e9);
}

}  // namespace lf::base
