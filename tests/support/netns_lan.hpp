// Hosts on one LAN for tests of a fleet spread over machines, built from Linux network namespaces:
// each host is a namespace with one interface "lf0" (a veth pair), whose other end is a port of a
// bridge in a namespace of its own (the switch), so the machine's own network is never touched.
// Needs root (CAP_NET_ADMIN) and `ip`; `LanOrSkip` says why when they are not there. The
// destructor kills what runs in the hosts and deletes the namespaces. The tests across hosts and
// the benchmark across hosts (bench/hosts_bench.cpp) share it.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace lf::test {

// What an interface has sent and received since it was made (the kernel's counters).
struct LinkCounters {
  long long tx_bytes = 0, rx_bytes = 0, tx_packets = 0, rx_packets = 0;
};

// Runs a shell command; its exit status and its output (stdout and stderr).
struct ShellResult {
  int status = -1;
  std::string output;
};

inline ShellResult run_shell(const std::string& command) {
  ShellResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 512> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) result.output += buffer.data();
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

class NetnsLan {
 public:
  // Namespace names start with "lf<pid>-" so that parallel tests (and leftovers of a killed run)
  // never collide.
  NetnsLan() : prefix_("lf" + std::to_string(getpid()) + "-") {}
  NetnsLan(const NetnsLan&) = delete;
  NetnsLan& operator=(const NetnsLan&) = delete;
  ~NetnsLan() {
    for (const std::string& host : hosts_) {
      run_shell("ip netns pids " + ns(host) + " | xargs -r kill -9");
      run_shell("ip netns del " + ns(host));
    }
    for (const auto& [name, subnet] : switches_) run_shell("ip netns del " + ns("sw-" + name));
  }

  // Why namespaces cannot be made here, or nothing when they can (the fleet LAN's switch is made
  // then: 10.77.0.0/24).
  std::optional<std::string> unavailable() {
    if (geteuid() != 0) {
      return "network namespaces need root (CAP_NET_ADMIN); running as uid " +
             std::to_string(geteuid());
    }
    if (ip_binary().empty()) return "the 'ip' tool (iproute2) is missing";
    if (!add_switch("lan", "10.77.0")) return error_;
    return std::nullopt;
  }

  // A new host with interface lf0 on the fleet LAN, 10.77.0.<n> for the n-th host; its address,
  // or "" with error() set when a step failed.
  std::string add_host(const std::string& host) {
    const ShellResult made = run_shell("ip netns add " + ns(host));
    if (made.status != 0) {
      error_ = "'ip netns add " + ns(host) + "' failed: " + made.output;
      return "";
    }
    hosts_.push_back(host);
    if (!shell("ip -n " + ns(host) + " link set lo up")) return "";
    return attach(host, "lan", "lf0");
  }

  const std::string& error() const { return error_; }
  // The host's address on the fleet LAN.
  std::string address(const std::string& host) const {
    return switches_.at("lan") + "." + std::to_string(number(host));
  }
  std::string address(const std::string& host, const std::string& network) const {
    return switches_.at(network) + "." + std::to_string(number(host));
  }

  // Cuts the path between two hosts both ways (blackhole routes on each), or restores it: a link
  // between them down while each still reaches every other host.
  bool set_path(const std::string& a, const std::string& b, bool up) const {
    const auto route = [&](const std::string& from, const std::string& to) {
      return run_shell("ip -n " + ns(from) + " route " + (up ? "del" : "add") + " blackhole " +
                       address(to) + "/32")
                 .status == 0;
    };
    return route(a, b) && route(b, a);
  }

  // The arguments that run `program` on `host`: "ip netns exec NS program ...".
  std::vector<std::string> on(const std::string& host, std::vector<std::string> program) const {
    std::vector<std::string> arguments{ip_binary(), "netns", "exec", ns(host)};
    arguments.insert(arguments.end(), program.begin(), program.end());
    return arguments;
  }

  // The host's namespace, as `ip netns` names it (for setns(2) through /run/netns/NAME).
  std::string namespace_of(const std::string& host) const { return ns(host); }

  // The interface's counters, or nothing when `ip -s -j link show` cannot tell them.
  std::optional<LinkCounters> counters(const std::string& host,
                                       const std::string& interface) const {
    const ShellResult shown = run_shell("ip -n " + ns(host) + " -s -j link show " + interface);
    if (shown.status != 0) return std::nullopt;
    const nlohmann::json links = nlohmann::json::parse(shown.output, nullptr, false);
    if (!links.is_array() || links.empty() || !links[0].contains("stats64")) return std::nullopt;
    const nlohmann::json& stats = links[0]["stats64"];
    return LinkCounters{stats["tx"].value("bytes", 0LL), stats["rx"].value("bytes", 0LL),
                        stats["tx"].value("packets", 0LL), stats["rx"].value("packets", 0LL)};
  }

  // Takes a host's interface down (or up again): its cable pulled out of the switch.
  bool set_link(const std::string& host, const std::string& interface, bool up) const {
    return run_shell("ip -n " + ns(host) + " link set " + interface + (up ? " up" : " down"))
               .status == 0;
  }

 private:
  std::string ns(const std::string& name) const { return prefix_ + name; }
  int number(const std::string& host) const {
    for (std::size_t i = 0; i < hosts_.size(); ++i)
      if (hosts_[i] == host) return static_cast<int>(i) + 1;
    return 0;
  }
  static std::string ip_binary() {
    const std::string path = run_shell("command -v ip").output;
    return path.substr(0, path.find('\n'));
  }
  bool shell(const std::string& step) {
    const ShellResult result = run_shell(step);
    if (result.status != 0) error_ = "'" + step + "' failed: " + result.output;
    return result.status == 0;
  }
  bool add_switch(const std::string& name, const std::string& subnet) {
    const std::string sw = ns("sw-" + name);
    if (!shell("ip netns add " + sw)) return false;
    switches_[name] = subnet;
    return shell("ip -n " + sw + " link add br0 type bridge") &&
           shell("ip -n " + sw + " link set br0 up");
  }
  std::string attach(const std::string& host, const std::string& network,
                     const std::string& interface) {
    const std::string sw = ns("sw-" + network);
    const std::string port = "p" + std::to_string(number(host));
    const std::string address = this->address(host, network);
    const bool done =
        shell("ip -n " + sw + " link add " + port + " type veth peer name " + interface +
              " netns " + ns(host)) &&
        shell("ip -n " + sw + " link set " + port + " master br0") &&
        shell("ip -n " + sw + " link set " + port + " up") &&
        shell("ip -n " + ns(host) + " addr add " + address + "/24 dev " + interface) &&
        shell("ip -n " + ns(host) + " link set " + interface + " up");
    return done ? address : "";
  }

  std::string prefix_;
  std::vector<std::string> hosts_;
  std::map<std::string, std::string> switches_;  // name: subnet ("10.77.0")
  std::string error_;
};

}  // namespace lf::test
