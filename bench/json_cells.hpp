// Table cells from report JSON values: a number with a number of decimals (optionally scaled, as
// metres to centimetres) or "-" when there is none, and "a / b" pairs of them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "bench/markdown_table.hpp"

namespace lf::bench {

inline std::string cell(const nlohmann::json& value, int decimals, double scale = 1) {
  return value.is_number() ? fixed_decimals(value.get<double>() * scale, decimals)
                           : std::string("-");
}

inline std::string pair_cell(const nlohmann::json& a, const nlohmann::json& b, int decimals,
                             double scale = 1) {
  return cell(a, decimals, scale).append(" / ").append(cell(b, decimals, scale));
}

}  // namespace lf::bench
