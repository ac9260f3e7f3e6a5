#include "sim_fleet/tools/obstacle_reporter.hpp"

#include <exception>
#include <stdexcept>
#include <utility>

#include "fleet_api/api_limits.hpp"
#include "fleet_api/api_request_json.hpp"

namespace lf::sim {
namespace {

constexpr auto kReplyTimeout = std::chrono::seconds(1);
constexpr auto kReconnectInterval = std::chrono::seconds(1);

bool accepted(const nlohmann::json& reply) {
  return reply.is_object() && reply.value("ok", false) == true;
}

// "code: message" of an error reply.
std::string error_of(const nlohmann::json& reply) {
  if (reply.is_null()) return "no reply";
  const auto error = reply.find("error");
  if (error == reply.end() || !error->is_object()) {
    return std::string("unexpected reply ").append(reply.dump());
  }
  return std::string(error->value("code", "error"))
      .append(": ")
      .append(error->value("message", ""));
}

}  // namespace

ObstacleReporter::ObstacleReporter(ReportTarget target, Log log)
    : target_(std::move(target)), log_(std::move(log)) {
  if (!(target_.rate_hz > 0))
    throw std::invalid_argument("obstacle reporter: rate must be positive");
  period_ = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1 / target_.rate_hz));
  sender_ = std::thread([this] { run(); });
}

ObstacleReporter::~ObstacleReporter() {
  stop();
}

void ObstacleReporter::offer(api::ReportObstaclesRequest report) {
  {
    const std::lock_guard lock(mutex_);
    if (stopping_) return;
    if (pending_) ++counts_.superseded;
    pending_ = std::move(report);
  }
  wake_.notify_one();
}

void ObstacleReporter::stop() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (sender_.joinable()) sender_.join();
}

ReportCounts ObstacleReporter::counts() const {
  const std::lock_guard lock(mutex_);
  return counts_;
}

void ObstacleReporter::run() {
  Clock::time_point next_send{};
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stopping_ || pending_; });
    if (stopping_) return;
    if (Clock::now() < next_send) {
      wake_.wait_until(lock, next_send, [&] { return stopping_; });
      continue;
    }
    const api::ReportObstaclesRequest report = std::move(*pending_);
    pending_.reset();
    next_send = Clock::now() + period_;
    lock.unlock();
    std::string failure;
    try {
      failure = deliver(report);
    } catch (const std::exception& error) {  // keeps the thread (and the simulation) alive
      client_.reset();
      failure = error.what();
    }
    lock.lock();
    if (failure.empty()) {
      ++counts_.sent;
    } else {
      ++counts_.failed;
      counts_.last_error = failure;
    }
  }
}

std::string ObstacleReporter::deliver(const api::ReportObstaclesRequest& report) {
  if (!client_) {
    if (Clock::now() < next_connect_) return connection_error_;  // waiting to retry
    const std::string failure = connect();
    if (!failure.empty()) return failure;
  }
  const api::ParsedRequest request{++next_id_, std::nullopt, report};
  const nlohmann::json reply = client_->request(nlohmann::json::parse(api::to_line(request)));
  if (reply.is_null()) return drop_connection("no reply within 1 s or the connection closed");
  if (!accepted(reply)) return error_of(reply);
  return {};
}

std::string ObstacleReporter::connect() {
  next_connect_ = Clock::now() + kReconnectInterval;
  auto client = std::make_unique<clients::LineClient>(target_.host, target_.port,
                                                      std::chrono::milliseconds(0), kReplyTimeout);
  if (!client->connected()) {
    connection_error_ = std::string("cannot connect to ").append(target_.name());
    complain(std::string(connection_error_).append("; retrying every second"));
    return connection_error_;
  }
  const api::ParsedRequest hello{++next_id_, target_.token,
                                 api::HelloRequest{api::kProtocolVersion, "lf-sim"}};
  const nlohmann::json reply = client->request(nlohmann::json::parse(api::to_line(hello)));
  if (!accepted(reply)) {
    connection_error_ = std::string("hello to ")
                            .append(target_.name())
                            .append(" refused: ")
                            .append(error_of(reply));
    complain(std::string(connection_error_).append("; retrying every second"));
    return connection_error_;
  }
  client_ = std::move(client);
  if (!ever_connected_ || complained_) {
    log_(std::string(ever_connected_ ? "reconnected to " : "reporting obstacles to ")
             .append(target_.name()));
  }
  ever_connected_ = true;
  complained_ = false;
  return {};
}

std::string ObstacleReporter::drop_connection(const std::string& why) {
  client_.reset();
  next_connect_ = Clock::now() + kReconnectInterval;
  connection_error_ = std::string("lost ").append(target_.name()).append(": ").append(why);
  complain(std::string(connection_error_).append("; reconnecting every second"));
  return connection_error_;
}

void ObstacleReporter::complain(const std::string& line) {
  if (complained_) return;
  complained_ = true;
  log_(line);
}

}  // namespace lf::sim
