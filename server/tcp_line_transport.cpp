#include "server/tcp_line_transport.hpp"

namespace lf::server {

namespace asio = boost::asio;
using asio::ip::tcp;

TcpLineTransport::TcpLineTransport(tcp::socket socket)
    : socket_(std::move(socket)), strand_(asio::make_strand(socket_.get_executor())) {
  boost::system::error_code error;
  remote_ = socket_.remote_endpoint(error);
}

void TcpLineTransport::read(ReadHandler handler) {
  socket_.async_read_some(
      asio::buffer(buffer_),
      asio::bind_executor(strand_, [this, handler = std::move(handler)](
                                       boost::system::error_code error, std::size_t bytes) {
        handler(error, std::string_view(buffer_.data(), error ? 0 : bytes));
      }));
}

void TcpLineTransport::write(const std::string& data, WriteHandler handler) {
  asio::async_write(socket_, asio::buffer(data),
                    asio::bind_executor(
                        strand_, [handler = std::move(handler)](boost::system::error_code error,
                                                                std::size_t) { handler(error); }));
}

void TcpLineTransport::close() {
  boost::system::error_code ignored;
  socket_.shutdown(tcp::socket::shutdown_both, ignored);
  socket_.close(ignored);
}

tcp::endpoint TcpLineTransport::remote_endpoint() const {
  return remote_;
}

}  // namespace lf::server
