// Private number formatting for messages and text output.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace tpdnet::detail {

// printf-style formatting of one number ("%.12g" for tables, "%.6g" for messages).
inline std::string format_number(double x, const char* format = "%.12g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

// "a, b, c": the names of an error message's "(known: ...)" list.
inline std::string join(const std::vector<std::string>& names, std::string_view separator = ", ") {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : std::string(separator)) + n;
  return out;
}

}  // namespace tpdnet::detail
