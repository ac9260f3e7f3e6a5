// ReconnectBackoff, the reconnection delays of FleetClient: exponential from `initial`, capped at
// `max` (jitter included), jittered within ±jitter, and the same for the same seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "clients/reconnect_backoff.hpp"

namespace {

using lf::clients::BackoffOptions;
using lf::clients::ReconnectBackoff;
using std::chrono::milliseconds;

std::vector<long> delays(ReconnectBackoff& backoff, int count) {
  std::vector<long> out;
  for (int i = 0; i < count; ++i) out.push_back(static_cast<long>(backoff.next_delay().count()));
  return out;
}

BackoffOptions options(double jitter, std::uint64_t seed) {
  BackoffOptions o;  // initial 100 ms, max 5 s, factor 2
  o.jitter = jitter;
  o.seed = seed;
  return o;
}

TEST(ReconnectBackoff, WithoutJitterDoublesUpToTheCap) {
  ReconnectBackoff backoff(options(0.0, 1));
  EXPECT_EQ(delays(backoff, 9),
            (std::vector<long>{100, 200, 400, 800, 1600, 3200, 5000, 5000, 5000}));
  EXPECT_EQ(backoff.attempts(), 9);
  backoff.reset();
  EXPECT_EQ(backoff.attempts(), 0);
  EXPECT_EQ(backoff.next_delay(), milliseconds(100));
}

TEST(ReconnectBackoff, JitterStaysWithinItsFractionAndUnderTheCap) {
  ReconnectBackoff backoff(options(0.25, 7));
  double base = 100;
  bool varied = false;
  for (int i = 0; i < 40; ++i) {
    const double delay = static_cast<double>(backoff.next_delay().count());
    EXPECT_GE(delay, std::floor(0.75 * base)) << "attempt " << i;
    EXPECT_LE(delay, std::min(5000.0, std::ceil(1.25 * base))) << "attempt " << i;
    varied |= delay != base;
    base = std::min(5000.0, base * 2);
  }
  EXPECT_TRUE(varied);
}

TEST(ReconnectBackoff, TheSameSeedGivesTheSameDelays) {
  ReconnectBackoff a(options(0.5, 42)), b(options(0.5, 42)), c(options(0.5, 43));
  const auto first = delays(a, 20);
  EXPECT_EQ(first, delays(b, 20));
  EXPECT_NE(first, delays(c, 20));
}

TEST(ReconnectBackoff, ALongOutageStaysAtTheCap) {
  BackoffOptions o = options(0.1, 3);
  o.max = milliseconds(2000);
  o.factor = 3;
  ReconnectBackoff backoff(o);
  for (int i = 0; i < 5000; ++i) {
    const auto delay = backoff.next_delay();
    ASSERT_LE(delay, milliseconds(2000)) << "attempt " << i;
    if (i > 10) {
      ASSERT_GE(delay, milliseconds(1800)) << "attempt " << i;
    }
  }
}

TEST(ReconnectBackoff, BadOptionsAreRefused) {
  BackoffOptions zero = options(0, 1);
  zero.initial = milliseconds(0);
  EXPECT_THROW(ReconnectBackoff{zero}, std::invalid_argument);
  BackoffOptions inverted = options(0, 1);
  inverted.max = milliseconds(50);
  EXPECT_THROW(ReconnectBackoff{inverted}, std::invalid_argument);
  BackoffOptions shrinking = options(0, 1);
  shrinking.factor = 0.5;
  EXPECT_THROW(ReconnectBackoff{shrinking}, std::invalid_argument);
  EXPECT_THROW(ReconnectBackoff{options(1.5, 1)}, std::invalid_argument);
}

}  // namespace
