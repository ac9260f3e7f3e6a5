// A blocking client of lf-server's TCP API: one JSON request per line, its reply matched by id,
// stream events kept aside. The base of the client library (benchmarks and tests use it too).
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "clients/tcp_connect.hpp"

namespace lf::clients {

class LineClient {
 public:
  // Connects to host:port (an IPv4 address or a host name), retrying until `patience` runs out.
  // Each attempt waits at most `connect_timeout` for an answer (an address that never answers
  // would otherwise block for minutes); replies wait at most `reply_timeout`.
  LineClient(const std::string& host, unsigned short port,
             std::chrono::milliseconds patience = std::chrono::milliseconds(0),
             std::chrono::milliseconds reply_timeout = std::chrono::seconds(5),
             std::chrono::milliseconds connect_timeout = std::chrono::seconds(5));
  LineClient(const LineClient&) = delete;
  LineClient& operator=(const LineClient&) = delete;

  bool connected() const { return socket_.valid(); }
  // Why it is not connected, naming the address ("cannot reach lf-server at 10.0.0.5:7700: no
  // answer within 5 s"); empty when connected.
  const std::string& connect_error() const { return connect_error_; }
  // Sends `request` with the next id (unless it has one) and returns the reply with that id;
  // null on a closed connection or timeout. Events that arrive meanwhile are kept.
  nlohmann::json request(nlohmann::json request);
  // Raw bytes and raw lines, for tests of framing and malformed input.
  bool send_raw(const std::string& bytes);
  std::optional<std::string> read_line();
  // Events (lines with "type": "event" or "dropped") received so far, oldest first.
  std::deque<nlohmann::json>& events() { return events_; }

 private:
  UniqueFd socket_;
  std::string connect_error_;
  std::int64_t next_id_ = 0;
  std::string buffer_;
  std::deque<nlohmann::json> events_;
};

}  // namespace lf::clients
