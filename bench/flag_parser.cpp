#include "bench/flag_parser.hpp"

#include <cmath>
#include <exception>
#include <sstream>

namespace lf::bench {
namespace {

// std::sto* accept a valid prefix; a value is only a value when nothing is left over.
template <class T, class Convert>
std::optional<T> parse_whole(const std::string& text, Convert convert) {
  try {
    std::size_t used = 0;
    const T value = convert(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

template <class T, class Parse>
std::optional<std::vector<T>> parse_list(const std::string& text, Parse parse) {
  std::vector<T> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const std::optional<T> value = parse(item);
    if (!value) return std::nullopt;
    values.push_back(*value);
  }
  if (values.empty()) return std::nullopt;
  return values;
}

}  // namespace

FlagParse parse_flags(int argc, const char* const* argv,
                      const std::map<std::string, FlagHandler>& handlers) {
  FlagParse parse;
  for (int i = 1; i < argc && parse.error.empty(); ++i) {
    std::string flag = argv[i];
    if (flag == "-h" || flag == "--help") {
      parse.help = true;
      continue;
    }
    std::string value;
    if (const auto equals = flag.find('='); equals != std::string::npos) {
      value = flag.substr(equals + 1);
      flag.resize(equals);
    } else if (i + 1 < argc) {
      value = argv[++i];
    } else {
      parse.error = flag + " needs a value";
      break;
    }
    const auto handler = handlers.find(flag);
    parse.error =
        handler == handlers.end() ? "unknown flag '" + flag + "'" : handler->second(value);
  }
  return parse;
}

std::optional<int> parse_positive_int(const std::string& text) {
  const auto value = parse_non_negative_int(text);
  return value && *value > 0 ? value : std::nullopt;
}

std::optional<int> parse_non_negative_int(const std::string& text) {
  const auto value = parse_whole<int>(
      text, [](const std::string& s, std::size_t* used) { return std::stoi(s, used); });
  return value && *value >= 0 ? value : std::nullopt;
}

std::optional<double> parse_positive_double(const std::string& text) {
  const auto value = parse_whole<double>(
      text, [](const std::string& s, std::size_t* used) { return std::stod(s, used); });
  return value && std::isfinite(*value) && *value > 0 ? value : std::nullopt;
}

std::optional<double> parse_non_negative_double(const std::string& text) {
  const auto value = parse_whole<double>(
      text, [](const std::string& s, std::size_t* used) { return std::stod(s, used); });
  return value && std::isfinite(*value) && *value >= 0 ? value : std::nullopt;
}

std::optional<std::uint64_t> parse_uint64(const std::string& text) {
  if (text.empty() || text.front() == '-') return std::nullopt;  // stoull wraps negatives
  return parse_whole<std::uint64_t>(
      text, [](const std::string& s, std::size_t* used) { return std::stoull(s, used); });
}

std::optional<std::vector<int>> parse_positive_int_list(const std::string& text) {
  return parse_list<int>(text, parse_positive_int);
}

std::optional<std::vector<double>> parse_positive_double_list(const std::string& text) {
  return parse_list<double>(text, parse_positive_double);
}

}  // namespace lf::bench
