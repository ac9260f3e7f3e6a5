#include "fleet_api/wire_validation.hpp"

#include <algorithm>
#include <cmath>

namespace lf::dds {
namespace {

std::string describe(std::string_view field, std::string_view problem) {
  return std::string(field) + ": " + std::string(problem);
}

}  // namespace

InvalidMessage::InvalidMessage(std::string_view field, std::string_view problem)
    : std::invalid_argument(describe(field, problem)) {}

void require_finite(double value, std::string_view field) {
  if (!std::isfinite(value))
    throw InvalidMessage(field, "not finite (" + std::to_string(value) + ")");
}

void copy_bounded_string(std::string_view value, std::span<char> out, std::string_view field) {
  const std::size_t max_length = out.size() - 1;
  if (value.empty()) throw InvalidMessage(field, "empty");
  if (value.find('\0') != std::string_view::npos) throw InvalidMessage(field, "holds a NUL");
  if (value.size() > max_length) {
    throw InvalidMessage(field, std::to_string(value.size()) + " characters, more than the " +
                                    std::to_string(max_length) + " allowed");
  }
  std::fill(out.begin(), out.end(), '\0');
  std::copy(value.begin(), value.end(), out.begin());
}

std::string read_bounded_string(std::span<const char> in, std::string_view field) {
  const auto terminator = std::find(in.begin(), in.end(), '\0');
  if (terminator == in.end()) throw InvalidMessage(field, "not NUL-terminated");
  if (terminator == in.begin()) throw InvalidMessage(field, "empty");
  return std::string(in.begin(), terminator);
}

void require_at_most(std::size_t count, std::size_t max_count, std::string_view field) {
  if (count <= max_count) return;
  throw InvalidMessage(field, std::to_string(count) + " elements, more than the " +
                                  std::to_string(max_count) + " allowed");
}

void require_enum_value(long long value, long long last_value, std::string_view field) {
  if (value >= 0 && value <= last_value) return;
  throw InvalidMessage(field, "unknown value " + std::to_string(value));
}

std::string element(std::string_view field, std::size_t index) {
  return std::string(field) + "[" + std::to_string(index) + "]";
}

}  // namespace lf::dds
