#include "clients/fleet_client.hpp"

#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "clients/fleet_connection.hpp"
#include "fleet_api/api_limits.hpp"
#include "fleet_api/api_request_json.hpp"

namespace lf::clients {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;
using nlohmann::ordered_json;

constexpr std::int64_t kProtocol = 1;

// A request waiting for its reply.
struct PendingReply {
  bool done = false;  // `reply` holds the reply
  bool lost = false;  // the connection dropped first
  json reply;
};

// A stream the client is subscribed to: its options and the callback of its events' data.
struct Subscription {
  api::StreamSubscription options;
  std::function<void(const json& data)> handler;
};

ordered_json wire(api::Request request) {
  return api::to_json(
      api::ParsedRequest{api::RequestId{std::int64_t{0}}, std::nullopt, std::move(request)});
}

json result_of(const json& reply) {
  if (reply.value("ok", false)) return reply.value("result", json::object());
  const json error = reply.value("error", json::object());
  throw ApiFailure(error.value("code", "internal"), error.value("field", ""),
                   error.value("message", "the server refused the request without a message"));
}

std::string endpoint(const ClientOptions& options) {
  return std::string(options.host).append(":").append(std::to_string(options.port));
}

}  // namespace

struct FleetClient::State {
  explicit State(ClientOptions client_options)
      : options(std::move(client_options)), backoff(options.backoff) {}

  // --- requests ---
  json exchange(ordered_json request, bool handshake = false);
  void pump_until(const PendingReply& slot, Clock::time_point deadline,
                  const std::shared_ptr<FleetConnection>& link);
  void handle_line(const std::string& line);
  bool on_reader_thread() const;

  // --- connection ---
  void connect_and_handshake();
  void renew_subscriptions_and_go_up(const SessionInfo& info);
  void connect_with_patience();
  void connection_dropped(const std::shared_ptr<FleetConnection>& link, const std::string& why);
  void run();
  void reconnect_after_backoff();
  std::string down_message() const;

  // --- subscriptions and callbacks ---
  void subscribe(api::StreamSubscription options, std::function<void(const json&)> handler);
  ordered_json subscribe_request(const std::vector<api::StreamSubscription>& streams) const;
  void dispatch_events();
  void dispatch(const json& line);
  void invoke(const std::function<void()>& callback);

  const ClientOptions options;
  WakeupSignal wakeup;
  ReconnectBackoff backoff;  // reader thread only (and the constructor before it starts)

  mutable std::mutex mutex;  // guards every member below
  std::condition_variable changed;
  std::shared_ptr<FleetConnection> connection;  // null while down
  bool up = false;                              // connected, hello and subscriptions done
  bool stopping = false;
  bool down_unreported = false;  // dropped, on_connection(false) not yet called
  std::string last_failure;      // why the newest connection attempt or connection failed
  std::int64_t next_id = 0;
  std::map<std::int64_t, std::shared_ptr<PendingReply>> pending;
  std::map<api::Stream, Subscription> subscriptions;
  std::uint64_t subscriptions_version = 0;  // counts changes of `subscriptions`
  std::function<void(bool)> connection_callback;
  std::function<void(const DroppedNotice&)> dropped_callback;
  std::deque<json> events;  // stream lines waiting for their callbacks
  int callback_depth = 0;   // > 0 while the reader thread runs a callback
  SessionInfo session;
  std::int64_t dropped_events = 0;
  int reconnections = 0;
  int callback_errors = 0;
  std::string last_callback_error;
  std::thread::id reader_id = std::this_thread::get_id();  // the constructor's, then the reader's

  std::thread reader;
};

// --- requests ---

bool FleetClient::State::on_reader_thread() const {
  std::lock_guard lock(mutex);
  return std::this_thread::get_id() == reader_id;
}

