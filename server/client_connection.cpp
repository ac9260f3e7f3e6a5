#include "server/client_connection.hpp"

#include <algorithm>

#include "fleet_api/api_reply.hpp"

namespace lf::server {

namespace asio = boost::asio;
using asio::ip::tcp;

ClientConnection::ClientConnection(std::unique_ptr<LineTransport> transport, RequestHandler handler,
                                   ConnectionLimits limits)
    : transport_(std::move(transport)),
      strand_(transport_->strand()),
      handler_(std::move(handler)),
      limits_(limits),
      tokens_(limits.request_burst),
      refilled_(std::chrono::steady_clock::now()) {
  const tcp::endpoint endpoint = transport_->remote_endpoint();
  const bool known = endpoint.port() != 0;
  address_ = known ? endpoint.address().to_string() : "unknown";
  peer_ = known ? address_ + ":" + std::to_string(endpoint.port()) : address_;
}

void ClientConnection::start() {
  asio::dispatch(strand_, [self = shared_from_this()] { self->read(); });
}

void ClientConnection::close() {
  asio::post(strand_, [self = shared_from_this()] {
    if (self->closed_) return;
    self->closed_ = true;
    self->transport_->close();
  });
}

void ClientConnection::read() {
  transport_->read(
      [self = shared_from_this()](boost::system::error_code error, std::string_view text) {
        if (error) {
          self->closed_ = true;
          return;
        }
        self->handle_text(text);
        if (!self->closed_) self->read();
      });
}

// Bytes of a TCP stream, or one WebSocket message, which is one line as if it ended in '\n'.
void ClientConnection::handle_text(std::string_view text) {
  auto frames = splitter_.feed(text);
  if (transport_->frames_messages()) {
    auto last = splitter_.feed("\n");
    frames.insert(frames.end(), std::make_move_iterator(last.begin()),
                  std::make_move_iterator(last.end()));
  }
  for (auto& frame : frames) {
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
  if (!transport_->frames_messages()) line.push_back('\n');
  outgoing_bytes_ += line.size();
  outgoing_.push_back(std::move(line));
  if (outgoing_bytes_ > limits_.reply_queue_bytes) {  // it reads nothing: let it go
    closed_ = true;
    transport_->close();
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
  transport_->write(outgoing_.front(),
                    [self = shared_from_this()](boost::system::error_code error) {
                      if (error) {
                        self->closed_ = true;
                        return;
                      }
                      self->outgoing_bytes_ -= self->outgoing_.front().size();
                      self->outgoing_.pop_front();
                      self->write();
                    });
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
