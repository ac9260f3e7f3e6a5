// The client library of a task allocator: typed calls, stream callbacks and reconnection over
// lf-server's TCP API. Implements the client side of docs/api.md (hello, requests, streams).
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "clients/fleet_errors.hpp"
#include "clients/fleet_types.hpp"
#include "clients/reconnect_backoff.hpp"
#include "fleet_api/api_streams.hpp"

namespace lf::clients {

struct ClientOptions {
  std::string host = "127.0.0.1";  // IPv4 address or host name
  unsigned short port = 7700;
  std::string token;                              // sent in hello; empty: none
  std::string client_name = "lf-fleet-client";    // hello's "client", for the server's logs
  std::chrono::milliseconds reply_timeout{5000};  // a request without a reply by then fails
  // The constructor keeps trying to connect this long (0: one attempt).
  std::chrono::milliseconds connect_patience{0};
  bool reconnect = true;  // after a lost connection, reconnect with `backoff`; else stay down
  BackoffOptions backoff;
};

// A connection to lf-server that a task allocator uses.
//
// Threading: the client owns one reader thread. It reads every line from the server, hands
// replies to the waiting request and runs all callbacks, one at a time, in the order the lines
// arrived. Request methods may be called from any thread, including from inside a callback (the
// reader thread then reads the reply itself; events arriving meanwhile are delivered after the
// callback returns). A slow callback delays the replies of requests made from other threads.
// Exceptions thrown by a callback are caught and counted (callback_errors()). Do not destroy the
// client from one of its own callbacks (the destructor joins the reader thread).
//
// Errors: every request method throws ApiFailure when the server refuses it (code, field,
// message as sent) and ConnectionLost when there is no connection, it drops, or no reply comes
// within reply_timeout. During an outage requests fail at once; they are not queued.
//
// Reconnection (options.reconnect): when the connection drops, the reader thread reconnects with
// ReconnectBackoff delays, sends hello again and renews every subscription; on_connection(false)
// is called when it drops and on_connection(true) when it is back. Stream seq numbers restart
// after a reconnect, and events sent while down are lost (read them with get_history).
// The destructor stops the reader thread promptly, even mid-backoff or mid-connect.
class FleetClient {
 public:
  // Connects and says hello (with options.token). Throws ConnectionLost if the server cannot be
  // reached within connect_patience, ApiFailure if it refuses the hello (e.g. a bad token).
  explicit FleetClient(ClientOptions options);
  ~FleetClient();
  FleetClient(const FleetClient&) = delete;
  FleetClient& operator=(const FleetClient&) = delete;

  // --- session ---
  bool connected() const;
  // hello's result on the newest connection: the role and the fleet summary.
  SessionInfo session() const;
  const ClientOptions& options() const;

  // --- goals (role allocator) ---
  std::vector<GoalAck> set_goals(const std::vector<GoalRequest>& goals);
  std::vector<CancelledGoal> cancel_goals_for(const std::vector<std::string>& robots);
  std::vector<CancelledGoal> cancel_goal_ids(const std::vector<std::int64_t>& goal_ids);

  // --- obstacles (role allocator) ---
  std::vector<ObstacleAck> report_obstacles(const std::vector<ObstacleReport>& obstacles);
  RemovedObstacles remove_obstacles(const std::vector<std::string>& ids);

  // --- queries (role viewer); empty `robots`: every robot ---
  FleetSnapshot get_state(const std::vector<std::string>& robots = {});
  nlohmann::json get_plan(const std::vector<std::string>& robots = {});
  nlohmann::json get_history(const HistoryQuery& query);

  // Any request, as a JSON object: its "id" is replaced by the client's own. Returns the reply's
  // "result"; throws as the typed calls do (std::invalid_argument if it is not an object).
  nlohmann::json request(nlohmann::json request);

  // --- streams: each call subscribes (or re-subscribes with new options) and sets the stream's
  // callback, replacing any previous one. The subscription is renewed after every reconnect.
  // Throws ApiFailure if the server refuses it (the previous one stays) and ConnectionLost if the
  // client is down (it is kept and sent when the connection is back). ---
  void on_goal_event(std::function<void(const GoalEvent&)> callback,
                     std::vector<std::string> robots = {});
  void on_robot_state(std::function<void(const RobotState&)> callback, double rate_hz = 10.0,
                      std::vector<std::string> robots = {});
  // The plan as in get_plan's result.
  void on_plan(std::function<void(const nlohmann::json&)> callback,
               std::vector<std::string> robots = {});
  void on_obstacle_change(std::function<void(const ObstacleChange&)> callback);
  void on_server_event(std::function<void(const ServerEvent&)> callback);
  // Stops a stream and forgets its callback.
  void unsubscribe(api::Stream stream);

  // Not streams: called on connection changes (false: dropped, true: back after a reconnect,
  // hello and subscriptions renewed), and for each "dropped" line of any stream.
  void on_connection(std::function<void(bool up)> callback);
  void on_dropped(std::function<void(const DroppedNotice&)> callback);

  // Events discarded by the server, summed over "dropped" lines; reconnections so far; callback
  // exceptions caught (and the newest one's what()).
  std::int64_t dropped_events() const;
  int reconnections() const;
  int callback_errors() const;
  std::string last_callback_error() const;

 private:
  struct State;  // the connection, pending replies, subscriptions, the reader thread
  std::unique_ptr<State> state_;
};

}  // namespace lf::clients