json FleetClient::State::exchange(ordered_json request, bool handshake) {
  const auto named = request.find("type");
  const std::string type =
      named != request.end() && named->is_string() ? named->get<std::string>() : "request";
  auto slot = std::make_shared<PendingReply>();
  std::shared_ptr<FleetConnection> link;
  std::int64_t id = 0;
  {
    std::lock_guard lock(mutex);
    if (stopping) throw ConnectionLost("the FleetClient is shutting down");
    if (!connection || (!up && !handshake)) throw ConnectionLost(down_message());
    id = ++next_id;
    link = connection;
  }
  request["id"] = id;
  std::string line = request.dump(-1, ' ', false, json::error_handler_t::replace);
  if (line.size() > api::kMaxLineBytes) {
    throw ApiFailure("too_large", "",
                     std::string("the ")
                         .append(type)
                         .append(" request is ")
                         .append(std::to_string(line.size()))
                         .append(" bytes, over the 1 MiB line limit: send fewer entries"));
  }
  line.push_back('\n');
  {
    std::lock_guard lock(mutex);
    pending[id] = slot;
  }
  const bool sent = link->send_line(line);
  const auto deadline = Clock::now() + options.reply_timeout;
  if (sent && on_reader_thread()) pump_until(*slot, deadline, link);
  std::unique_lock lock(mutex);
  if (sent) {
    changed.wait_until(lock, deadline, [&] { return slot->done || slot->lost || stopping; });
  }
  pending.erase(id);
  if (slot->done) {
    lock.unlock();
    return result_of(slot->reply);
  }
  if (stopping) throw ConnectionLost("the FleetClient is shutting down");
  if (!sent || slot->lost) {
    throw ConnectionLost(std::string("lost the connection to lf-server at ")
                             .append(endpoint(options))
                             .append(" before the reply to ")
                             .append(type)
                             .append(" (it may or may not have taken effect; ")
                             .append(options.reconnect ? "the client reconnects)" : "reconnect)"));
  }
  throw ConnectionLost(std::string("no reply to ")
                           .append(type)
                           .append(" from lf-server at ")
                           .append(endpoint(options))
                           .append(" within ")
                           .append(std::to_string(options.reply_timeout.count()))
                           .append(" ms (is the server overloaded, or a callback blocking?)"));
}

// On the reader thread (or the constructor's, before it starts) nobody else reads the socket:
// read lines here until the reply comes. Events are queued and run after the current callback.
void FleetClient::State::pump_until(const PendingReply& slot, Clock::time_point deadline,
                                    const std::shared_ptr<FleetConnection>& link) {
  for (;;) {
    {
      std::lock_guard lock(mutex);
      if (slot.done || slot.lost || stopping) return;
    }
    std::string line;
    switch (link->read_line(line, deadline)) {
      case FleetConnection::ReadStatus::line:
        handle_line(line);
        break;
      case FleetConnection::ReadStatus::closed:
        connection_dropped(link, "lf-server closed the connection");
        return;
      case FleetConnection::ReadStatus::timeout:
      case FleetConnection::ReadStatus::woken:
        return;
    }
  }
}

void FleetClient::State::handle_line(const std::string& line) {
  json message = json::parse(line, nullptr, false);
  if (!message.is_object()) return;
  const std::string type = message.value("type", "");
  std::lock_guard lock(mutex);
  if (type == "event" || type == "dropped") {
    events.push_back(std::move(message));
    return;
  }
  const auto id = message.find("id");
  if (id == message.end() || !id->is_number_integer()) return;
  const auto waiting = pending.find(id->get<std::int64_t>());
  if (waiting == pending.end()) return;  // a reply that came after its request timed out
  waiting->second->reply = std::move(message);
  waiting->second->done = true;
  changed.notify_all();
}

// --- connection ---

std::string FleetClient::State::down_message() const {
  std::string message = std::string("not connected to lf-server at ").append(endpoint(options));
  if (!last_failure.empty()) message.append(" (").append(last_failure).append(")");
  message.append(options.reconnect ? "; reconnecting, retry later" : "; create a new FleetClient");
  return message;
}

void FleetClient::State::connect_and_handshake() {
  auto link =
      std::make_shared<FleetConnection>(options.host, options.port, options.reply_timeout, wakeup);
  {
    std::lock_guard lock(mutex);
    connection = link;
    up = false;
  }
  try {
    api::HelloRequest hello{kProtocol, options.client_name};
    ordered_json request = wire(std::move(hello));
    if (!options.token.empty()) request["token"] = options.token;
    renew_subscriptions_and_go_up(parse_session_info(exchange(std::move(request), true)));
  } catch (...) {
    std::lock_guard lock(mutex);
    if (connection == link) connection.reset();
    throw;
  }
}

