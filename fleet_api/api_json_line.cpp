#include "fleet_api/api_json_line.hpp"

#include <cstddef>
#include <vector>

#include "fleet_api/api_fields.hpp"
#include "fleet_api/api_limits.hpp"

namespace lf::api::detail {
namespace {

constexpr std::size_t kMaxSyntaxMessageBytes = 300;
constexpr int kNumberOverflowError = 406;  // nlohmann's out_of_range.406

std::string prefixed(const std::string& field, const std::string& problem) {
  return field.empty() ? problem : std::string(field).append(": ").append(problem);
}

struct NumberOverflow {
  std::string field;
  std::string literal;
  std::size_t begin = 0;  // byte offset of the literal in the line
};

// Builds the document like nlohmann's own DOM parser while tracking where it is, so that
// duplicate keys, too deep nesting and overflowing numbers can be reported with their path.
class StrictDomBuilder : public nlohmann::json_sax<json> {
 public:
  explicit StrictDomBuilder(json& root) : root_(root) {}

  bool null() override { return add(json(nullptr)); }
  bool boolean(bool value) override { return add(json(value)); }
  bool number_integer(number_integer_t value) override { return add(json(value)); }
  bool number_unsigned(number_unsigned_t value) override { return add(json(value)); }
  bool number_float(number_float_t value, const string_t&) override { return add(json(value)); }
  bool string(string_t& value) override { return add(json(std::move(value))); }
  bool binary(binary_t&) override { return reject("", "binary values are not JSON"); }

  bool start_object(std::size_t) override { return open(json::object()); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& name) override {
    Frame& frame = frames_.back();
    if (frame.container->contains(name)) {
      return reject(member(path_of_open_container(), name), "duplicate key");
    }
    frame.key = std::move(name);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& error) override {
    if (error.id == kNumberOverflowError && last_token.size() <= position) {
      overflow_ = NumberOverflow{path_of_next_value(), last_token, position - last_token.size()};
      return false;
    }
    return reject("", std::string("line is not valid JSON: ")
                          .append(without_input_text(error.what(), last_token)));
  }

  const std::optional<NumberOverflow>& overflow() const { return overflow_; }
  const std::optional<JsonLineProblem>& problem() const { return problem_; }

 private:
  struct Frame {
    json* container;
    std::string key;  // the member being read, for objects
  };

  // nlohmann's "[json.exception.parse_error.101] " prefix goes, and so does its "; last read:
  // '...'" excerpt of the line: it may be a token (docs/api.md: tokens are never echoed).
  static std::string without_input_text(std::string message, const std::string& last_token) {
    if (const auto end = message.find("] "); message.starts_with("[json.") && end != message.npos) {
      message.erase(0, end + 2);
    }
    const std::string excerpt = std::string("; last read: '").append(last_token).append("'");
    if (const auto at = message.find(excerpt); at != message.npos) {
      message.erase(at, excerpt.size());
    } else if (const auto last_read = message.find("; last read"); last_read != message.npos) {
      message.erase(last_read);  // a format this library did not expect: drop all after it
    }
    if (message.size() > kMaxSyntaxMessageBytes) message.resize(kMaxSyntaxMessageBytes);
    return message;
  }

  bool reject(const std::string& field, const std::string& problem) {
    problem_ = JsonLineProblem{field, prefixed(field, problem)};
    return false;
  }

  // Where the next value goes (or the value being built, for enclosing frames).
  std::string slot_of(std::size_t frame_index, bool pending) const {
    const Frame& frame = frames_[frame_index];
    std::string parent = frame_index == 0 ? "" : slot_of(frame_index - 1, false);
    if (frame.container->is_object()) return member(parent, frame.key);
    const std::size_t size = frame.container->size();
    return element(parent, pending ? size : size - 1);
  }
  std::string path_of_next_value() const {
    return frames_.empty() ? "" : slot_of(frames_.size() - 1, true);
  }
  std::string path_of_open_container() const {
    return frames_.size() < 2 ? "" : slot_of(frames_.size() - 2, false);
  }

  json* insert(json&& value) {
    if (frames_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& frame = frames_.back();
    if (frame.container->is_array()) {
      frame.container->push_back(std::move(value));
      return &frame.container->back();
    }
    json& slot = (*frame.container)[frame.key];
    slot = std::move(value);
    return &slot;
  }

  bool add(json&& value) {
    insert(std::move(value));
    return true;
  }

  bool open(json&& container) {
    if (frames_.size() >= kMaxJsonDepth) {
      return reject(path_of_next_value(), std::string("nested deeper than ")
                                              .append(std::to_string(kMaxJsonDepth))
                                              .append(" levels"));
    }
    json* inserted = insert(std::move(container));
    frames_.push_back(Frame{inserted, {}});
    return true;
  }

  bool close() {
    frames_.pop_back();
    return true;
  }

  json& root_;
  std::vector<Frame> frames_;
  std::optional<NumberOverflow> overflow_;
  std::optional<JsonLineProblem> problem_;
};

struct Attempt {
  json document;
  bool complete = false;
  std::optional<NumberOverflow> overflow;
  std::optional<JsonLineProblem> problem;
};

Attempt parse(std::string_view text) {
  Attempt attempt;
  StrictDomBuilder builder(attempt.document);
  attempt.complete = json::sax_parse(text, &builder, json::input_format_t::json, true);
  attempt.overflow = builder.overflow();
  attempt.problem = builder.problem();
  return attempt;
}

JsonLineProblem overflow_problem(const NumberOverflow& overflow) {
  std::string message("expected a finite number, got ");
  message.append(overflow.literal.substr(0, 40)).append(" (too large for a double)");
  return JsonLineProblem{overflow.field, prefixed(overflow.field, message)};
}

}  // namespace

JsonLine read_json_line(std::string_view line) {
  Attempt first = parse(line);
  JsonLine result;
  if (first.complete) {
    result.document = std::move(first.document);
    return result;
  }
  if (!first.overflow) {
    result.syntax = first.problem.value_or(JsonLineProblem{"", "line is not valid JSON"});
    return result;
  }
  // Read again with the literal replaced by 0, once: enough to find the id in all but lines with
  // several overflowing numbers, and it keeps the work linear in the line's length.
  result.overflow = overflow_problem(*first.overflow);
  const std::size_t literal_end = first.overflow->begin + first.overflow->literal.size();
  const std::string patched = std::string(line.substr(0, first.overflow->begin))
                                  .append("0")
                                  .append(line.substr(literal_end));
  Attempt second = parse(patched);
  if (second.complete) result.document = std::move(second.document);
  return result;
}

}  // namespace lf::api::detail
