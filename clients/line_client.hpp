// A blocking client of lf-server's TCP API: one JSON request per line, its reply matched by id,
// stream events kept aside. The base of the client library (benchmarks and tests use it too).
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace lf::clients {

class LineClient {
 public:
  // Connects to host:port (IPv4), retrying until `patience` runs out; replies wait at most
  // `reply_timeout`.
  LineClient(const std::string& host, unsigned short port,
             std::chrono::milliseconds patience = std::chrono::milliseconds(0),
             std::chrono::milliseconds reply_timeout = std::chrono::seconds(5));
  ~LineClient();
  LineClient(const LineClient&) = delete;
  LineClient& operator=(const LineClient&) = delete;

  bool connected() const { return fd_ >= 0; }
  // Sends `request` with the next id (unless it has one) and returns the reply with that id;
  // null on a closed connection or timeout. Events that arrive meanwhile are kept.
  nlohmann::json request(nlohmann::json request);
  // Raw bytes and raw lines, for tests of framing and malformed input.
  bool send_raw(const std::string& bytes);
  std::optional<std::string> read_line();
  // Events (lines with "type": "event" or "dropped") received so far, oldest first.
  std::deque<nlohmann::json>& events() { return events_; }

 private:
  int fd_ = -1;
  std::int64_t next_id_ = 0;
  std::string buffer_;
  std::deque<nlohmann::json> events_;
};

}  // namespace lf::clients
