#include "base/command_line.hpp"

#include <charconv>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

namespace lf::base {
namespace {

std::string quoted(const std::string& text) {
  return std::string("'").append(text).append("'");
}

// The whole text as a finite double, or nothing (trailing characters, empty text, inf, nan).
std::optional<double> whole_double(const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end || !std::isfinite(value)) return {};
  return value;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, separator);) items.push_back(item);
  if (!text.empty() && text.back() == separator) items.emplace_back();
  return items;
}

}  // namespace

void FlagValue::fail(const std::string& why) const {
  throw UsageError(std::string(flag).append(": ").append(why));
}

double FlagValue::number() const {
  const std::optional<double> value = whole_double(text);
  if (!value) fail(std::string("expected a number, got ").append(quoted(text)));
  return *value;
}

double FlagValue::positive() const {
  const std::optional<double> value = whole_double(text);
  if (!value || *value <= 0)
    fail(std::string("expected a positive number, got ").append(quoted(text)));
  return *value;
}

double FlagValue::non_negative() const {
  const std::optional<double> value = whole_double(text);
  if (!value || *value < 0) {
    fail(std::string("expected a non-negative number, got ").append(quoted(text)));
  }
  return *value;
}

std::int64_t FlagValue::integer(std::int64_t min, std::int64_t max) const {
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end || value < min || value > max) {
    fail(std::string("expected an integer in [")
             .append(std::to_string(min))
             .append(", ")
             .append(std::to_string(max))
             .append("], got ")
             .append(quoted(text)));
  }
  return value;
}

Eigen::Vector3d FlagValue::vector3() const {
  const std::vector<std::string> items = split(text, ',');
  Eigen::Vector3d vector;
  bool ok = items.size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    const std::optional<double> value = whole_double(items[i]);
    ok = value.has_value();
    if (ok) vector(static_cast<Eigen::Index>(i)) = *value;
  }
  if (!ok) fail(std::string("expected three numbers x,y,z, got ").append(quoted(text)));
  return vector;
}

std::vector<std::string> FlagValue::list() const {
  const std::vector<std::string> items = split(text, ',');
  if (items.empty()) fail("expected a comma-separated list, got an empty one");
  for (const std::string& item : items) {
    if (item.empty()) fail(std::string("empty item in ").append(quoted(text)));
  }
  return items;
}

void CommandLine::value(const std::string& flag, ValueHandler handler) {
  values_[flag] = std::move(handler);
}

void CommandLine::values(const std::string& flag, std::size_t count, ValuesHandler handler) {
  lists_[flag] = {count, std::move(handler)};
}

void CommandLine::on_switch(const std::string& flag, SwitchHandler handler) {
  switches_[flag] = std::move(handler);
}

bool CommandLine::parse(int argc, const char* const* argv) const {
  return parse(std::vector<std::string>(argv + 1, argv + argc));
}

bool CommandLine::parse(const std::vector<std::string>& arguments) const {
  for (const std::string& argument : arguments) {
    if (is_help(argument)) return false;
  }
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    if (is_flag(arguments[i])) {
      parse_flag(arguments, i);
    } else if (positional_) {
      positional_({std::string("argument ").append(quoted(arguments[i])), arguments[i]});
    } else {
      throw UsageError(std::string("unexpected argument ").append(quoted(arguments[i])));
    }
  }
  for (const FinalCheck& check : final_checks_) check();
  return true;
}

std::optional<std::size_t> CommandLine::parse_leading(
    const std::vector<std::string>& arguments) const {
  std::size_t i = 0;
  for (; i < arguments.size() && (is_help(arguments[i]) || is_flag(arguments[i])); ++i) {
    if (is_help(arguments[i])) return std::nullopt;
    parse_flag(arguments, i);
  }
  for (const FinalCheck& check : final_checks_) check();
  return i;
}

bool CommandLine::is_help(const std::string& argument) {
  return argument == "-h" || argument == "--help";
}

bool CommandLine::is_flag(const std::string& argument) const {
  // A short flag ("-o") only when the tool has it: other dash words (a negative number, "-")
  // stay arguments.
  return argument.rfind("--", 0) == 0 || values_.count(argument) > 0 ||
         switches_.count(argument) > 0 || lists_.count(argument) > 0;
}

void CommandLine::parse_flag(const std::vector<std::string>& arguments, std::size_t& i) const {
  std::string flag = arguments[i];
  std::optional<std::string> inline_value;
  if (const auto equals = flag.find('='); equals != std::string::npos) {
    inline_value = flag.substr(equals + 1);
    flag.resize(equals);
  }
  if (const auto found = switches_.find(flag); found != switches_.end()) {
    if (inline_value) throw UsageError(std::string(flag).append(": takes no value"));
    found->second();
    return;
  }
  if (const auto found = lists_.find(flag); found != lists_.end()) {
    const auto& [count, handler] = found->second;
    if (inline_value || i + count >= arguments.size()) {
      throw UsageError(std::string(flag)
                           .append(": needs ")
                           .append(std::to_string(count))
                           .append(" values after it"));
    }
    std::vector<FlagValue> values;
    for (std::size_t k = 0; k < count; ++k) values.push_back({flag, arguments[++i]});
    handler(values);
    return;
  }
  const auto found = values_.find(flag);
  if (found == values_.end()) throw UsageError(std::string("unknown flag ").append(quoted(flag)));
  if (!inline_value && i + 1 >= arguments.size()) {
    throw UsageError(std::string(flag).append(": needs a value"));
  }
  found->second({flag, inline_value ? *inline_value : arguments[++i]});
}

int tool_main(const std::string& tool, const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::exception& error) {
    report_line(tool, error.what());
    return kToolFailure;
  }
}

}  // namespace lf::base
