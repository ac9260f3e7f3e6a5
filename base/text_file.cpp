#include "base/text_file.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

namespace lf::base {
namespace {

std::string unreadable_reason(const std::filesystem::path& file) {
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  if (!std::filesystem::exists(status)) return "no such file";
  if (std::filesystem::is_directory(status)) return "it is a directory";
  return "cannot open it";
}

}  // namespace

std::string read_text_file(const std::filesystem::path& file, const std::string& shown_name) {
  std::error_code error;
  std::ifstream stream;
  if (std::filesystem::is_regular_file(file, error)) stream.open(file, std::ios::binary);
  if (!stream.is_open()) {
    throw FileReadError("cannot read '" + shown_name + "' (" + unreadable_reason(file) + ")");
  }
  std::ostringstream contents;
  contents << stream.rdbuf();
  if (stream.bad()) throw FileReadError("cannot read '" + shown_name + "' (read error)");
  return contents.str();
}

void write_text_file(const std::filesystem::path& file, std::string_view text) {
  std::ofstream stream(file, std::ios::binary | std::ios::trunc);
  if (stream.is_open()) stream.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!stream.is_open() || !stream.flush()) {
    throw std::runtime_error("cannot write '" + file.string() + "'");
  }
}

}  // namespace lf::base
