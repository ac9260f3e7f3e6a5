// Internal pretty printer for the files LF writes: like dump(2), but any value that fits on the
// rest of its line stays on one line, so points read as [x, y, z] instead of five lines.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace lf::base {

// Keys keep insertion order so files start with their most telling fields ("status", ...).
using ordered_json = nlohmann::ordered_json;

std::string format_json(const ordered_json& value, std::size_t line_width = 100);

}  // namespace lf::base
