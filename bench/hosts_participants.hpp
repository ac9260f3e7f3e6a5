// How many LF processes fit on one host and domain: participants started one after another on a
// host of their own, each with a network whose discovery probes indices 0..max_participant_index,
// until Cyclone DDS finds no free index for one (fleet_api/domain_config.hpp).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace lf::bench {

struct ParticipantLimit {
  int max_participant_index = 0;
  int attempted = 0;
  int created = 0;
  std::string refusal;  // the first refused participant's error line
};

// Starts `attempts` processes of `holder` (this benchmark with --hold-participant-s) on one
// namespace host. Throws std::runtime_error when the namespace cannot be made.
ParticipantLimit measure_participant_limit(int max_participant_index, int attempts,
                                           const std::filesystem::path& holder,
                                           const std::filesystem::path& out_dir, int domain);

nlohmann::json to_json(const ParticipantLimit& limit);
ParticipantLimit participant_limit_from_json(const nlohmann::json& json);

}  // namespace lf::bench
