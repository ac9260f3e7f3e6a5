#include "bench/bench_flag_values.hpp"

#include <climits>
#include <functional>

namespace lf::bench {
namespace {

// `read(value)`, with the benchmark's own line in place of the base's standard one.
template <class Read>
auto read_or_fail(const base::FlagValue& value, const std::string& problem, Read read) {
  try {
    return std::invoke(read, value);
  } catch (const base::UsageError&) {
    throw base::UsageError(problem);
  }
}

template <class Item, class ReadItem>
std::vector<Item> list_of(const base::FlagValue& value, const std::string& problem,
                          ReadItem read_item) {
  std::vector<Item> items;
  for (const std::string& text : read_or_fail(value, problem, &base::FlagValue::list))
    items.push_back(read_item(base::FlagValue{value.flag, text}, problem));
  return items;
}

}  // namespace

int positive_int(const base::FlagValue& value, const std::string& problem) {
  return read_or_fail(value, problem, [](const base::FlagValue& v) {
    return static_cast<int>(v.integer(1, INT_MAX));
  });
}

int non_negative_int(const base::FlagValue& value, const std::string& problem) {
  return read_or_fail(value, problem, [](const base::FlagValue& v) {
    return static_cast<int>(v.integer(0, INT_MAX));
  });
}

double positive_number(const base::FlagValue& value, const std::string& problem) {
  return read_or_fail(value, problem, &base::FlagValue::positive);
}

double non_negative_number(const base::FlagValue& value, const std::string& problem) {
  return read_or_fail(value, problem, &base::FlagValue::non_negative);
}

double number_between(const base::FlagValue& value, double low, double high,
                      const std::string& problem) {
  const double number = read_or_fail(value, problem, &base::FlagValue::number);
  if (!(number >= low && number <= high)) throw base::UsageError(problem);
  return number;
}

std::uint64_t seed_number(const base::FlagValue& value, const std::string& problem) {
  return read_or_fail(value, problem, [](const base::FlagValue& v) {
    return static_cast<std::uint64_t>(v.integer(0, INT64_MAX));
  });
}

std::vector<int> positive_int_list(const base::FlagValue& value, const std::string& problem) {
  return list_of<int>(value, problem, positive_int);
}

std::vector<double> positive_number_list(const base::FlagValue& value, const std::string& problem) {
  return list_of<double>(value, problem, positive_number);
}

}  // namespace lf::bench
