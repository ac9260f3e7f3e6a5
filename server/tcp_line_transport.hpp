// The TCP API's transport: newline-framed lines on a plain socket (docs/api.md).
#pragma once

#include <array>

#include "server/line_transport.hpp"

namespace lf::server {

class TcpLineTransport final : public LineTransport {
 public:
  explicit TcpLineTransport(boost::asio::ip::tcp::socket socket);

  boost::asio::strand<boost::asio::any_io_executor>& strand() override { return strand_; }
  void read(ReadHandler handler) override;
  void write(const std::string& data, WriteHandler handler) override;
  void close() override;
  bool frames_messages() const override { return false; }
  boost::asio::ip::tcp::endpoint remote_endpoint() const override;

 private:
  boost::asio::ip::tcp::socket socket_;
  boost::asio::strand<boost::asio::any_io_executor> strand_;
  std::array<char, 64 * 1024> buffer_{};
  boost::asio::ip::tcp::endpoint remote_;  // kept: a closed socket no longer knows it
};

}  // namespace lf::server
