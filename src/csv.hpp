// Private line-oriented CSV reading with a required header; errors name the file and line.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "tpdnet/error.hpp"

namespace tpdnet::detail {

class CsvReader {
 public:
  explicit CsvReader(const std::filesystem::path& path);
  // Reads CSV text held in memory (an embedded file); `source_name` names it in messages.
  CsvReader(std::string text, const std::string& source_name);

  // Column index of `name` in the header, or -1.
  int column(const std::string& name) const;
  int required_column(const std::string& name) const;
  // Every header name must be one of `known`.
  void reject_unknown_columns(const std::vector<std::string>& known) const;

  // Reads the next data row into fields(); false at end of file. Blank lines and '#' lines are skipped.
  bool next();
  // The current row's fields, views into its text (valid until the next call of next()).
  const std::vector<std::string_view>& fields() const { return fields_; }
  double number(int column, const std::string& name) const;
  long long integer(int column, const std::string& name) const;
  std::string where() const { return source_ + ":" + std::to_string(line_number_); }

 private:
  void read_header();
  bool read_line(std::string& line);
  std::string source_;
  std::unique_ptr<std::istream> in_;
  std::vector<std::string> header_;
  std::vector<std::string_view> fields_;  // into line_
  std::string line_;                      // the current row's text (kept: its storage is re-used)
  long long line_number_ = 0;
};

std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace tpdnet::detail
