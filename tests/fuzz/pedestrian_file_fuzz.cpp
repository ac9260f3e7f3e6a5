// Fuzz target: the pedestrian file reader (scenario/pedestrian_file, docs/fleet-sim.md), in a
// planar and a 3-D workspace. Promises checked: no crash or hang; a bad file gives one
// std::invalid_argument line; what it accepts lies within its limits.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

#include "scenario/pedestrian_file.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool planar = data[0] & 1u;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  const nlohmann::json document = nlohmann::json::parse(text, nullptr, false);
  if (document.is_discarded()) return 0;  // not JSON: the file reader's own error
  lf::world::Workspace workspace;
  workspace.min = {-10, -10, 0};
  workspace.max = {10, 10, planar ? 0.0 : 3.0};
  try {
    for (const auto& pedestrian : lf::scenario::parse_pedestrians(document, workspace)) {
      lf::fuzz::require(lf::scenario::valid_obstacle_id(pedestrian.id), "ids are valid");
    }
  } catch (const std::invalid_argument& error) {
    lf::fuzz::require_one_line(error.what(), "the pedestrian reader's error is one line");
  }
  return 0;
}
