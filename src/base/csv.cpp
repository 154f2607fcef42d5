// CSV reading per RFC 4180 (quoted fields with doubled quotes, commas and line breaks inside quotes, CRLF,
// a UTF-8 byte-order mark), plus '#' comment lines and blanks around fields; and the writers' quoting.
#include "base/csv.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <deque>
#include <string_view>

#include "base/input_file.hpp"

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

// The fields of `line` into `out`, as views into it (a file's rows copy nothing). Returns false, with
// `out` incomplete, when a field opens with a quote: the record is then split by split_quoted_into. (One
// pass over the commas: a quote inside an unquoted field is an ordinary character, as Python's csv and
// pandas read it.)
bool split_into(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    const std::string_view field =
        trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (!field.empty() && field.front() == '"') return false;
    out.push_back(field);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return true;
}

// The fields of a record holding quotes: quoted fields unescaped into `storage` (a deque: its strings do
// not move as it grows, so the views stay valid), unquoted ones as views into `record`. Throws naming
// `where` for a quote inside an unquoted field or text after a closing quote.
// `where()` names the place, called only for an error (it builds a string).
template <class Where>
void split_quoted_into(std::string_view record, std::vector<std::string_view>& out, std::deque<std::string>& storage,
                       const Where& where) {
  out.clear();
  storage.clear();
  std::size_t i = 0;
  const std::size_t n = record.size();
  auto blank = [](char c) { return c == ' ' || c == '\t'; };
  while (true) {
    while (i < n && blank(record[i])) ++i;
    if (i < n && record[i] == '"') {
      std::string value;
      ++i;
      while (true) {
        if (i >= n) throw Error(where(), "unterminated quoted field");
        if (record[i] == '"') {
          if (i + 1 < n && record[i + 1] == '"') {
            value += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        value += record[i++];
      }
      while (i < n && blank(record[i])) ++i;
      if (i < n && record[i] != ',')
        throw Error(where(), "text after the closing quote of field " + std::to_string(out.size() + 1));
      storage.push_back(std::move(value));
      out.emplace_back(storage.back());
    } else {
      const std::size_t comma = record.find(',', i);
      out.push_back(trim(record.substr(i, comma == std::string_view::npos ? std::string_view::npos : comma - i)));
      i = comma == std::string_view::npos ? n : comma;
    }
    if (i >= n) break;
    ++i;  // the comma
    if (i >= n) {
      out.emplace_back();  // a trailing comma: an empty last field
      break;
    }
  }
}

// True while `text` ends inside a quoted field (one whose first character, after blanks, is a quote): a
// quote inside an unquoted field opens nothing.
bool quote_open(std::string_view text) {
  bool field_start = true, quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"')
          ++i;
        else
          quoted = false;
      }
    } else if (c == ',') {
      field_start = true;
    } else if (field_start && c == '"') {
      quoted = true;
      field_start = false;
    } else if (c != ' ' && c != '\t') {
      field_start = false;
    }
  }
  return quoted;
}

}  // namespace

std::string csv_field(std::string_view value) {
  const bool needs = value.find_first_of(",\"\r\n") != std::string_view::npos ||
                     (!value.empty() && (value.front() == ' ' || value.back() == ' ' || value.front() == '#'));
  if (!needs) return std::string(value);
  std::string out = "\"";
  for (const char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string_view> views;
  std::deque<std::string> storage;
  if (!split_into(line, views)) split_quoted_into(line, views, storage, [] { return std::string("CSV line"); });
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
  std::vector<std::string_view> views;
  split(line, views);
  header_.assign(views.begin(), views.end());
}

bool CsvReader::read_line(std::string& line) {
  while (std::getline(*in_, line)) {
    ++line_number_;
    if (line_number_ == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // a UTF-8 byte-order mark
    const std::string_view t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (t.size() != line.size()) line = std::string(t);
    return true;
  }
  if (in_->bad()) throw Error(where(), "read error");
  return false;
}

void CsvReader::split(std::string& record, std::vector<std::string_view>& out) {
  if (split_into(record, out)) return;  // the common case: views into the line, nothing copied
  // A field opens with a quote: it may hold line breaks, and the record go on over the next lines.
  const long long first = line_number_;
  std::string more;
  while (quote_open(record)) {
    if (!std::getline(*in_, more)) throw Error(source_ + ":" + std::to_string(first), "unterminated quoted field");
    ++line_number_;
    if (!more.empty() && more.back() == '\r') more.pop_back();
    record += '\n';
    record += more;
  }
  split_quoted_into(record, out, storage_, [this] { return where(); });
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
  split(line_, fields_);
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
