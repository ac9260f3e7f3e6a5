// Loading an OctoMap OcTree from a .bt (binary) or .ot (full) file, with one-line errors.
// Used by the instance reader for its "octomap" field; usable alone by tools and benchmarks.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

namespace octomap {
class OcTree;
}

namespace lf::planner {

// Throws FormatError naming `shown_name` (the path as the user wrote it), e.g.
// "cannot read 'maps/x.bt' (no such file)" or "'maps/y.ot' holds a ColorOcTree, not an OcTree".
std::shared_ptr<const octomap::OcTree> read_octomap_file(const std::filesystem::path& file,
                                                         const std::string& shown_name);

}  // namespace lf::planner
