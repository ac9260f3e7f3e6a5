// What carries one API client's lines, so that one ClientConnection serves TCP and WebSocket
// clients alike (docs/api.md, "Transport and framing"): a TCP socket carries newline-framed bytes,
// a WebSocket one line per text message. Every completion runs on the transport's strand.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "server/asio.hpp"

namespace lf::server {

class LineTransport {
 public:
  using ReadHandler = std::function<void(boost::system::error_code, std::string_view text)>;
  using WriteHandler = std::function<void(boost::system::error_code)>;

  virtual ~LineTransport() = default;

  // The strand every handler runs on; the connection's own work goes there too.
  virtual boost::asio::strand<boost::asio::any_io_executor>& strand() = 0;
  // Reads what comes next: bytes of the stream (TCP) or one whole message (WebSocket).
  virtual void read(ReadHandler handler) = 0;
  // Sends `data`, which must live until the handler runs: a line with its '\n' (TCP), or one
  // line as a text message (WebSocket).
  virtual void write(const std::string& data, WriteHandler handler) = 0;
  // Closes at once; pending operations complete with an error.
  virtual void close() = 0;
  // True when each message read is one line and each line written is one message.
  virtual bool frames_messages() const = 0;
  // The peer's address and port as they were when the connection was made (unspecified when the
  // socket could not tell).
  virtual boost::asio::ip::tcp::endpoint remote_endpoint() const = 0;
};

}  // namespace lf::server
