// Private helpers for reading validated values out of toml11 tables with errors that name the file,
// line and key (used by the scene and material readers).
#pragma once

#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>
#include <toml.hpp>
#include <vector>

#include "base/format.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet::detail {

// "file:line: [table] key"
inline std::string where(const toml::value& v, const std::string& table, const std::string& key) {
  const auto loc = v.location();
  std::string place = loc.file_name();
  if (loc.line() > 0)
    place.append(":").append(std::to_string(loc.line()));  // not ":" + ...: GCC 12's -Wrestrict false positive
  std::string name = table.empty() ? key : "[" + table + "] " + key;
  return place + ": " + name;
}

// A view of one TOML table with its dotted name, for error messages.
class TableView {
 public:
  // `located`: the values carry their file and line (false for a table built in memory, whose places
  // name `file` alone).
  TableView(const toml::value& table, std::string name, std::string file, bool located = true)
      : table_(table), name_(std::move(name)), file_(std::move(file)), located_(located) {}

  const std::string& name() const { return name_; }
  const toml::value& table() const { return table_; }
  bool has(const std::string& key) const { return table_.contains(key); }
  const toml::value& raw(const std::string& key) const { return table_.at(key); }

  std::string place(const std::string& key) const {
    if (located_ && has(key)) return where(raw(key), name_, key);
    return file_ + ": " + (name_.empty() ? key : "[" + name_ + "] " + key);
  }

  // Every key present must be in `known`; a typo is an error, not a silent default.
  void reject_unknown_keys(std::initializer_list<const char*> known) const {
    for (const auto& [key, value] : table_.as_table()) {
      bool ok = false;
      for (const char* k : known) ok = ok || key == k;
      if (!ok) {
        std::string list;
        for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
        throw Error(where(value, name_, key), "unknown key (known keys: " + list + ")");
      }
    }
  }

  std::optional<TableView> subtable(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    const auto& v = raw(key);
    if (!v.is_table()) throw Error(place(key), "expected a table");
    return TableView(v, name_.empty() ? key : name_ + "." + key, file_, located_);
  }

  std::optional<double> number(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    const auto& v = raw(key);
    double x = 0.0;
    if (v.is_floating()) {
      x = v.as_floating();
    } else if (v.is_integer()) {
      x = static_cast<double>(v.as_integer());
    } else {
      throw Error(place(key), "expected a number, got " + type_name(v));
    }
    if (!std::isfinite(x)) throw Error(place(key), "must be a finite number, got " + std::to_string(x));
    return x;
  }
  double required_number(const std::string& key) const {
    auto x = number(key);
    if (!x) throw Error(place(key), "missing required key");
    return *x;
  }
  std::optional<double> positive_number(const std::string& key) const {
    auto x = number(key);
    if (x && !(*x > 0.0)) throw Error(place(key), "must be positive, got " + format(*x));
    return x;
  }
  std::optional<double> non_negative_number(const std::string& key) const {
    auto x = number(key);
    if (x && !(*x >= 0.0)) throw Error(place(key), "must not be negative, got " + format(*x));
    return x;
  }

  bool required_boolean(const std::string& key) const {
    const auto& v = raw(key);
    if (!v.is_boolean()) throw Error(place(key), "expected true or false, got " + type_name(v));
    return v.as_boolean();
  }

  // An integer in [lo, hi].
  std::optional<long long> integer(const std::string& key, long long lo, long long hi) const {
    if (!has(key)) return std::nullopt;
    const auto& v = raw(key);
    const std::string range =
        std::string("[").append(std::to_string(lo)).append(", ").append(std::to_string(hi)).append("]");
    if (v.is_floating()) {
      // 1e7 reads as a float in TOML; a whole number within the range is accepted as the integer it is.
      const double d = v.as_floating();
      if (!(d == std::floor(d))) throw Error(place(key), "expected an integer, got " + format(d));
      if (!(d >= static_cast<double>(lo) && d <= static_cast<double>(hi)))
        throw Error(place(key), "must lie in " + range + ", got " + format(d));
      return static_cast<long long>(d);
    }
    if (!v.is_integer()) throw Error(place(key), "expected an integer, got " + type_name(v));
    const long long x = v.as_integer();
    if (x < lo || x > hi) throw Error(place(key), "must lie in " + range + ", got " + std::to_string(x));
    return x;
  }

  std::optional<std::string> string(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    const auto& v = raw(key);
    if (!v.is_string()) throw Error(place(key), "expected a string, got " + type_name(v));
    return v.as_string().str;
  }
  std::string required_string(const std::string& key) const {
    auto s = string(key);
    if (!s) throw Error(place(key), "missing required key");
    return *s;
  }

  std::optional<std::vector<long long>> integer_array(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    const auto& v = raw(key);
    if (!v.is_array()) throw Error(place(key), "expected an array of integers, got " + type_name(v));
    std::vector<long long> out;
    for (const auto& e : v.as_array()) {
      if (!e.is_integer()) throw Error(place(key), "expected an array of integers, found " + type_name(e));
      out.push_back(e.as_integer());
    }
    return out;
  }

  static std::string format(double x) { return format_number(x, "%.6g"); }

 private:
  static std::string type_name(const toml::value& v) {
    std::ostringstream os;
    os << v.type();
    return os.str();
  }

  const toml::value& table_;
  std::string name_;
  std::string file_;
  bool located_ = true;
};

// Parses TOML text; syntax errors become tpdnet::Error with toml11's located message.
inline toml::value parse_toml(std::string_view text, const std::string& source_name) {
  std::istringstream is{std::string(text)};
  try {
    return toml::parse(is, source_name);
  } catch (const toml::syntax_error& e) {
    throw Error(source_name, std::string("TOML syntax error\n") + e.what());
  }
}

}  // namespace tpdnet::detail
