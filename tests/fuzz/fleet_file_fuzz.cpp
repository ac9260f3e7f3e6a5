// Fuzz target: the fleet file reader (scenario/scenario_reader, docs/instance-format.md), which
// lf-server, lf-sim, the agents and lf-missiond read.
// Promises checked: no crash or hang; a bad file gives one ScenarioError line; what it reads,
// the writer writes so that it reads back to the same text.
#include <cstdint>
#include <string>
#include <string_view>

#include "scenario/scenario_file.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path base_dir = "/nonexistent/lf-fuzz";
  lf::scenario::Scenario scenario;
  try {
    scenario = lf::scenario::parse_scenario(text, base_dir);
  } catch (const lf::scenario::ScenarioError& error) {
    lf::fuzz::require_one_line(error.what(), "the fleet file reader's error is one line");
    return 0;
  }
  if (scenario.octomap) return 0;  // the writer needs the map's own file
  const std::string written = lf::scenario::scenario_to_json(scenario);
  try {
    const std::string again = lf::scenario::scenario_to_json(lf::scenario::parse_scenario(written));
    lf::fuzz::require(again == written, "a written fleet file reads back to the same fleet");
  } catch (const lf::scenario::ScenarioError&) {
    lf::fuzz::require(false, "a written fleet file reads back");
  }
  return 0;
}
