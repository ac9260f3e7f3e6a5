// A plain-text table for lfctl: a header and rows of cells, columns padded to their widest cell.
// Used by the status, obstacle and history views.
#pragma once

#include <string>
#include <vector>

namespace lf::lfctl {

class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  void add_row(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  // The table, one line per row after the header, each ended by '\n'.
  std::string render() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace lf::lfctl
