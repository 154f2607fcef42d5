// Fresh-process latency (issue 17): `tpdnet` started anew for each run, as a user's script would, on
// the 1e4 simple cubic steel lattice with every steady back end, the shipped 3-D DEM bed and the
// embedded 2-D default; median wall time of N runs, and each as a ratio to the 1e4 lattice's automatic
// choice, all in one run.
//   bench_start [N = 10]
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

// Wall seconds of one run of `args` (stdout and stderr to /dev/null); negative when it failed.
double run_once(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) return -1.0;
  int status = 0;
  waitpid(pid, &status, 0);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? s : -1.0;
}

double median_s(const std::vector<std::string>& args, int runs) {
  run_once(args);  // warm the page cache
  std::vector<double> t;
  for (int k = 0; k < runs; ++k) {
    const double s = run_once(args);
    if (s < 0.0) return -1.0;
    t.push_back(s);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
  const std::string exe = TPDNET_EXE;
  const auto dir = std::filesystem::temp_directory_path() / ("tpdnet_bench_start_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string lattice =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [22, 22, 21]\nradius_m = 2.5e-3\n"
      "contact_force_N = 3.7\n[solid]\nmaterial = \"ss304\"\n[boundary]\nkind = \"slab\"\naxis = \"z\"\n";
  auto scene = [&](const std::string& name, const std::string& text) {
    const auto path = dir / name;
    std::ofstream(path) << text;
    return path.string();
  };
  struct Case {
    std::string label;
    std::vector<std::string> args;
  };
  const std::vector<Case> cases{
      {"1e4 sc lattice, solver auto", {exe, "run", "-q", scene("auto.toml", lattice)}},
      {"1e4 sc lattice, pcg-ic", {exe, "run", "-q", scene("pcg.toml", lattice + "[solve]\nsolver = \"pcg-ic\"\n")}},
      {"1e4 sc lattice, amg (MPI)", {exe, "run", "-q", scene("amg.toml", lattice + "[solve]\nsolver = \"amg\"\n")}},
      {"1e4 sc lattice, cholmod",
       {exe, "run", "-q", scene("cholmod.toml", lattice + "[solve]\nsolver = \"cholmod\"\n")}},
      {"3-D DEM bed in air (shipped)",
       {exe, "run", "-q", std::string(TPDNET_SOURCE_DIR) + "/data/scenes/coaxial3d_ss304_10kg_air.toml"}},
      {"2-D default scene (embedded)", {exe, "run", "-q"}},
      {"tpdnet --help", {exe, "--help"}},
  };
  std::printf("case,median_ms,ratio_to_first\n");
  double first = 0.0;
  for (const auto& c : cases) {
    const double s = median_s(c.args, runs);
    if (s < 0.0) {
      std::printf("%s,failed,\n", c.label.c_str());
      continue;
    }
    if (first == 0.0) first = s;
    std::printf("%s,%.1f,%.2f\n", c.label.c_str(), 1e3 * s, s / first);
  }
  std::filesystem::remove_all(dir);
  return 0;
}
