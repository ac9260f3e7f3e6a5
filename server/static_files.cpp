#include "server/static_files.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

namespace lf::server {
namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t kMaxFileBytes = 8u << 20;

StaticResponse refusal(unsigned status, const std::string& why) {
  return {status, "text/plain; charset=utf-8", why + "\n"};
}

bool plain_path_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '-' || c == '_' || c == '/';
}

// The relative path a target names, or "" when it is not one this server serves.
std::string relative_path(std::string_view target) {
  target = target.substr(0, target.find_first_of("?#"));
  if (target.empty() || target.front() != '/') return "";
  if (!std::all_of(target.begin(), target.end(), plain_path_char)) return "";
  std::string path(target.substr(1));
  if (path.empty()) return "index.html";
  std::istringstream segments(path);
  for (std::string segment; std::getline(segments, segment, '/');)
    if (segment.empty() || segment.front() == '.') return "";  // "..", ".hidden", "a//b"
  if (path.back() == '/') return "";
  return path;
}

}  // namespace

std::string content_type_of(const fs::path& file) {
  static const std::map<std::string, std::string, std::less<>> kTypes{
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".ico", "image/x-icon"},
      {".txt", "text/plain; charset=utf-8"}};
  const auto found = kTypes.find(file.extension().string());
  return found == kTypes.end() ? "application/octet-stream" : found->second;
}

StaticResponse static_file(const fs::path& root, std::string_view method, std::string_view target) {
  if (method != "GET" && method != "HEAD") return refusal(405, "only GET and HEAD");
  const std::string relative = relative_path(target);
  if (relative.empty()) return refusal(400, "not a file of the web view");
  std::error_code error;
  const fs::path base = fs::canonical(root, error);
  if (error) return refusal(404, "no web root");
  const fs::path file = fs::weakly_canonical(base / relative, error);
  const auto [end, _] = std::mismatch(base.begin(), base.end(), file.begin(), file.end());
  if (error || end != base.end() || !fs::is_regular_file(file, error))
    return refusal(404, "no such file");
  const std::uintmax_t size = fs::file_size(file, error);
  if (error || size > kMaxFileBytes) return refusal(404, "no such file");
  std::ifstream stream(file, std::ios::binary);
  std::ostringstream contents;
  contents << stream.rdbuf();
  if (!stream) return refusal(404, "no such file");
  return {200, content_type_of(file), method == "HEAD" ? std::string() : contents.str()};
}

}  // namespace lf::server
