#include "server/server_flags.hpp"

#include <charconv>
#include <system_error>

namespace lf::server {

std::optional<std::pair<std::string, unsigned short>> split_address_port(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos) return std::nullopt;
  unsigned short port = 0;
  const char* begin = text.data() + colon + 1;
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(begin, end, port);
  if (error != std::errc() || at != end) return std::nullopt;
  return std::make_pair(text.substr(0, colon), port);
}

bool is_loopback(const std::string& address) {
  return address.rfind("127.", 0) == 0 || address == "::1" || address == "localhost";
}

std::filesystem::path default_web_root() {
  std::error_code error;
  const auto installed =
      std::filesystem::canonical("/proc/self/exe", error).parent_path() / "../share/lf/web";
  if (!error && std::filesystem::exists(installed / "index.html", error)) return installed;
  return LF_SOURCE_WEB_ROOT;
}

}  // namespace lf::server
