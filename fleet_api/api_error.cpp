#include "fleet_api/api_error.hpp"

#include "fleet_api/api_names.hpp"

namespace lf::api {
namespace {

constexpr detail::NameTable<ErrorCode, 9> kErrorCodeNames{{
    {ErrorCode::invalid_argument, "invalid_argument"},
    {ErrorCode::unknown_robot, "unknown_robot"},
    {ErrorCode::unauthorized, "unauthorized"},
    {ErrorCode::forbidden, "forbidden"},
    {ErrorCode::rate_limited, "rate_limited"},
    {ErrorCode::conflict, "conflict"},
    {ErrorCode::not_found, "not_found"},
    {ErrorCode::too_large, "too_large"},
    {ErrorCode::internal, "internal"},
}};

}  // namespace

std::string_view to_string(ErrorCode code) {
  return detail::name_in(kErrorCodeNames, code);
}

std::optional<ErrorCode> parse_error_code(std::string_view name) {
  return detail::value_in(kErrorCodeNames, name);
}

}  // namespace lf::api
