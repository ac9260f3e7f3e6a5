// Fuzz target: the instance reader (planner/io/instance_json, docs/instance-format.md).
// Promises checked: no crash or hang; a bad file gives one InstanceError line; what it reads,
// the writer writes so that it reads back to the same text.
#include <cstdint>
#include <string>
#include <string_view>

#include "planner/io/instance_json.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // Files the instance names (its map) resolve against a folder that does not exist.
  const std::filesystem::path base_dir = "/nonexistent/lf-fuzz";
  lf::planner::Instance instance;
  try {
    instance = lf::planner::parse_instance(text, base_dir);
  } catch (const lf::planner::InstanceError& error) {
    lf::fuzz::require_one_line(error.what(), "the instance reader's error is one line");
    return 0;
  }
  if (instance.octomap) return 0;  // the writer needs the map's own file
  const std::string written = lf::planner::instance_to_json(instance);
  try {
    const std::string again = lf::planner::instance_to_json(lf::planner::parse_instance(written));
    lf::fuzz::require(again == written, "a written instance reads back to the same instance");
  } catch (const lf::planner::InstanceError&) {
    lf::fuzz::require(false, "a written instance reads back");
  }
  return 0;
}
