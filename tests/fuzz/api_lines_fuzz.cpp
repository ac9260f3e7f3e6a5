// Fuzz target: a connection's bytes through the API line splitter, every line through
// parse_request (every request parser), and each parsed request back through to_line.
// Promises checked: no crash or hang, errors are one line, parse_request(to_line(r)) == r.
#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <string>
#include <variant>

#include "fleet_api/api_line_splitter.hpp"
#include "fleet_api/api_parse.hpp"
#include "fleet_api/api_request_json.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

void check_line(const std::string& line) {
  const lf::api::ParseResult result = lf::api::parse_request(line);
  if (const auto* error = std::get_if<lf::api::ApiError>(&result)) {
    lf::fuzz::require_one_line(error->message, "parse_request's error is one line");
    return;
  }
  const auto& request = std::get<lf::api::ParsedRequest>(result);
  const lf::api::ParseResult again = lf::api::parse_request(lf::api::to_line(request));
  const auto* reparsed = std::get_if<lf::api::ParsedRequest>(&again);
  lf::fuzz::require(reparsed != nullptr && *reparsed == request,
                    "parse_request(to_line(r)) gives r back");
}

void check_frame(const lf::api::Frame& frame) {
  if (const auto* error = std::get_if<lf::api::ApiError>(&frame)) {
    lf::fuzz::require_one_line(error->message, "the splitter's error is one line");
    return;
  }
  check_line(std::get<std::string>(frame));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider input(data, size);
  // A small line limit lets the fuzzer reach the oversized-line path with short inputs.
  const bool small_limit = input.ConsumeBool();
  lf::api::LineSplitter splitter(lf::api::LineLimits{small_limit ? 64u : lf::api::kMaxLineBytes});
  while (input.remaining_bytes() > 0) {
    const std::size_t chunk = input.ConsumeIntegralInRange<std::size_t>(1, 512);
    for (const auto& frame : splitter.feed(input.ConsumeBytesAsString(chunk))) check_frame(frame);
  }
  if (auto last = splitter.finish()) check_frame(*last);
  return 0;
}
