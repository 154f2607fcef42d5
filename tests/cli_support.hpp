// Shared helpers for the tests that run the tpdnet executable: run it, capture stdout, exit code.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>

#include "test_support.hpp"

namespace tpdnet::test {

struct Outcome {
  int exit_code = -1;  // -1: killed by a signal
  std::string out;     // stdout
};

// Runs `tpdnet ARGS` with stderr into `err_file`.
inline Outcome run_cli(const std::string& args, const std::filesystem::path& err_file) {
  const std::string cmd = std::string(TPDNET_EXE) + " " + args + " 2>" + err_file.string();
  Outcome o;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return o;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) o.out.append(buf.data(), n);
  const int status = pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace tpdnet::test
