// A CSV table a test wrote (sweep tables, compare tables), read back by column name.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/csv.hpp"

namespace tpdnet::test {

struct CsvTable {
  std::vector<std::string> names;              // the header's
  std::vector<std::vector<std::string>> rows;  // the fields of each line after it

  bool has(const std::string& name) const { return std::find(names.begin(), names.end(), name) != names.end(); }
  std::size_t column(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw std::runtime_error("no column " + name);
    return static_cast<std::size_t>(it - names.begin());
  }
  double number(std::size_t row, const std::string& name) const { return std::stod(rows.at(row).at(column(name))); }
};

inline CsvTable read_csv_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  CsvTable table;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path.string() + ": empty");
  table.names = detail::split_csv_line(line);
  while (std::getline(in, line)) table.rows.push_back(detail::split_csv_line(line));
  return table;
}

}  // namespace tpdnet::test
