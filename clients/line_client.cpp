#include "clients/line_client.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <thread>

namespace lf::clients {

namespace {

int connect_once(const std::string& host, unsigned short port,
                 std::chrono::milliseconds reply_timeout) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  timeval timeout{};
  timeout.tv_sec = reply_timeout.count() / 1000;
  timeout.tv_usec = (reply_timeout.count() % 1000) * 1000;
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  if (::inet_pton(AF_INET, host.c_str(), &address.sin_addr) != 1 ||
      ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

}  // namespace

LineClient::LineClient(const std::string& host, unsigned short port,
                       std::chrono::milliseconds patience,
                       std::chrono::milliseconds reply_timeout) {
  const auto deadline = std::chrono::steady_clock::now() + patience;
  for (;;) {
    fd_ = connect_once(host, port, reply_timeout);
    if (fd_ >= 0 || std::chrono::steady_clock::now() >= deadline) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

LineClient::~LineClient() {
  if (fd_ >= 0) ::close(fd_);
}

bool LineClient::send_raw(const std::string& bytes) {
  std::size_t sent = 0;
  while (fd_ >= 0 && sent < bytes.size()) {
    const auto n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return fd_ >= 0;
}

std::optional<std::string> LineClient::read_line() {
  for (;;) {
    if (const auto end = buffer_.find('\n'); end != std::string::npos) {
      std::string line = buffer_.substr(0, end);
      buffer_.erase(0, end + 1);
      return line;
    }
    char chunk[16384];
    const auto n = fd_ >= 0 ? ::recv(fd_, chunk, sizeof chunk, 0) : -1;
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
