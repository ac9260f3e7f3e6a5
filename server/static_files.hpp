// The web view's files as lf-server serves them over HTTP (`--http`): a request target mapped to
// a file under the web root, refusing anything that could reach outside it, with its content
// type. Independent of the HTTP library, so that the mapping is tested on its own.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace lf::server {

struct StaticResponse {
  unsigned status = 404;     // 200, 400, 404 or 405
  std::string content_type;  // with the charset for text
  std::string body;          // the file, or one line saying why not
};

// GET or HEAD of `target` ("/" is index.html; a query string is ignored). Targets are plain
// paths of letters, digits, '.', '-', '_' and '/', with no ".." and no hidden files; anything
// else is 400, a missing file 404, another method 405.
StaticResponse static_file(const std::filesystem::path& root, std::string_view method,
                           std::string_view target);

// The content type a file's extension gives, "application/octet-stream" for unknown ones.
std::string content_type_of(const std::filesystem::path& file);

}  // namespace lf::server
