#include "fleet_api/api_parse.hpp"

#include <array>
#include <limits>
#include <utility>

#include "fleet_api/api_json_line.hpp"
#include "fleet_api/api_limits.hpp"
#include "fleet_api/api_request_parsers.hpp"

namespace lf::api {
namespace detail {

ObjectFields request_fields(const json& request, std::initializer_list<std::string_view> own) {
  std::vector<std::string_view> known{"type", "id", "token"};
  known.insert(known.end(), own.begin(), own.end());
  return ObjectFields(request, "", known);
}

}  // namespace detail

namespace {

using detail::describe;
using detail::FieldError;
using detail::json;

struct RequestParser {
  std::string_view type;
  Request (*parse)(const json& request);
};

template <auto parse>
constexpr RequestParser parser_of() {
  using Parsed = decltype(parse(std::declval<const json&>()));
  return RequestParser{Parsed::kType, [](const json& request) { return Request(parse(request)); }};
}

constexpr std::array kRequestParsers{parser_of<detail::parse_hello>(),
                                     parser_of<detail::parse_set_goals>(),
                                     parser_of<detail::parse_cancel_goals>(),
                                     parser_of<detail::parse_report_obstacles>(),
                                     parser_of<detail::parse_remove_obstacles>(),
                                     parser_of<detail::parse_get_state>(),
                                     parser_of<detail::parse_get_plan>(),
                                     parser_of<detail::parse_get_map_slice>(),
                                     parser_of<detail::parse_subscribe>(),
                                     parser_of<detail::parse_unsubscribe>(),
                                     parser_of<detail::parse_get_history>(),
                                     parser_of<detail::parse_set_planner>(),
                                     parser_of<detail::parse_pause>(),
                                     parser_of<detail::parse_resume>(),
                                     parser_of<detail::parse_emergency_stop>()};
static_assert(kRequestParsers.size() == std::variant_size_v<Request>,
              "every request type needs its parser");

std::string known_types() {
  std::string names;
  for (const std::string_view type : request_types()) {
    if (!names.empty()) names.append(", ");
    names.append(type);
  }
  return names;
}

ApiError invalid(std::string field, std::string message, std::optional<RequestId> id = {}) {
  return ApiError{ErrorCode::invalid_argument, std::move(message), std::move(id), std::move(field)};
}

ApiError from_field_error(const FieldError& error, std::optional<RequestId> id) {
  const ErrorCode code = dynamic_cast<const detail::TooLargeField*>(&error) != nullptr
                             ? ErrorCode::too_large
                             : ErrorCode::invalid_argument;
  return ApiError{code, error.what(), std::move(id), error.field()};
}

RequestId read_id(const json& request) {
  const auto id = request.find("id");
  if (id == request.end()) detail::fail("id", "missing required field");
  const bool fits_int64 =
      id->is_number_integer() &&
      (!id->is_number_unsigned() ||
       id->get<std::uint64_t>() <=
           static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()));
  if (fits_int64) return id->get<std::int64_t>();
  if (id->is_string() && !id->get_ref<const std::string&>().empty() &&
      id->get_ref<const std::string&>().size() <= kMaxRequestIdLength) {
    return id->get<std::string>();
  }
  detail::fail("id", std::string("expected a string of 1 to ")
                         .append(std::to_string(kMaxRequestIdLength))
                         .append(" bytes or a 64-bit integer, got ")
                         .append(describe(*id)));
}

const RequestParser& find_parser(const json& request) {
  const auto type = request.find("type");
  if (type == request.end()) {
    detail::fail(
        "type",
        std::string("missing required field (expected one of ").append(known_types()).append(")"));
  }
  if (!type->is_string()) {
    detail::fail("type", std::string("expected a string, got ").append(describe(*type)));
  }
  for (const RequestParser& parser : kRequestParsers) {
    if (parser.type == type->get_ref<const std::string&>()) return parser;
  }
  detail::fail("type", std::string("unknown request type ")
                           .append(detail::quoted(type->get_ref<const std::string&>()))
                           .append(" (expected one of ")
                           .append(known_types())
                           .append(")"));
}

// Never echoed, not even in errors: tokens are secrets.
std::optional<std::string> read_token(const json& request) {
  const auto token = request.find("token");
  if (token == request.end()) return std::nullopt;
  if (!token->is_string()) detail::fail("token", "expected a string");
  const std::size_t length = token->get_ref<const std::string&>().size();
  if (length == 0 || length > kMaxTokenLength) {
    detail::fail("token", std::string("expected 1 to ")
                              .append(std::to_string(kMaxTokenLength))
                              .append(" bytes, got ")
                              .append(std::to_string(length)));
  }
  return token->get<std::string>();
}

ParseResult parse_document(const detail::JsonLine& line) {
  if (!line.document) return invalid(line.overflow->field, line.overflow->message);
  const json& request = *line.document;
  if (!request.is_object()) {
    return invalid(
        "", std::string("line is not a JSON object (got ").append(describe(request)).append(")"));
  }
  // An overflowing id was read as 0: it is no id to echo.
  if (line.overflow && line.overflow->field == "id") {
    return invalid(line.overflow->field, line.overflow->message);
  }
  RequestId id;
  try {
    id = read_id(request);
  } catch (const FieldError& error) {
    return from_field_error(error, std::nullopt);
  }
  if (line.overflow) return invalid(line.overflow->field, line.overflow->message, id);
  try {
    const RequestParser& parser = find_parser(request);
    std::optional<std::string> token = read_token(request);
    return ParsedRequest{id, std::move(token), parser.parse(request)};
  } catch (const FieldError& error) {
    return from_field_error(error, id);
  }
}

}  // namespace

ParseResult parse_request(std::string_view line) {
  const detail::JsonLine read = detail::read_json_line(line);
  if (read.syntax) return invalid(read.syntax->field, read.syntax->message);
  return parse_document(read);
}

}  // namespace lf::api
