// How many LF processes fit on one host and domain (see the header).
#include "bench/hosts_participants.hpp"

#include <cctype>
#include <chrono>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "tests/support/child_process.hpp"
#include "tests/support/netns_lan.hpp"

namespace lf::bench {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr const char* kReady = "participant ready";

// Waits until the holder says it is ready (true) or has exited (false).
bool became_ready(test::ChildProcess& holder) {
  const auto by = Clock::now() + 10s;
  while (Clock::now() < by) {
    if (holder.log().find(kReady) != std::string::npos) return true;
    if (holder.wait_exit(0s)) return false;
    std::this_thread::sleep_for(20ms);
  }
  return false;
}

// The first line of a log, without Cyclone's "<time> [<domain>] <thread>: " prefix.
std::string first_line(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  const auto bracket = line.find("] ");
  if (!line.empty() && std::isdigit(static_cast<unsigned char>(line.front())) &&
      bracket != std::string::npos) {
    const auto colon = line.find(": ", bracket);
    line = line.substr(colon == std::string::npos ? bracket + 2 : colon + 2);
  }
  return line;
}

}  // namespace

ParticipantLimit measure_participant_limit(int max_participant_index, int attempts,
                                           const std::filesystem::path& holder,
                                           const std::filesystem::path& out_dir, int domain) {
  test::NetnsLan lan;
  if (const auto why = lan.unavailable()) throw std::runtime_error(*why);
  const std::string address = lan.add_host("crowd");
  if (address.empty()) throw std::runtime_error(lan.error());
  std::filesystem::create_directories(out_dir);
  const auto network = out_dir / "network.json";
  std::ofstream(network) << nlohmann::json{
      {"interfaces", {"lf0"}},
      {"peers", {address}},
      {"multicast", false},
      {"max_participant_index",
       max_participant_index}}.dump(2);
  ParticipantLimit limit;
  limit.max_participant_index = max_participant_index;
  std::vector<std::unique_ptr<test::ChildProcess>> holders;
  for (int i = 1; i <= attempts; ++i) {
    holders.push_back(std::make_unique<test::ChildProcess>(
        lan.on("crowd", {holder.string(), "--hold-participant-s", "60", "--domain",
                         std::to_string(domain), "--dds-network", network.string()}),
        out_dir / ("holder" + std::to_string(i) + ".log")));
    ++limit.attempted;
    if (became_ready(*holders.back())) {
      ++limit.created;
    } else if (limit.refusal.empty()) {
      limit.refusal = first_line(holders.back()->log());
    }
  }
  return limit;
}

nlohmann::json to_json(const ParticipantLimit& limit) {
  return {{"max_participant_index", limit.max_participant_index},
          {"attempted", limit.attempted},
          {"created", limit.created},
          {"refusal", limit.refusal}};
}

ParticipantLimit participant_limit_from_json(const nlohmann::json& json) {
  return {json.at("max_participant_index").get<int>(), json.at("attempted").get<int>(),
          json.at("created").get<int>(), json.at("refusal").get<std::string>()};
}

}  // namespace lf::bench
