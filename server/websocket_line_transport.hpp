// The web view's transport: the API's JSON lines over a WebSocket, one line per text message
// (docs/api.md, "Transport and framing"), on a stream whose HTTP upgrade HttpListener accepted.
#pragma once

// clang-format off
#include "server/asio.hpp"
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
// clang-format on

#include "server/line_transport.hpp"

namespace lf::server {

using WebSocketStream = boost::beast::websocket::stream<boost::beast::tcp_stream>;

class WebSocketLineTransport final : public LineTransport {
 public:
  // `stream` has completed its handshake; its executor is a strand.
  explicit WebSocketLineTransport(WebSocketStream stream);

  boost::asio::strand<boost::asio::any_io_executor>& strand() override { return strand_; }
  void read(ReadHandler handler) override;
  void write(const std::string& data, WriteHandler handler) override;
  void close() override;
  bool frames_messages() const override { return true; }
  boost::asio::ip::tcp::endpoint remote_endpoint() const override;

 private:
  WebSocketStream stream_;
  boost::asio::strand<boost::asio::any_io_executor> strand_;
  boost::beast::flat_buffer buffer_;
  std::string message_;
  boost::asio::ip::tcp::endpoint remote_;  // kept: a closed socket no longer knows it
};

}  // namespace lf::server
