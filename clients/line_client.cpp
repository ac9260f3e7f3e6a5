#include "clients/line_client.hpp"

#include <sys/socket.h>
#include <sys/time.h>

#include <thread>

namespace lf::clients {

namespace {

void set_receive_timeout(int fd, std::chrono::milliseconds timeout) {
  timeval value{};
  value.tv_sec = timeout.count() / 1000;
  value.tv_usec = (timeout.count() % 1000) * 1000;
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &value, sizeof value);
}

}  // namespace

LineClient::LineClient(const std::string& host, unsigned short port,
                       std::chrono::milliseconds patience, std::chrono::milliseconds reply_timeout,
                       std::chrono::milliseconds connect_timeout) {
  const auto deadline = std::chrono::steady_clock::now() + patience;
  for (;;) {
    TcpConnection attempt = connect_tcp(host, port, connect_timeout);
    if (attempt.socket.valid()) {
      socket_ = std::move(attempt.socket);
      set_receive_timeout(socket_.get(), reply_timeout);
      connect_error_.clear();
      return;
    }
    connect_error_ = "cannot reach lf-server at " + endpoint(host, port) + ": " + attempt.error;
    if (std::chrono::steady_clock::now() >= deadline) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

bool LineClient::send_raw(const std::string& bytes) {
  std::size_t sent = 0;
  while (socket_.valid() && sent < bytes.size()) {
    const auto n = ::send(socket_.get(), bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return socket_.valid();
}

std::optional<std::string> LineClient::read_line() {
  for (;;) {
    if (const auto end = buffer_.find('\n'); end != std::string::npos) {
      std::string line = buffer_.substr(0, end);
      buffer_.erase(0, end + 1);
      return line;
    }
    char chunk[16384];
    const auto n = socket_.valid() ? ::recv(socket_.get(), chunk, sizeof chunk, 0) : -1;
    if (n <= 0) return std::nullopt;
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

nlohmann::json LineClient::request(nlohmann::json request) {
  if (!request.contains("id")) request["id"] = ++next_id_;
  const nlohmann::json id = request["id"];
  if (!send_raw(request.dump() + "\n")) return nullptr;
  while (const auto line = read_line()) {
    nlohmann::json reply = nlohmann::json::parse(*line, nullptr, false);
    if (!reply.is_object()) continue;
    const std::string type = reply.value("type", "");
    if (type == "event" || type == "dropped") {
      events_.push_back(std::move(reply));
      continue;
    }
    if (reply.contains("id") && reply["id"] == id) return reply;
  }
  return nullptr;
}

}  // namespace lf::clients
