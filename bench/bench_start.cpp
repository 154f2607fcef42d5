// Fresh-process latency (issue 17): `tpdnet` started anew for each run, as a user's script would, on
// the 1e4 simple cubic steel lattice with every steady back end, the shipped 3-D DEM bed and the
// embedded 2-D default; median wall time of N runs, and each as a ratio to the 1e4 lattice's automatic
// choice, all in one run. Where LIGGGHTS was found at configure time, the same lattice is also stepped
// to steady state by LIGGGHTS' explicit heat/gran/conduction (M runs, each between N tpdnet runs of the
// lattice for the speed-up; its heat flow is checked against tpdnet's).
//   bench_start [N = 10] [M = 1]
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/physics/hertz.hpp"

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

double median_s(const std::vector<std::string>& args, int runs, bool warm = true) {
  if (warm) run_once(args);  // warm the page cache
  std::vector<double> t;
  for (int k = 0; k < runs; ++k) {
    const double s = run_once(args);
    if (s < 0.0) return -1.0;
    t.push_back(s);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// The number after `key` in `text` (the first occurrence), if there is one.
std::optional<double> number_after(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) return std::nullopt;
  std::istringstream in(text.substr(at + key.size()));
  double value = 0.0;
  if (!(in >> value)) return std::nullopt;
  return value;
}

// The 1e4 lattice as LIGGGHTS sees it. LIGGGHTS' contact conductance is 4 k_i k_j/(k_i + k_j) sqrt(A),
// A = pi a_o^2 the circle where the spheres' surfaces intersect (tpdnet's "liggghts" model), and tpdnet's
// default (vargas2002) is 2 k a with a the Hertz radius at the lattice's contact force: the spacing that
// makes a_o = a / sqrt(pi) gives the two codes the same network.
struct LiggghtsBed {
  double spacing_m = 0.0;
  double dt_s = 0.0;  // 0.9 of the explicit update's stability bound m c / (6 H) (six contacts a sphere)
};

LiggghtsBed write_liggghts_lattice(const std::filesystem::path& path, const tpdnet::Solid& steel, int nx, int ny,
                                   int nz, double radius_m, double force_N) {
  using namespace tpdnet::hertz;
  const double modulus_Pa =
      effective_modulus_Pa(steel.youngs_modulus_Pa, steel.poisson_ratio, steel.youngs_modulus_Pa, steel.poisson_ratio);
  const double a_m = contact_radius_m(force_N, effective_radius_m(radius_m, radius_m), modulus_Pa);
  LiggghtsBed bed;
  bed.spacing_m = 2.0 * std::sqrt(radius_m * radius_m - a_m * a_m / std::numbers::pi);
  const double heat_capacity_J_per_K =
      steel.density_kg_per_m3 * 4.0 / 3.0 * std::numbers::pi * std::pow(radius_m, 3) * steel.heat_capacity_J_per_kgK;
  bed.dt_s = 0.9 * heat_capacity_J_per_K / (6.0 * 2.0 * steel.conductivity_W_per_mK * a_m);
  std::ofstream out(path);
  out.precision(17);
  const auto extent = [&](int n) { return 2.0 * radius_m + (n - 1) * bed.spacing_m; };
  out << "tpdnet bench_start: " << nx << " x " << ny << " x " << nz << " simple cubic lattice\n\n"
      << nx * ny * nz << " atoms\n3 atom types\n\n0 " << extent(nx) << " xlo xhi\n0 " << extent(ny) << " ylo yhi\n0 "
      << extent(nz) << " zlo zhi\n\nAtoms\n\n";
  int id = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int type = k == 0 ? 2 : k == nz - 1 ? 3 : 1;  // hot layer, cold layer, free
        out << ++id << ' ' << type << ' ' << 2.0 * radius_m << ' ' << steel.density_kg_per_m3 << ' '
            << radius_m + i * bed.spacing_m << ' ' << radius_m + j * bed.spacing_m << ' '
            << radius_m + k * bed.spacing_m << '\n';
      }
  return bed;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
  const int liggghts_runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 1;
  const std::string exe = TPDNET_EXE;
  const auto dir = std::filesystem::temp_directory_path() / ("tpdnet_bench_start_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string lattice =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [22, 22, 21]\nradius_m = 2.5e-3\n"
      "contact_force_N = 3.7\n[solid]\nmaterial = \"ss304\"\n[conduction]\nmodel = \"vargas2002\"\n"
      "[boundary]\nkind = \"slab\"\naxis = \"z\"\n";  // the solvers' bench: the seed's model, as before auto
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
  const std::string liggghts = TPDNET_LIGGGHTS;
  if (!liggghts.empty() && first > 0.0) {
    // The same lattice stepped to steady state by LIGGGHTS, stopped as tpdnet's explicit mode stops
    // (|Q_hot + Q_cold| <= 1e-4 |Q_hot|, tested every 50 steps), from a uniform start at the cold temperature.
    const auto steel = tpdnet::MaterialLibrary::builtin().solid("ss304");
    const LiggghtsBed bed = write_liggghts_lattice(dir / "lattice.data", steel, 22, 22, 21, 2.5e-3, 3.7);
    const auto screen = dir / "liggghts_screen.txt";
    auto var = [](const std::string& name, const std::string& value) {
      return std::vector<std::string>{"-var", name, value};
    };
    std::vector<std::string> args{
        liggghts,       "-in",  std::string(TPDNET_SOURCE_DIR) + "/bench/liggghts/lattice_to_steady.in",
        "-log",         "none", "-screen",
        screen.string()};
    auto digits = [](double x) {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", x);
      return std::string(text);
    };
    for (const auto& v : {var("bed", (dir / "lattice.data").string()), var("dt", digits(bed.dt_s)), var("tol", "1e-4"),
                          var("chunk", "50"), var("k", digits(steel.conductivity_W_per_mK)),
                          var("c", digits(steel.heat_capacity_J_per_kgK)), var("E", digits(steel.youngs_modulus_Pa)),
                          var("nu", digits(steel.poisson_ratio))})
      args.insert(args.end(), v.begin(), v.end());
    // The machine's speed drifts by tens of percent over minutes: every LIGGGHTS run is bracketed by N
    // tpdnet runs of the lattice (before and after), and the speed-up is LIGGGHTS over that median.
    const std::vector<std::string> tpdnet_run = cases.front().args;
    std::vector<double> liggghts_s, speedups;
    for (int k = 0; k < liggghts_runs; ++k) {
      std::vector<double> around;
      for (int m = 0; m < runs; ++m) around.push_back(run_once(tpdnet_run));
      const double s = run_once(args);
      for (int m = 0; m < runs; ++m) around.push_back(run_once(tpdnet_run));
      if (s < 0.0 || *std::min_element(around.begin(), around.end()) < 0.0) break;
      std::sort(around.begin(), around.end());
      liggghts_s.push_back(s);
      speedups.push_back(s / around[around.size() / 2]);
    }
    const std::string text = read_text(screen);
    const auto steps = number_after(text, "TPDNET_STEADY steps");
    const auto hot_W = number_after(text, "hot_W");
    if (static_cast<int>(liggghts_s.size()) < liggghts_runs || !steps || !hot_W) {
      std::printf("LIGGGHTS to steady state,failed,\n");
    } else {
      std::sort(liggghts_s.begin(), liggghts_s.end());
      std::sort(speedups.begin(), speedups.end());
      const double s = liggghts_s[liggghts_s.size() / 2];
      std::printf("LIGGGHTS 3.8 to steady state (%.0f steps of %.4g s),%.1f,%.2f\n", *steps, bed.dt_s, 1e3 * s,
                  s / first);
      // tpdnet's heat flow on the same bed, for the cross-check.
      const auto json = dir / "auto.json";
      run_once({exe, "run", "-q", "--json", json.string(), (dir / "auto.toml").string()});
      const auto tpdnet_W = number_after(read_text(json), "\"heat_flow_W\":");
      if (tpdnet_W)
        std::printf("# heat flow: LIGGGHTS %.7g W, tpdnet %.7g W (relative difference %.2g)\n", -*hot_W, *tpdnet_W,
                    std::abs(-*hot_W - *tpdnet_W) / *tpdnet_W);
      std::printf(
          "# tpdnet on the 1e4 lattice against LIGGGHTS, each LIGGGHTS run over the median of the %d tpdnet "
          "runs around it: %.0fx faster (median of %d; %.0fx to %.0fx)\n",
          2 * runs, speedups[speedups.size() / 2], liggghts_runs, speedups.front(), speedups.back());
    }
  }
  std::filesystem::remove_all(dir);
  return 0;
}
