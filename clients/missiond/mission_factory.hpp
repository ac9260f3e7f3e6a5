// The mission lf-missiond's options ask for: async, sync or follow, with its sampler seeded
// from --seed over --region.
#pragma once

#include <memory>

#include "clients/missiond/mission.hpp"
#include "clients/missiond/missiond_options.hpp"

namespace lf::missions {

std::unique_ptr<Mission> make_mission(const MissiondOptions& options);

}  // namespace lf::missions
