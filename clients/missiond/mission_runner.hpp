// lf-missiond's loop: connects to lf-server (FleetClient), waits for the robots, feeds goal events
// and positions to the mission, sends its goals, survives server restarts, and reports.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "base/stop_signals.hpp"
#include "clients/fleet_client.hpp"
#include "clients/missiond/event_inbox.hpp"
#include "clients/missiond/mission.hpp"
#include "clients/missiond/missiond_options.hpp"
#include "clients/missiond/missiond_report.hpp"

namespace lf::missions {

class MissionRunner {
 public:
  MissionRunner(const MissiondOptions& options, Mission& mission, base::StopSignals& stop);
  ~MissionRunner();

  // Runs until a signal, --duration-s or --goals; prints the summary and writes --summary-out.
  // Returns the exit code: 0 done, 3 when the server stayed unreachable longer than the patience
  // or refused the mission outright (bad token, unknown robots).
  int run();

 private:
  // Why the loop should end now, or nullopt to go on.
  std::optional<std::string> finished(Seconds now) const;
  // Connects, retrying within the patience. False when a signal came first (exit_code stays 0),
  // or the patience ran out or the server refused hello (exit_code 3).
  bool connect(int& exit_code);
  void subscribe();
  // Hands the reader thread's events to the mission, as of `t` (the tick's time).
  void drain_inbox(Seconds t);
  // False when the connection is down for good (past the patience): exit 3.
  bool keep_connection(Seconds now);
  void resync(Seconds now);
  void wait_for_robots(Seconds now);
  // Sends the mission's orders; false on a refusal that no retry can fix (exit 3).
  bool send_orders(Seconds now);
  void report(Seconds now);
  int finish(const std::string& ended_by, Seconds now);

  Seconds now() const;
  void note_down(Seconds now);

  const MissiondOptions& options_;
  Mission& mission_;
  base::StopSignals& stop_;
  std::chrono::steady_clock::time_point started_;
  EventInbox inbox_;
  std::unique_ptr<clients::FleetClient> client_;
  std::optional<Seconds> down_since_;
  bool resync_due_ = true;
  Seconds last_resync_s_ = 0;
  Seconds next_report_s_ = 0;
  Seconds next_poll_s_ = 0;
};

}  // namespace lf::missions