// Subscribes to every stream the client has. A subscription added meanwhile (its own subscribe
// failed: the client was not up yet) is caught by the version check and sent in the next round.
void FleetClient::State::renew_subscriptions_and_go_up(const SessionInfo& info) {
  for (;;) {
    std::vector<api::StreamSubscription> streams;
    std::uint64_t version = 0;
    {
      std::lock_guard lock(mutex);
      version = subscriptions_version;
      for (const auto& [stream, subscription] : subscriptions) {
        streams.push_back(subscription.options);
      }
    }
    if (!streams.empty()) exchange(subscribe_request(streams), true);
    std::lock_guard lock(mutex);
    if (version != subscriptions_version) continue;
    session = info;
    up = true;
    last_failure.clear();
    return;
  }
}

void FleetClient::State::connect_with_patience() {
  const auto deadline = Clock::now() + options.connect_patience;
  for (;;) {
    try {
      connect_and_handshake();
      backoff.reset();
      return;
    } catch (const ConnectionLost&) {
      const auto delay = backoff.next_delay();
      if (Clock::now() + delay > deadline) throw;
      std::this_thread::sleep_for(delay);
    }
  }
}

void FleetClient::State::connection_dropped(const std::shared_ptr<FleetConnection>& link,
                                            const std::string& why) {
  std::lock_guard lock(mutex);
  if (connection != link) return;
  connection.reset();
  if (up) down_unreported = true;
  up = false;
  last_failure = why;
  for (auto& [id, slot] : pending) slot->lost = true;
  changed.notify_all();
}

void FleetClient::State::reconnect_after_backoff() {
  {
    std::unique_lock lock(mutex);
    if (!options.reconnect) {
      changed.wait(lock, [&] { return stopping; });
      return;
    }
    const auto delay = backoff.next_delay();
    if (changed.wait_for(lock, delay, [&] { return stopping; })) return;
  }
  try {
    connect_and_handshake();
  } catch (const std::exception& error) {
    std::lock_guard lock(mutex);
    last_failure = error.what();
    return;
  }
  backoff.reset();
  std::function<void(bool)> callback;
  {
    std::lock_guard lock(mutex);
    ++reconnections;
    callback = connection_callback;
  }
  if (callback) invoke([&] { callback(true); });
}

void FleetClient::State::run() {
  {
    std::lock_guard lock(mutex);
    reader_id = std::this_thread::get_id();
  }
  for (;;) {
    std::shared_ptr<FleetConnection> link;
    std::function<void(bool)> down_callback;
    {
      std::lock_guard lock(mutex);
      if (stopping) return;
      link = connection;
      if (down_unreported) {
        down_unreported = false;
        down_callback = connection_callback;
      }
    }
    if (down_callback) invoke([&] { down_callback(false); });
    dispatch_events();
    if (!link) {
      reconnect_after_backoff();
      dispatch_events();
      continue;
    }
    std::string line;
    switch (link->read_line(line, Clock::time_point::max())) {
      case FleetConnection::ReadStatus::line:
        handle_line(line);
        break;
      case FleetConnection::ReadStatus::closed:
        connection_dropped(link, "lf-server closed the connection");
        break;
      case FleetConnection::ReadStatus::timeout:
      case FleetConnection::ReadStatus::woken:
        break;
    }
  }
}

// --- subscriptions and callbacks ---

ordered_json FleetClient::State::subscribe_request(
    const std::vector<api::StreamSubscription>& streams) const {
  return wire(api::SubscribeRequest{streams});
}

