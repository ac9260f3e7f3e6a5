#include "control_agents/tools/fleet_clock.hpp"

#include <ctime>

namespace lf::control {

fleet::TimeNs fleet_clock_now() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<fleet::TimeNs>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

}  // namespace lf::control
