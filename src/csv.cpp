// Line-oriented CSV reading (no quoting: the formats tpdnet reads hold numbers and plain names).
#include "csv.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <string_view>

#include "input_file.hpp"

namespace tpdnet::detail {

namespace {
// Without spaces, tabs and carriage returns at either end (a loop: find_first_not_of searches the set
// for every character, the largest cost of reading a packing file).
std::string_view trim(std::string_view s) {
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  std::size_t b = 0, e = s.size();
  while (b < e && blank(s[b])) ++b;
  while (e > b && blank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

// The fields of `line` into `out`, as views into it (a file's rows copy nothing).
void split_into(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}
}  // namespace

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string_view> views;
  split_into(line, views);
  return {views.begin(), views.end()};
}

CsvReader::CsvReader(const std::filesystem::path& path)
    : source_(path.string()),
      in_((detail::require_input_file(path, "CSV file"), std::make_unique<std::ifstream>(path))) {
  if (!*in_) throw Error(source_, "cannot open file for reading");
  read_header();
}

CsvReader::CsvReader(std::string text, const std::string& source_name)
    : source_(source_name), in_(std::make_unique<std::istringstream>(std::move(text))) {
  read_header();
}

void CsvReader::read_header() {
  std::string line;
  if (!read_line(line)) throw Error(source_, "empty file: a header line is required");
  header_ = split_csv_line(line);
}

bool CsvReader::read_line(std::string& line) {
  while (std::getline(*in_, line)) {
    ++line_number_;
    const std::string_view t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (t.size() != line.size()) line = std::string(t);
    return true;
  }
  if (in_->bad()) throw Error(where(), "read error");
  return false;
}

int CsvReader::column(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  return it == header_.end() ? -1 : static_cast<int>(it - header_.begin());
}

int CsvReader::required_column(const std::string& name) const {
  const int c = column(name);
  if (c < 0) {
    std::string have;
    for (const auto& h : header_) have += (have.empty() ? "" : ",") + h;
    throw Error(source_ + ":1", "header lacks the column \"" + name + "\" (header is \"" + have + "\")");
  }
  return c;
}

void CsvReader::reject_unknown_columns(const std::vector<std::string>& known) const {
  for (const auto& h : header_) {
    if (std::find(known.begin(), known.end(), h) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ",") + k;
      throw Error(source_ + ":1", "unknown column \"" + h + "\" (expected " + list + ")");
    }
  }
}

bool CsvReader::next() {
  if (!read_line(line_)) return false;
  split_into(line_, fields_);
  if (fields_.size() != header_.size())
    throw Error(where(), "expected " + std::to_string(header_.size()) + " fields as in the header, found " +
                             std::to_string(fields_.size()));
  return true;
}

double CsvReader::number(int column, const std::string& name) const {
  const std::string_view f = fields_.at(static_cast<std::size_t>(column));
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), x);
  if (ec != std::errc() || ptr != f.data() + f.size() || f.empty()) {
    // from_chars rejects "nan"/"inf" spellings only in some forms; name the field either way.
    throw Error(where(), name + " = \"" + std::string(f) + "\" is not a number");
  }
  return x;
}

long long CsvReader::integer(int column, const std::string& name) const {
  const std::string_view f = fields_.at(static_cast<std::size_t>(column));
  long long x = 0;
  const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), x);
  if (ec != std::errc() || ptr != f.data() + f.size() || f.empty())
    throw Error(where(), name + " = \"" + std::string(f) + "\" is not an integer");
  return x;
}

}  // namespace tpdnet::detail
