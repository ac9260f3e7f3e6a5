// A plain-text table for lfctl: a header and rows of cells, columns padded to their widest cell.
// Used by the status, obstacle and history views.
#include "clients/lfctl/lfctl_table.hpp"

#include <algorithm>

namespace lf::lfctl {
namespace {

void append_line(std::string& out, const std::vector<std::string>& cells,
                 const std::vector<std::size_t>& widths) {
  std::string line;
  for (std::size_t i = 0; i < widths.size(); ++i) {
    const std::string cell = i < cells.size() ? cells[i] : "";
    line.append(cell);
    if (i + 1 < widths.size()) line.append(widths[i] - cell.size() + 2, ' ');
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  out.append(line).append("\n");
}

}  // namespace

std::string Table::render() const {
  std::vector<std::size_t> widths(header_.size());
  for (std::size_t i = 0; i < header_.size(); ++i) widths[i] = header_[i].size();
  for (const auto& row : rows_)
    for (std::size_t i = 0; i < row.size() && i < widths.size(); ++i)
      widths[i] = std::max(widths[i], row[i].size());
  std::string out;
  append_line(out, header_, widths);
  for (const auto& row : rows_) append_line(out, row, widths);
  return out;
}

}  // namespace lf::lfctl