void FleetClient::State::subscribe(api::StreamSubscription stream_options,
                                   std::function<void(const json&)> handler) {
  const api::Stream stream = stream_options.stream;
  std::optional<Subscription> previous;
  {
    std::lock_guard lock(mutex);
    if (const auto found = subscriptions.find(stream); found != subscriptions.end()) {
      previous = found->second;
    }
    subscriptions[stream] = Subscription{stream_options, std::move(handler)};
    ++subscriptions_version;
  }
  try {
    exchange(subscribe_request({stream_options}));
  } catch (const ApiFailure&) {
    // Requests are all or nothing: the server kept the previous subscription, if any.
    std::lock_guard lock(mutex);
    if (previous) {
      subscriptions[stream] = std::move(*previous);
    } else {
      subscriptions.erase(stream);
    }
    ++subscriptions_version;
    throw;
  }
}

void FleetClient::State::invoke(const std::function<void()>& callback) {
  {
    std::lock_guard lock(mutex);
    ++callback_depth;
  }
  std::string error;
  try {
    callback();
  } catch (const std::exception& caught) {
    error = caught.what();
  } catch (...) {
    error = "a callback threw a non-standard exception";
  }
  std::lock_guard lock(mutex);
  --callback_depth;
  if (!error.empty()) {
    ++callback_errors;
    last_callback_error = std::move(error);
  }
}

void FleetClient::State::dispatch_events() {
  for (;;) {
    json line;
    {
      std::lock_guard lock(mutex);
      if (callback_depth > 0 || events.empty()) return;
      line = std::move(events.front());
      events.pop_front();
    }
    dispatch(line);
  }
}

void FleetClient::State::dispatch(const json& line) {
  const auto stream = api::parse_stream(line.value("stream", ""));
  if (!stream) return;
  if (line.value("type", "") == "dropped") {
    const DroppedNotice notice{*stream, line.value("seq", std::int64_t{0}),
                               line.value("count", std::int64_t{0})};
    std::function<void(const DroppedNotice&)> callback;
    {
      std::lock_guard lock(mutex);
      dropped_events += notice.count;
      callback = dropped_callback;
    }
    if (callback) invoke([&] { callback(notice); });
    return;
  }
  std::function<void(const json&)> handler;
  {
    std::lock_guard lock(mutex);
    if (const auto found = subscriptions.find(*stream); found != subscriptions.end()) {
      handler = found->second.handler;
    }
  }
  const auto data = line.find("data");
  if (handler && data != line.end()) invoke([&] { handler(*data); });
}

// --- FleetClient ---

FleetClient::FleetClient(ClientOptions options)
    : state_(std::make_unique<State>(std::move(options))) {
  state_->connect_with_patience();
  std::thread reader([state = state_.get()] { state->run(); });
  std::lock_guard lock(state_->mutex);
  state_->reader_id = reader.get_id();
  state_->reader = std::move(reader);
}

FleetClient::~FleetClient() {
  {
    std::lock_guard lock(state_->mutex);
    state_->stopping = true;
    state_->changed.notify_all();
  }
  state_->wakeup.notify();
  if (state_->reader.joinable()) state_->reader.join();
}

bool FleetClient::connected() const {
  std::lock_guard lock(state_->mutex);
  return state_->up;
}

SessionInfo FleetClient::session() const {
  std::lock_guard lock(state_->mutex);
  return state_->session;
}

const ClientOptions& FleetClient::options() const {
  return state_->options;
}

std::vector<GoalAck> FleetClient::set_goals(const std::vector<GoalRequest>& goals) {
  api::SetGoalsRequest request;
  for (const GoalRequest& goal : goals) request.goals.push_back({goal.robot, goal.position});
  return parse_goal_acks(state_->exchange(wire(std::move(request))));
}

std::vector<CancelledGoal> FleetClient::cancel_goals_for(const std::vector<std::string>& robots) {
  return parse_cancelled_goals(state_->exchange(wire(api::CancelGoalsRequest{robots, {}})));
}

std::vector<CancelledGoal> FleetClient::cancel_goal_ids(const std::vector<std::int64_t>& goal_ids) {
  return parse_cancelled_goals(state_->exchange(wire(api::CancelGoalsRequest{{}, goal_ids})));
}

std::vector<ObstacleAck> FleetClient::report_obstacles(
    const std::vector<ObstacleReport>& obstacles) {
  return parse_obstacle_acks(state_->exchange(wire(api::ReportObstaclesRequest{obstacles})));
}

