// Loading an OctoMap OcTree from a .bt (binary) or .ot (full) file, with one-line errors.
// Used by the instance reader for its "octomap" field; usable alone by tools and benchmarks.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace octomap {
class OcTree;
}

namespace lf::world {

// A map file that cannot be read or is no OcTree; what() is one line naming the file.
class MapFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws MapFileError naming `shown_name` (the path as the user wrote it), e.g.
// "cannot read 'maps/x.bt' (no such file)" or "'maps/y.ot' holds a ColorOcTree, not an OcTree".
std::shared_ptr<const octomap::OcTree> read_octomap_file(const std::filesystem::path& file,
                                                         const std::string& shown_name);

// Which of OctoMap's two file formats a map's bytes are in.
enum class MapFormat { binary, full };  // .bt, .ot

// The same from a file's contents already in memory (what read_octomap_file does after reading).
std::shared_ptr<const octomap::OcTree> parse_octomap(std::string contents, MapFormat format,
                                                     const std::string& shown_name);

}  // namespace lf::world
