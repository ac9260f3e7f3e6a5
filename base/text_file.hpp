// Reading and writing whole text files with one-line errors that name the file, for every reader
// of LF's files (instances, fleets, pedestrians, maps) and every tool that writes a report.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lf::base {

// A file that cannot be read: "cannot read 'maps/x.bt' (no such file)".
class FileReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The whole file; FileReadError "cannot read 'shown_name' (reason)" on failure, where
// `shown_name` is the path as the user wrote it.
std::string read_text_file(const std::filesystem::path& file, const std::string& shown_name);

// Writes text to a file, replacing it; std::runtime_error "cannot write 'file'" on failure.
void write_text_file(const std::filesystem::path& file, std::string_view text);

}  // namespace lf::base
