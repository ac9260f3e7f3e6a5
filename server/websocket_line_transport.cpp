#include "server/websocket_line_transport.hpp"

#include "fleet_api/api_limits.hpp"

namespace lf::server {

namespace asio = boost::asio;
namespace beast = boost::beast;
using asio::ip::tcp;

WebSocketLineTransport::WebSocketLineTransport(WebSocketStream stream)
    : stream_(std::move(stream)), strand_(asio::make_strand(stream_.get_executor())) {
  // A message a little longer than the longest line is still read, so that the line splitter
  // answers it with line_too_long as on TCP; far longer ones close the connection.
  stream_.read_message_max(2 * api::kMaxLineBytes);
  stream_.text(true);
  beast::get_lowest_layer(stream_).expires_never();
  beast::error_code error;
  remote_ = beast::get_lowest_layer(stream_).socket().remote_endpoint(error);
}

// Beast 1.74's websocket operations cannot take a handler bound to a strand of any_io_executor
// (its saved handlers need the older executor interface), so each completion is dispatched to
// the strand instead; the stream's own executor is a strand on the same io_context.
void WebSocketLineTransport::read(ReadHandler handler) {
  stream_.async_read(
      buffer_, [this, handler = std::move(handler)](beast::error_code error, std::size_t) mutable {
        asio::dispatch(strand_, [this, error, handler = std::move(handler)] {
          message_ = error ? std::string() : beast::buffers_to_string(buffer_.data());
          buffer_.consume(buffer_.size());
          handler(error, message_);
        });
      });
}

void WebSocketLineTransport::write(const std::string& data, WriteHandler handler) {
  stream_.async_write(asio::buffer(data), [this, handler = std::move(handler)](
                                              beast::error_code error, std::size_t) mutable {
    asio::dispatch(strand_, [error, handler = std::move(handler)] { handler(error); });
  });
}

void WebSocketLineTransport::close() {
  beast::error_code ignored;
  beast::get_lowest_layer(stream_).socket().shutdown(tcp::socket::shutdown_both, ignored);
  beast::get_lowest_layer(stream_).socket().close(ignored);
}

tcp::endpoint WebSocketLineTransport::remote_endpoint() const {
  return remote_;
}

}  // namespace lf::server
