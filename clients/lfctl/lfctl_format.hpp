// lfctl's text views of the server's results: the status table, goal and obstacle summaries,
// history pages and the planner's settings.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "clients/lfctl/lfctl_command.hpp"

namespace lf::lfctl {

// The text lfctl prints for `result`, the reply of a request made for `view`.
std::string format_result(View view, const nlohmann::json& result);

}  // namespace lf::lfctl
