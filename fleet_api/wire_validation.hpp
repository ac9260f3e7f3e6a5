// Checks applied to every message crossing the wire, in either direction.
// InvalidMessage names the offending field, e.g. "PlanMessage.waypoints[3].y: not finite (nan)".
#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lf::dds {

class InvalidMessage : public std::invalid_argument {
 public:
  InvalidMessage(std::string_view field, std::string_view problem);
};

// Throws InvalidMessage unless value is a finite number.
void require_finite(double value, std::string_view field);

// Throws InvalidMessage when value is empty, holds a NUL or does not fit in `out` with its
// terminating NUL; otherwise copies it there, NUL-padded.
void copy_bounded_string(std::string_view value, std::span<char> out, std::string_view field);

// The NUL-terminated string in `in`; throws InvalidMessage when it is empty or unterminated.
std::string read_bounded_string(std::span<const char> in, std::string_view field);

// Throws InvalidMessage unless count <= max_count.
void require_at_most(std::size_t count, std::size_t max_count, std::string_view field);

// Throws InvalidMessage unless value is one of 0..last_value (the values of an IDL enum).
void require_enum_value(long long value, long long last_value, std::string_view field);

// "field[index]", the name of one element of a sequence field.
std::string element(std::string_view field, std::size_t index);

}  // namespace lf::dds
