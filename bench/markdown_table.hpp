// Markdown tables from rows of any type: each column is a header and a function that fills its
// cell from a row; numbers are right-aligned unless a column asks otherwise. And cell formats.
#pragma once

#include <cstdio>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace lf::bench {

template <class Row>
struct TableColumn {
  std::string header;
  std::function<std::string(const Row&)> cell;
  bool left_aligned = false;
};

template <class Row>
std::string render_markdown_table(const std::vector<TableColumn<Row>>& columns,
                                  const std::vector<Row>& rows) {
  std::ostringstream out;
  for (const auto& column : columns) out << "| " << column.header << " ";
  out << "|\n";
  for (const auto& column : columns) out << (column.left_aligned ? "|---" : "|---:");
  out << "|\n";
  for (const Row& row : rows) {
    for (const auto& column : columns) out << "| " << column.cell(row) << " ";
    out << "|\n";
  }
  return out.str();
}

// "12.35" for (12.345, 2).
inline std::string fixed_decimals(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

// Shortest form ("%g"): 20 prints as "20", 2.5 as "2.5".
inline std::string shortest_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

// The value with `decimals`, or "-" when there is none.
inline std::string fixed_or_dash(const std::optional<double>& value, int decimals) {
  return value ? fixed_decimals(*value, decimals) : "-";
}

}  // namespace lf::bench
