// base/json_fields: the one field library of the TCP API and the files. Its error lines name the
// field path; the API's parser and the instance reader give the same lines for the same problem.
#include <gtest/gtest.h>

#include <string>

#include "base/json_fields.hpp"
#include "fleet_api/api_parse.hpp"
#include "scenario/scenario_file.hpp"

namespace lf::base::fields {
namespace {

// The message of the FieldError that `read` throws, or a test failure.
template <class Read>
std::string field_error(Read read) {
  try {
    read();
  } catch (const FieldError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no FieldError";
  return "";
}

TEST(JsonFields, ErrorLinesNameTheFieldPath) {
  const json value = json::parse(R"({"start": [1, "nan", 3], "radius": -1, "id": ""})");
  const std::string start = element(member(element("agents", 3) + " (cf04)", "start"), 1);
  EXPECT_EQ(field_error([&] { finite_number(value["start"][1], start); }),
            "agents[3] (cf04).start[1]: expected a finite number, got string \"nan\"");
  EXPECT_EQ(field_error([&] { positive_number(value["radius"], "radius"); }),
            "radius: must be positive, got -1");
  EXPECT_EQ(field_error([&] { non_negative_number(value["radius"], "radius"); }),
            "radius: must not be negative, got -1");
  EXPECT_EQ(field_error([&] { non_empty_string(value["id"], "id"); }),
            "id: expected a non-empty string, got string \"\"");
  EXPECT_EQ(field_error([&] { required(value, "goal", "agents[0]"); }),
            "agents[0].goal: missing required field");
  EXPECT_EQ(field_error([&] { integer_in_range(value["radius"], "n", 0, 9); }),
            "n: must be in [0, 9], got -1");
  EXPECT_EQ(field_error([&] { require_object(value["start"], ""); }),
            "expected an object, got an array");
  EXPECT_EQ(field_error([&] { parse_json_text("[1,"); }).substr(0, 16), "malformed JSON: ");
}

TEST(JsonFields, NullIsAbsentForOptionalMembers) {
  const json value = json::parse(R"({"a": null, "b": 2})");
  EXPECT_EQ(optional(value, "a"), nullptr);
  EXPECT_EQ(optional(value, "c"), nullptr);
  ASSERT_NE(optional(value, "b"), nullptr);
  EXPECT_EQ(*optional(value, "b"), 2);
}

TEST(JsonFields, LongStringsAreCutOnACharacterBoundary) {
  std::string text;
  for (int i = 0; i < 30; ++i) text += "\xc3\xbc";  // two bytes each
  const std::string shown = describe(json(text));
  EXPECT_TRUE(shown.starts_with("string \"")) << shown;
  EXPECT_TRUE(shown.ends_with("\"...")) << shown;
  json parsed;
  EXPECT_NO_THROW(parsed = json::parse(shown.substr(7, shown.size() - 10)));  // valid UTF-8
}

TEST(JsonFields, TheApiAndTheFilesSayTheSame) {
  const api::ParseResult parsed =
      api::parse_request(R"({"type": "set_goals", "id": 1, "goals": [{"robot": "cf01", )"
                         R"("position": [1, "nan", 3]}]})");
  const auto* error = std::get_if<api::ApiError>(&parsed);
  ASSERT_NE(error, nullptr);
  EXPECT_EQ(error->message, "goals[0].position[1]: expected a finite number, got string \"nan\"");

  try {
    scenario::parse_scenario(R"({"workspace": {"min": [0, "nan", 0], "max": [1, 1, 1]}})");
    ADD_FAILURE() << "no ScenarioError";
  } catch (const scenario::ScenarioError& file_error) {
    EXPECT_EQ(std::string(file_error.what()),
              "workspace.min[1]: expected a finite number, got string \"nan\"");
  }
}

}  // namespace
}  // namespace lf::base::fields
