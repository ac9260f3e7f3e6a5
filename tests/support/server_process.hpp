// The real lf-server binary for end-to-end tests of its TCP API: started on a free loopback port
// (--listen 127.0.0.1:0), which is read from its start-up line, and stopped with the test.
#pragma once

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/child_process.hpp"

namespace lf::test {

class ServerProcess {
 public:
  // Writes `fleet_json` to dir/fleet.json and starts lf-server with its history in dir/m.db,
  // then `extra` flags; waits (at most 10 s) for the line naming the port.
  ServerProcess(const std::filesystem::path& dir, const std::string& fleet_json, int domain,
                const std::vector<std::string>& extra = {}) {
    std::ofstream(dir / "fleet.json") << fleet_json;
    std::vector<std::string> arguments{
        LF_SERVER_BINARY,      "--fleet", (dir / "fleet.json").string(), "--listen",
        "127.0.0.1:0",         "--db",    (dir / "m.db").string(),       "--domain",
        std::to_string(domain)};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    process_ = std::make_unique<ChildProcess>(arguments, dir / "server.log");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (process_->started() && !port_ && std::chrono::steady_clock::now() < deadline) {
      port_ = listening_port(process_->log());
      if (!port_) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  // The port it listens on; empty when it did not start (see log()).
  std::optional<unsigned short> port() const { return port_; }
  std::string log() const { return process_->log(); }
  ChildProcess& process() { return *process_; }

 private:
  // From "lf-server: FLEET, listening on 127.0.0.1:PORT, DDS domain ...".
  static std::optional<unsigned short> listening_port(const std::string& log) {
    const std::string marker = "listening on 127.0.0.1:";
    const auto at = log.find(marker);
    if (at == std::string::npos) return std::nullopt;
    const auto comma = log.find(',', at);
    if (comma == std::string::npos) return std::nullopt;
    return static_cast<unsigned short>(
        std::stoi(log.substr(at + marker.size(), comma - at - marker.size())));
  }

  std::unique_ptr<ChildProcess> process_;
  std::optional<unsigned short> port_;
};

}  // namespace lf::test