RemovedObstacles FleetClient::remove_obstacles(const std::vector<std::string>& ids) {
  return parse_removed_obstacles(state_->exchange(wire(api::RemoveObstaclesRequest{ids})));
}

FleetSnapshot FleetClient::get_state(const std::vector<std::string>& robots) {
  return parse_fleet_snapshot(state_->exchange(wire(api::GetStateRequest{robots})));
}

json FleetClient::get_plan(const std::vector<std::string>& robots) {
  return state_->exchange(wire(api::GetPlanRequest{robots}));
}

json FleetClient::get_history(const HistoryQuery& query) {
  ordered_json request{{"type", "get_history"}, {"id", 0}, {"kind", api::to_string(query.kind)}};
  if (!query.robots.empty()) request["robots"] = query.robots;
  if (query.from_ms) request["from_ms"] = *query.from_ms;
  if (query.to_ms) request["to_ms"] = *query.to_ms;
  if (query.limit) request["limit"] = *query.limit;
  if (query.cursor) request["cursor"] = *query.cursor;
  return state_->exchange(std::move(request));
}

json FleetClient::request(json request) {
  if (!request.is_object()) throw std::invalid_argument("request: expected a JSON object");
  return state_->exchange(ordered_json(request));
}

void FleetClient::on_goal_event(std::function<void(const GoalEvent&)> callback,
                                std::vector<std::string> robots) {
  state_->subscribe(
      {api::Stream::goal_events, std::move(robots), std::nullopt},
      [callback = std::move(callback)](const json& data) { callback(parse_goal_event(data)); });
}

void FleetClient::on_robot_state(std::function<void(const RobotState&)> callback, double rate_hz,
                                 std::vector<std::string> robots) {
  state_->subscribe(
      {api::Stream::robot_states, std::move(robots), rate_hz},
      [callback = std::move(callback)](const json& data) { callback(parse_robot_state(data)); });
}

void FleetClient::on_plan(std::function<void(const json&)> callback,
                          std::vector<std::string> robots) {
  state_->subscribe({api::Stream::plans, std::move(robots), std::nullopt}, std::move(callback));
}

void FleetClient::on_obstacle_change(std::function<void(const ObstacleChange&)> callback) {
  state_->subscribe({api::Stream::obstacle_changes, {}, std::nullopt},
                    [callback = std::move(callback)](const json& data) {
                      callback(parse_obstacle_change(data));
                    });
}

void FleetClient::on_server_event(std::function<void(const ServerEvent&)> callback) {
  state_->subscribe(
      {api::Stream::server_events, {}, std::nullopt},
      [callback = std::move(callback)](const json& data) { callback(parse_server_event(data)); });
}

void FleetClient::unsubscribe(api::Stream stream) {
  {
    std::lock_guard lock(state_->mutex);
    if (state_->subscriptions.erase(stream) == 0) return;
    ++state_->subscriptions_version;
  }
  try {
    state_->exchange(wire(api::UnsubscribeRequest{{stream}}));
  } catch (const ConnectionLost&) {
    // Forgotten here, so it is not renewed after the reconnect: nothing left to undo.
  }
}

void FleetClient::on_connection(std::function<void(bool up)> callback) {
  std::lock_guard lock(state_->mutex);
  state_->connection_callback = std::move(callback);
}

void FleetClient::on_dropped(std::function<void(const DroppedNotice&)> callback) {
  std::lock_guard lock(state_->mutex);
  state_->dropped_callback = std::move(callback);
}

std::int64_t FleetClient::dropped_events() const {
  std::lock_guard lock(state_->mutex);
  return state_->dropped_events;
}

int FleetClient::reconnections() const {
  std::lock_guard lock(state_->mutex);
  return state_->reconnections;
}

int FleetClient::callback_errors() const {
  std::lock_guard lock(state_->mutex);
  return state_->callback_errors;
}

std::string FleetClient::last_callback_error() const {
  std::lock_guard lock(state_->mutex);
  return state_->last_callback_error;
}

}  // namespace lf::clients
