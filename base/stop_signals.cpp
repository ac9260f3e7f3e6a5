#include "base/stop_signals.hpp"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <string>

namespace lf::base {
namespace {

sigset_t stop_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

timespec to_timespec(std::chrono::nanoseconds duration) {
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(duration);
  return {static_cast<time_t>(seconds.count()), static_cast<long>((duration - seconds).count())};
}

}  // namespace

StopSignals::StopSignals() {
  const sigset_t set = stop_set();
  if (const int error = pthread_sigmask(SIG_BLOCK, &set, nullptr); error != 0) {
    throw std::runtime_error(
        std::string("cannot block SIGINT and SIGTERM: ").append(std::strerror(error)));
  }
}

bool StopSignals::requested() {
  return wait_for(std::chrono::nanoseconds(0));
}

bool StopSignals::wait_for(std::chrono::nanoseconds timeout) {
  if (signal_ != 0) return true;
  const sigset_t set = stop_set();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left =
        std::max(std::chrono::nanoseconds(0),
                 std::chrono::nanoseconds(deadline - std::chrono::steady_clock::now()));
    const timespec wait = to_timespec(left);
    const int received = sigtimedwait(&set, nullptr, &wait);
    if (received > 0) {
      signal_ = received;
      return true;
    }
    // EAGAIN: the timeout passed; EINTR: another signal (e.g. SIGCHLD) woke us, wait on.
    if (errno != EINTR || left.count() == 0) return false;
  }
}

}  // namespace lf::base
