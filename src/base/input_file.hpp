// Private: opening an input file with a clear error when it is missing, a folder, or not a regular
// file (a device such as /dev/zero would otherwise be read without end).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "tpdnet/base/error.hpp"

namespace tpdnet::detail {

// Throws tpdnet::Error naming `path` and `what` ("scene file", "packing") unless it is a readable
// regular file.
inline void require_input_file(const std::filesystem::path& path, const std::string& what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw Error(path.string(), "cannot open: no such file (" + what + ")");
  if (std::filesystem::is_directory(status)) throw Error(path.string(), "is a folder, not a " + what);
  if (!std::filesystem::is_regular_file(status))
    throw Error(path.string(), "is not a regular file (a " + what + " is read whole)");
}

}  // namespace tpdnet::detail
