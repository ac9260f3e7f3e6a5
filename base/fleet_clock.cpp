#include "base/fleet_clock.hpp"

#include <ctime>

namespace lf::base {

TimeNs fleet_clock_now() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<TimeNs>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

}  // namespace lf::base
