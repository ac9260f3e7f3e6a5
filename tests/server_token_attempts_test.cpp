// TokenAttemptLimiter on a fake clock: failed tokens pause a connection after its bound, an
// address after its bound within the window (for every connection from it), and both pauses end.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "server/token_attempt_limiter.hpp"

namespace lf::server {
namespace {

using std::chrono::milliseconds;
using Clock = TokenAttemptLimiter::Clock;

class TokenAttempts : public ::testing::Test {
 protected:
  TokenAttemptLimits limits{.per_connection = 3,
                            .per_address = 5,
                            .window = milliseconds(60000),
                            .pause = milliseconds(10000)};
  Clock::time_point now{};
  TokenAttemptLimiter limiter{limits, [this] { return now; }};

  void fail(TokenAttemptLimiter::Connection& connection, int times,
            const std::string& address = "10.0.0.1") {
    for (int i = 0; i < times; ++i) limiter.failed(address, connection);
  }
};

TEST_F(TokenAttempts, AConnectionPausesAtItsBoundAndResumesAfterThePause) {
  TokenAttemptLimiter::Connection connection;
  fail(connection, 2);
  EXPECT_EQ(limiter.refused_for("10.0.0.1", connection), milliseconds(0));
  EXPECT_TRUE(limiter.failed("10.0.0.1", connection));  // the third starts the pause
  EXPECT_EQ(limiter.refused_for("10.0.0.1", connection), milliseconds(10000));
  now += milliseconds(9999);
  EXPECT_EQ(limiter.refused_for("10.0.0.1", connection), milliseconds(1));
  now += milliseconds(1);
  EXPECT_EQ(limiter.refused_for("10.0.0.1", connection), milliseconds(0));
  fail(connection, 1);  // a fresh count after the pause (and the address's fourth)
  EXPECT_EQ(limiter.refused_for("10.0.0.1", connection), milliseconds(0));
}

TEST_F(TokenAttempts, AnAddressPausesForEveryConnectionFromIt) {
  TokenAttemptLimiter::Connection first, second, fresh, elsewhere;
  fail(first, 2);
  fail(second, 2);
  EXPECT_EQ(limiter.refused_for("10.0.0.1", fresh), milliseconds(0));
  fail(fresh, 1);  // the address's fifth
  EXPECT_EQ(limiter.refused_for("10.0.0.1", TokenAttemptLimiter::Connection{}),
            milliseconds(10000));
  EXPECT_EQ(limiter.refused_for("10.0.0.2", elsewhere), milliseconds(0));
  now += milliseconds(10000);
  EXPECT_EQ(limiter.refused_for("10.0.0.1", TokenAttemptLimiter::Connection{}), milliseconds(0));
}

TEST_F(TokenAttempts, AddressFailuresOlderThanTheWindowDoNotCount) {
  for (int i = 0; i < 4; ++i) {
    TokenAttemptLimiter::Connection connection;
    fail(connection, 1);
  }
  now += milliseconds(60000);
  TokenAttemptLimiter::Connection late;
  fail(late, 1);  // the first four left the window: one of five
  EXPECT_EQ(limiter.refused_for("10.0.0.1", TokenAttemptLimiter::Connection{}), milliseconds(0));
  for (int i = 0; i < 4; ++i) {
    TokenAttemptLimiter::Connection connection;
    fail(connection, 1);
  }
  EXPECT_EQ(limiter.refused_for("10.0.0.1", TokenAttemptLimiter::Connection{}),
            milliseconds(10000));
}

TEST_F(TokenAttempts, QuietAddressesAreForgottenButPausedOnesKept) {
  for (int i = 0; i < 3000; ++i) {
    TokenAttemptLimiter::Connection connection;
    fail(connection, 1, "10.1." + std::to_string(i / 256) + "." + std::to_string(i % 256));
    now += milliseconds(100);  // 600 of them within the window at any time
  }
  EXPECT_LE(limiter.tracked_addresses(), 1024u);
  TokenAttemptLimiter::Connection connection;
  fail(connection, 5, "10.9.9.9");
  for (int i = 0; i < 2000; ++i) {
    TokenAttemptLimiter::Connection other;
    fail(other, 1, "10.2." + std::to_string(i / 256) + "." + std::to_string(i % 256));
    now += milliseconds(1);
  }
  EXPECT_GT(limiter.refused_for("10.9.9.9", TokenAttemptLimiter::Connection{}), milliseconds(0));
}

}  // namespace
}  // namespace lf::server
