#include "base/json_format.hpp"

namespace lf::base {
namespace {

constexpr std::size_t kIndent = 2;

std::string one_line(const ordered_json& value) {
  if (value.is_object()) {
    std::string out = "{";
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (it != value.begin()) out += ", ";
      out += ordered_json(it.key()).dump() + ": " + one_line(it.value());
    }
    return out + "}";
  }
  if (value.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (i > 0) out += ", ";
      out += one_line(value[i]);
    }
    return out + "]";
  }
  return value.dump();
}

// Appends `value`, which starts at `column` of a line indented by `indent`.
void append(const ordered_json& value, std::size_t indent, std::size_t column, std::size_t width,
            std::string& out) {
  std::string flat = one_line(value);
  const bool container = value.is_object() || value.is_array();
  if (!container || value.empty() || column + flat.size() <= width) {
    out += flat;
    return;
  }
  const std::string inner(indent + kIndent, ' ');
  out += value.is_object() ? "{\n" : "[\n";
  std::size_t index = 0;
  for (auto it = value.begin(); it != value.end(); ++it, ++index) {
    out += inner;
    std::size_t child_column = inner.size();
    if (value.is_object()) {
      const std::string key = ordered_json(it.key()).dump() + ": ";
      out += key;
      child_column += key.size();
    }
    append(it.value(), indent + kIndent, child_column, width, out);
    out += index + 1 < value.size() ? ",\n" : "\n";
  }
  out += std::string(indent, ' ') + (value.is_object() ? "}" : "]");
}

}  // namespace

std::string format_json(const ordered_json& value, std::size_t line_width) {
  std::string out;
  append(value, 0, 0, line_width, out);
  return out + "\n";
}

}  // namespace lf::base
