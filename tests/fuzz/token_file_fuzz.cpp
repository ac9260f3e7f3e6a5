// Fuzz target: the token file (lf::api::parse_token_config, docs/api.md "The token file").
// Promises checked: no crash or hang; a bad file gives one TokenConfigError line and nothing else;
// a good one holds unique names and tokens of 16 bytes or more.
#include <cstdint>
#include <set>
#include <string_view>

#include "fleet_api/api_access.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto entries = lf::api::parse_token_config(text);
    std::set<std::string> names, tokens;
    for (const auto& entry : entries) {
      lf::fuzz::require(entry.token.size() >= 16, "tokens have 16 bytes or more");
      lf::fuzz::require(names.insert(entry.name).second, "names are unique");
      lf::fuzz::require(tokens.insert(entry.token).second, "tokens are unique");
    }
  } catch (const lf::api::TokenConfigError& error) {
    lf::fuzz::require_one_line(error.what(), "the token file's error is one line");
  }
  return 0;
}
