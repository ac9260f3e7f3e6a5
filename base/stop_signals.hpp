// Clean shutdown of the LF tools on SIGINT and SIGTERM, without a signal handler or any global
// state: StopSignals blocks both signals and collects them with sigtimedwait.
#pragma once

#include <chrono>

namespace lf::base {

// Construct it first thing in main, before any thread exists (DDS starts threads): threads
// inherit the blocked mask, so the signals stay pending until this object collects them. The
// mask is left blocked at destruction, so a signal that comes during shutdown cannot kill the
// process half-way. Not for use from several threads.
class StopSignals {
 public:
  StopSignals();  // throws std::runtime_error when the mask cannot be set
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // True once SIGINT or SIGTERM has come; never blocks.
  bool requested();
  // Sleeps up to `timeout` or until a stop signal comes; true when one has come.
  bool wait_for(std::chrono::nanoseconds timeout);
  int signal_number() const { return signal_; }

 private:
  int signal_ = 0;  // the first stop signal collected, 0 for none
};

}  // namespace lf::base
