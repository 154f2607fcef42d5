// Private CSV reading (RFC 4180: quoted fields, doubled quotes, line breaks in quotes, CRLF, a BOM; plus
// '#' comment lines) with a required header, errors naming the file and line; and the writers' quoting.
#pragma once

#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "tpdnet/base/error.hpp"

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
  // Splits `record` into `out`; a record whose quoted field holds line breaks takes the next lines in.
  void split(std::string& record, std::vector<std::string_view>& out);
  std::string source_;
  std::unique_ptr<std::istream> in_;
  std::vector<std::string> header_;
  std::vector<std::string_view> fields_;  // into line_, or into storage_ for quoted fields
  std::deque<std::string> storage_;       // the current row's unquoted quoted fields
  std::string line_;                      // the current row's text (kept: its storage is re-used)
  long long line_number_ = 0;
};

std::vector<std::string> split_csv_line(const std::string& line);

// `value` as a CSV field: quoted (with its quotes doubled) when it holds a comma, a quote, a line break,
// a blank at either end or a leading '#'; as it is otherwise.
std::string csv_field(std::string_view value);

}  // namespace tpdnet::detail
