// Connecting to lf-server within a deadline (clients/tcp_connect.hpp): LineClient and FleetClient
// give up on an address that never answers after their timeout, not after the kernel's minutes of
// SYN retries, with an error naming the address. The address that never answers is a loopback
// listener whose accept queue is full (tests/support/stalled_listener.hpp), so no network is used.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <chrono>
#include <string>

#include "clients/fleet_client.hpp"
#include "clients/line_client.hpp"
#include "clients/tcp_connect.hpp"
#include "tests/support/stalled_listener.hpp"

namespace lf::test {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string loopback(unsigned short port) {
  return std::string("127.0.0.1:").append(std::to_string(port));
}

// A loopback socket bound to a port but not listening: connects to it are refused at once.
class ClosedPort {
 public:
  ClosedPort() : socket_(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0)) {
    if (const auto address = bind_to_loopback(socket_.get())) port_ = ntohs(address->sin_port);
  }
  unsigned short port() const { return port_; }

 private:
  clients::UniqueFd socket_;
  unsigned short port_ = 0;
};

TEST(ConnectTimeout, LineClientGivesUpOnAServerThatNeverAnswers) {
  const StalledListener listener;
  ASSERT_TRUE(listener.full()) << "could not fill the listener's accept queue";
  const auto start = Clock::now();
  const clients::LineClient client("127.0.0.1", listener.port(), 0ms, 5s, 500ms);
  const auto waited = Clock::now() - start;
  EXPECT_FALSE(client.connected());
  EXPECT_GE(waited, 450ms);
  EXPECT_LT(waited, 1500ms);
  EXPECT_EQ(client.connect_error(),
            "cannot reach lf-server at " + loopback(listener.port()) + ": no answer within 500 ms");
}

TEST(ConnectTimeout, LineClientPatienceRetriesTimedOutAttempts) {
  const StalledListener listener;
  ASSERT_TRUE(listener.full());
  const auto start = Clock::now();
  const clients::LineClient client("127.0.0.1", listener.port(), 500ms, 5s, 300ms);
  const auto waited = Clock::now() - start;
  EXPECT_FALSE(client.connected());
  EXPECT_GE(waited, 550ms);  // two attempts of 300 ms: it retried after the first timed out
  EXPECT_LT(waited, 1500ms);
  EXPECT_TRUE(contains(client.connect_error(), "no answer within 300 ms"))
      << client.connect_error();
}

TEST(ConnectTimeout, LineClientNamesARefusedAddress) {
  const ClosedPort closed;
  const auto start = Clock::now();
  const clients::LineClient client("127.0.0.1", closed.port());
  EXPECT_LT(Clock::now() - start, 1s);
  EXPECT_FALSE(client.connected());
  EXPECT_EQ(client.connect_error(),
            "cannot reach lf-server at " + loopback(closed.port()) + ": Connection refused");
}

TEST(ConnectTimeout, LineClientConnectsToAListeningServerByAddressOrName) {
  clients::UniqueFd listener(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof address;
  ASSERT_EQ(::bind(listener.get(), reinterpret_cast<sockaddr*>(&address), size), 0);
  ASSERT_EQ(::listen(listener.get(), 8), 0);
  ASSERT_EQ(::getsockname(listener.get(), reinterpret_cast<sockaddr*>(&address), &size), 0);
  const unsigned short port = ntohs(address.sin_port);
  for (const char* host : {"127.0.0.1", "localhost"}) {
    const clients::LineClient client(host, port, 0ms, 5s, 500ms);
    EXPECT_TRUE(client.connected()) << host << ": " << client.connect_error();
    EXPECT_EQ(client.connect_error(), "") << host;
  }
}

TEST(ConnectTimeout, FleetClientGivesUpAfterItsReplyTimeout) {
  const StalledListener listener;
  ASSERT_TRUE(listener.full());
  clients::ClientOptions options;
  options.port = listener.port();
  options.reply_timeout = 500ms;
  options.reconnect = false;
  const auto start = Clock::now();
  try {
    clients::FleetClient client(options);
    ADD_FAILURE() << "connected to a server that never answers";
  } catch (const clients::ConnectionLost& lost) {
    const std::string where = loopback(listener.port());
    EXPECT_EQ(std::string(lost.what()), "cannot reach lf-server at " + where +
                                            ": no answer within 500 ms (is lf-server running at " +
                                            where + "?)");
  }
  EXPECT_LT(Clock::now() - start, 1500ms);
}

}  // namespace
}  // namespace lf::test
