// StopSignals (base/stop_signals.hpp): SIGINT and SIGTERM blocked and collected without a handler,
// so a signal raised at the process stays pending until requested() or wait_for() takes it.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>

#include "base/stop_signals.hpp"

namespace lf::base {
namespace {

using namespace std::chrono_literals;

TEST(StopSignals, NothingRequestedWithoutASignal) {
  StopSignals stop;
  EXPECT_FALSE(stop.requested());
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(stop.wait_for(20ms));
  EXPECT_GE(std::chrono::steady_clock::now() - start, 19ms);
  EXPECT_EQ(stop.signal_number(), 0);
}

TEST(StopSignals, ARaisedSignalIsCollectedAndKept) {
  for (const int signal : {SIGTERM, SIGINT}) {
    StopSignals stop;
    ASSERT_EQ(std::raise(signal), 0);  // blocked: pending instead of ending the test
    EXPECT_TRUE(stop.wait_for(1s));
    EXPECT_EQ(stop.signal_number(), signal);
    EXPECT_TRUE(stop.requested());  // kept once collected
  }
}

}  // namespace
}  // namespace lf::base
