#include "scenario/file_fields.hpp"

namespace lf::scenario::detail {

bool optional_flag(const json& value, const char* key, const std::string& where) {
  const json* flag = optional(value, key);
  if (flag == nullptr) return false;
  if (!flag->is_boolean())
    fail(member(where, key), "expected true or false, got " + describe(*flag));
  return flag->get<bool>();
}

}  // namespace lf::scenario::detail
