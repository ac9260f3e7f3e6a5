// Fuzz target: the OctoMap loader (world/octomap_file), both formats. Promises checked: no crash,
// hang or unbounded recursion; a bad file gives one MapFileError line; a map read holds the
// node count its header says (checked by the loader) and answers queries.
#include <octomap/OcTree.h>

#include <cstdint>
#include <string>

#include "tests/fuzz/fuzz_check.hpp"
#include "world/octomap_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto format = data[0] & 1u ? lf::world::MapFormat::binary : lf::world::MapFormat::full;
  std::string contents(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const auto tree = lf::world::parse_octomap(std::move(contents), format, "fuzz.bt");
    std::size_t occupied = 0;
    for (auto leaf = tree->begin_leafs(); leaf != tree->end_leafs(); ++leaf) {
      occupied += tree->isNodeOccupied(*leaf);
    }
    lf::fuzz::require(occupied <= tree->size(), "a map's occupied leaves are among its nodes");
  } catch (const lf::world::MapFileError& error) {
    lf::fuzz::require_one_line(error.what(), "the map loader's error is one line");
  }
  return 0;
}
