#include "server/client_connection.hpp"

#include <algorithm>

#include "fleet_api/api_reply.hpp"

namespace lf::server {

namespace asio = boost::asio;
using asio::ip::tcp;

ClientConnection::ClientConnection(tcp::socket socket, RequestHandler handler,
                                   ConnectionLimits limits)
    : socket_(std::move(socket)),
      strand_(asio::make_strand(socket_.get_executor())),
      handler_(std::move(handler)),
      limits_(limits),
      tokens_(limits.request_burst),
      refilled_(std::chrono::steady_clock::now()) {
  boost::system::error_code error;
  const auto endpoint = socket_.remote_endpoint(error);
  address_ = error ? "unknown" : endpoint.address().to_string();
  peer_ = error ? address_ : address_ + ":" + std::to_string(endpoint.port());
}

void ClientConnection::start() {
  asio::dispatch(strand_, [self = shared_from_this()] { self->read(); });
}

void ClientConnection::close() {
  asio::post(strand_, [self = shared_from_this()] {
    if (self->closed_) return;
    self->closed_ = true;
    boost::system::error_code ignored;
    self->socket_.shutdown(tcp::socket::shutdown_both, ignored);
    self->socket_.close(ignored);
  });
}

void ClientConnection::read() {
  socket_.async_read_some(
      asio::buffer(buffer_),
      asio::bind_executor(
          strand_, [self = shared_from_this()](boost::system::error_code error, std::size_t bytes) {
            if (error) {
              self->closed_ = true;
              return;
            }
            self->handle_bytes(std::string_view(self->buffer_.data(), bytes));
            if (!self->closed_) self->read();
          }));
}

void ClientConnection::handle_bytes(std::string_view bytes) {
  for (auto& frame : splitter_.feed(bytes)) {
    if (const auto* error = std::get_if<api::ApiError>(&frame)) {
      enqueue(api::error_reply(*error));
    } else {
      handle_line(std::get<std::string>(frame));
    }
  }
}

bool ClientConnection::take_request_token() {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - refilled_).count();
  refilled_ = now;
  tokens_ = std::min(limits_.request_burst, tokens_ + elapsed * limits_.requests_per_second);
  if (tokens_ < 1) return false;
  tokens_ -= 1;
  return true;
}

void ClientConnection::handle_line(const std::string& line) {
  api::ParseResult parsed = api::parse_request(line);
  if (const auto* error = std::get_if<api::ApiError>(&parsed)) {
    enqueue(api::error_reply(*error));
    return;
  }
  const auto& request = std::get<api::ParsedRequest>(parsed);
  if (!take_request_token()) {
    enqueue(api::error_reply(request.id, api::ErrorCode::rate_limited,
                             "more than " +
                                 std::to_string(static_cast<int>(limits_.requests_per_second)) +
                                 " requests per second on this connection; retry later"));
    return;
  }
  try {
    enqueue(handler_(request, *this));
  } catch (const std::exception& error) {
    enqueue(api::error_reply(request.id, api::ErrorCode::internal, error.what()));
  }
}

void ClientConnection::enqueue(std::string line) {
  if (closed_) return;
  line.push_back('\n');
  outgoing_bytes_ += line.size();
  outgoing_.push_back(std::move(line));
  if (outgoing_bytes_ > limits_.reply_queue_bytes) {  // it reads nothing: let it go
    closed_ = true;
    boost::system::error_code ignored;
    socket_.close(ignored);
    return;
  }
  if (!writing_) write();
}

void ClientConnection::write() {
  if (outgoing_.empty() || closed_) {
    writing_ = false;
    return;
  }
  writing_ = true;
  asio::async_write(socket_, asio::buffer(outgoing_.front()),
                    asio::bind_executor(strand_, [self = shared_from_this()](
                                                     boost::system::error_code error, std::size_t) {
                      if (error) {
                        self->closed_ = true;
                        return;
                      }
                      self->outgoing_bytes_ -= self->outgoing_.front().size();
                      self->outgoing_.pop_front();
                      self->write();
                    }));
}

void ClientConnection::subscribe(const api::StreamSubscription& subscription) {
  Subscription& entry = subscriptions_[subscription.stream];
  entry.options = subscription;
  entry.last_sent.clear();
  subscribed_.fetch_or(1u << static_cast<int>(subscription.stream));
}

void ClientConnection::unsubscribe(api::Stream stream) {
  subscriptions_.erase(stream);
  subscribed_.fetch_and(~(1u << static_cast<int>(stream)));
}

void ClientConnection::deliver(api::Stream stream, const std::optional<std::string>& robot,
                               std::shared_ptr<const nlohmann::ordered_json> data) {
  if (!wants(stream)) return;
  asio::post(strand_, [self = shared_from_this(), stream, robot, data = std::move(data)] {
    self->queue_event(stream, robot, *data);
  });
}

// Robot states are coalesced to the subscriber's rate per robot; any event past the queue bound
// is dropped and counted, and the count goes out before the stream's next line.
void ClientConnection::queue_event(api::Stream stream, const std::optional<std::string>& robot,
                                   const nlohmann::ordered_json& data) {
  if (closed_) return;
  const auto found = subscriptions_.find(stream);
  if (found == subscriptions_.end()) return;
  Subscription& subscription = found->second;
  const auto& robots = subscription.options.robots;
  if (robot && !robots.empty() && std::find(robots.begin(), robots.end(), *robot) == robots.end())
    return;
  if (stream == api::Stream::robot_states && robot) {
    const auto now = std::chrono::steady_clock::now();
    const double rate = subscription.options.rate_hz.value_or(10);
    auto& last = subscription.last_sent[*robot];
    if (now - last < std::chrono::duration<double>(1.0 / rate)) return;
    last = now;
  }
  if (outgoing_bytes_ > limits_.event_queue_bytes) {
    ++subscription.dropped;
    return;
  }
  if (subscription.dropped > 0) {
    enqueue(api::dropped_line(stream, ++subscription.seq, subscription.dropped));
    subscription.dropped = 0;
  }
  enqueue(api::event_line(stream, ++subscription.seq, data));
}

}  // namespace lf::server
