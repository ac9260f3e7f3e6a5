// One client of the API, over TCP or a WebSocket (server/line_transport.hpp): reads request lines,
// answers each, and streams the events it subscribed to without ever letting a slow reader stall
// the server (bounded, coalesced queue). Limits, roles and errors are the same on both.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "fleet_api/api_line_splitter.hpp"
#include "fleet_api/api_parse.hpp"
#include "fleet_api/api_requests.hpp"
#include "server/asio.hpp"
#include "server/line_transport.hpp"
#include "server/token_attempt_limiter.hpp"

namespace lf::server {

class ClientConnection;

// What a connection asks of the server for each request: the reply line (without '\n').
using RequestHandler = std::function<std::string(const api::ParsedRequest&, ClientConnection&)>;

struct ConnectionLimits {
  double requests_per_second = 200;         // token bucket refill
  double request_burst = 400;               // token bucket size
  std::size_t event_queue_bytes = 1 << 20;  // stream events beyond this are dropped (counted)
  std::size_t reply_queue_bytes = 8 << 20;  // a client that reads nothing is disconnected
  // Clients at once, TCP and WebSocket together: one more is told so and closed, so that a
  // flood of connections cannot use up the server's file descriptors.
  std::size_t max_clients = 1000;
};

class ClientConnection : public std::enable_shared_from_this<ClientConnection> {
 public:
  ClientConnection(std::unique_ptr<LineTransport> transport, RequestHandler handler,
                   ConnectionLimits limits);
  void start();
  // Thread-safe: queues the event for this client if it subscribed to the stream (and robot).
  void deliver(api::Stream stream, const std::optional<std::string>& robot,
               std::shared_ptr<const nlohmann::ordered_json> data);
  void close();

  // For request handlers (on the connection's thread).
  // Thread-safe: whether any event of the stream could go to this client (the broadcaster skips
  // the others without posting anything).
  bool wants(api::Stream stream) const {
    return (subscribed_.load(std::memory_order_relaxed) >> static_cast<int>(stream)) & 1u;
  }
  void subscribe(const api::StreamSubscription& subscription);
  void unsubscribe(api::Stream stream);
  void set_session_token(std::optional<std::string> token) { session_token_ = std::move(token); }
  const std::optional<std::string>& session_token() const { return session_token_; }
  std::string peer() const { return peer_; }
  const std::string& address() const { return address_; }  // the peer's, without its port
  TokenAttemptLimiter::Connection& token_attempts() { return token_attempts_; }

 private:
  struct Subscription {
    api::StreamSubscription options;
    std::uint64_t seq = 0;
    std::uint64_t dropped = 0;  // since the last line of this stream
    std::map<std::string, std::chrono::steady_clock::time_point> last_sent;  // robot_states
  };

  void read();
  void handle_text(std::string_view text);
  void handle_line(const std::string& line);
  bool take_request_token();
  void enqueue(std::string line);
  void write();
  void queue_event(api::Stream stream, const std::optional<std::string>& robot,
                   const nlohmann::ordered_json& data);

  std::unique_ptr<LineTransport> transport_;
  boost::asio::strand<boost::asio::any_io_executor> strand_;  // the transport's
  RequestHandler handler_;
  ConnectionLimits limits_;
  api::LineSplitter splitter_;
  std::deque<std::string> outgoing_;
  std::size_t outgoing_bytes_ = 0;
  bool writing_ = false;
  bool closed_ = false;
  double tokens_;
  std::chrono::steady_clock::time_point refilled_;
  std::map<api::Stream, Subscription> subscriptions_;
  std::atomic<unsigned> subscribed_{0};  // bit per stream, mirrors subscriptions_
  std::optional<std::string> session_token_;
  std::string peer_;
  std::string address_;
  TokenAttemptLimiter::Connection token_attempts_;
};

}  // namespace lf::server
