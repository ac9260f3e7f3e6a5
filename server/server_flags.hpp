// What lf-server and lf-history-server read from their command lines alike: ADDRESS:PORT
// values, whether an address is loopback only, and where the web view's files are.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>

namespace lf::server {

// "127.0.0.1:7700" as its address and port; nothing when it is not ADDRESS:PORT.
std::optional<std::pair<std::string, unsigned short>> split_address_port(const std::string& text);

// 127.0.0.0/8, ::1 and localhost: only this host reaches what listens there.
bool is_loopback(const std::string& address);

// The web view's files: those installed beside the running program (../share/lf/web), else the
// source tree's (a build that was never installed).
std::filesystem::path default_web_root();

}  // namespace lf::server
