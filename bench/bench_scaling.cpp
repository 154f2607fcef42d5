// Cost of the whole steady pipeline against bed size: read the packing CSV, find contacts (forces from
// the overlaps by Hertz), assemble, solve, k_eff; 3-D beds of 1e4, 1e5, 1e6 and 2-D beds of 1e3 .. 1e5.
// Beds are jittered lattices with 5% of the sites removed at random (the DEM packer's 3-D bed takes
// minutes per 1e4 spheres, so it is not used beyond that size). Each bed runs in its own `tpdnet run`
// process so that its peak resident memory is its own (wait4's ru_maxrss).
//   ./build/bench/bench_scaling TPDNET_EXE [OUT_DIR] [MAX_3D]   writes OUT_DIR/scaling.csv and scaling.png
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "tpdnet/bed/packing.hpp"

namespace fs = std::filesystem;
using namespace tpdnet;

namespace {

constexpr double radius_m = 1e-3;

// A simple cubic (3-D) or square (2-D) lattice whose neighbours overlap by 0.1% of a radius, jittered by
// 0.02% so no two beds are alike, with 5% of the sites removed; written as CSV.
// `shuffled`: the rows in random order (as a DEM engine writes them), to measure what renumbering buys.
std::size_t write_bed(const fs::path& path, int dim, long target, unsigned seed, bool shuffled) {
  const int per_axis = static_cast<int>(std::ceil(std::pow(static_cast<double>(target) / 0.95, 1.0 / dim)));
  const double spacing = 2.0 * radius_m * (1.0 - 1e-3);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-2e-4 * radius_m, 2e-4 * radius_m), u(0.0, 1.0);
  Packing p;
  p.material_names = {"ss304"};
  for (int k = 0; k < (dim == 3 ? per_axis : 1); ++k)
    for (int j = 0; j < per_axis; ++j)
      for (int i = 0; i < per_axis; ++i) {
        if (u(rng) < 0.05) continue;
        p.particles.push_back(
            {{i * spacing + jitter(rng), j * spacing + jitter(rng), dim == 3 ? k * spacing + jitter(rng) : 0.0},
             radius_m,
             0});
      }
  if (shuffled) std::shuffle(p.particles.begin(), p.particles.end(), rng);
  write_packing_csv(p, path);
  return p.size();
}

struct Run {
  nlohmann::json result;
  double peak_rss_MB = 0.0;
  double wall_s = 0.0;
};

Run run_tpdnet(const std::string& exe, const fs::path& scene, const fs::path& json) {
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string s = scene.string(), j = json.string();
    execl(exe.c_str(), exe.c_str(), "run", s.c_str(), "--json", j.c_str(), "-q", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  Run r;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "bench_scaling: tpdnet failed on %s\n", scene.c_str());
    std::exit(1);
  }
  r.peak_rss_MB = static_cast<double>(usage.ru_maxrss) / 1024.0;
  std::ifstream in(json);
  r.result = nlohmann::json::parse(in);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_scaling TPDNET_EXE [OUT_DIR] [MAX_3D]\n");
    return 2;
  }
  const std::string exe = fs::absolute(argv[1]).string();
  const fs::path out = argc > 2 ? fs::path(argv[2]) : fs::path("out");
  const long max_3d = argc > 3 ? std::atol(argv[3]) : 1000000;
  fs::create_directories(out);
  const fs::path work = fs::temp_directory_path() / ("tpdnet-scaling-" + std::to_string(getpid()));
  fs::create_directories(work);

  std::ofstream csv(out / "scaling.csv");
  csv << "dimension,particles,solver,order,stage,seconds,peak_rss_MB\n";
  std::printf(
      "dim particles solver   order                  read   contacts  network  analyze  factor   solve    keff     "
      "total    wall   peak MB\n");
  struct Case {
    int dim;
    long n;
    std::string solver;
    bool shuffled = false;
    std::string ordering = "rcm";  // free-node numbering
    bool renumber = true;          // Morton order of the particles
  };
  std::vector<Case> cases;
  for (long n : {1000L, 10000L, 100000L}) cases.push_back({2, n, "auto"});
  for (long n : {10000L, 100000L, 1000000L})
    if (n <= max_3d) {
      cases.push_back({3, n, "auto"});
      if (n <= 100000) cases.push_back({3, n, n <= 10000 ? "amg" : "cholmod"});  // the other back end, for comparison
    }
  // Renumbering: the largest 3-D bed with its rows shuffled, solved with no renumbering at all, with RCM
  // of the matrix only, and with the particles Morton-ordered before the contact search (the default).
  const long big = std::min(max_3d, 1000000L);
  cases.push_back({3, big, "amg", true, "natural", false});
  cases.push_back({3, big, "amg", true, "rcm", false});
  cases.push_back({3, big, "amg", true, "rcm", true});
  for (const Case& c : cases) {
    const fs::path bed =
        work / ("bed" + std::to_string(c.dim) + "d_" + std::to_string(c.n) + (c.shuffled ? "_shuffled" : "") + ".csv");
    if (!fs::exists(bed)) write_bed(bed, c.dim, c.n, static_cast<unsigned>(c.n), c.shuffled);
    const std::string order =
        std::string(c.shuffled ? "shuffled" : "lattice") + (c.renumber ? "+morton" : "") + "+" + c.ordering;
    const fs::path scene = work / "scene.toml";
    std::ofstream(scene) << "[packing]\nsource = \"file\"\npath = \"" << bed.string()
                         << "\"\ncontact_tolerance = 1e-6\nrenumber = " << (c.renumber ? "true" : "false")
                         << "\n[conduction]\nmodel = \"vargas2002\"\n[boundary]\nkind = \"slab\"\naxis = \""
                         << (c.dim == 3 ? "z" : "y") << "\"\n[solve]\nsolver = \"" << c.solver << "\"\nordering = \""
                         << c.ordering << "\"\n";
    const Run r = run_tpdnet(exe, scene, work / "result.json");
    const auto& t = r.result["timings_s"];
    const std::string solver = r.result["solver"];
    const std::size_t particles = r.result["particles"];
    for (const char* stage : {"packing", "contacts", "network", "analyze", "factorize", "solve", "keff", "total"})
      csv << c.dim << "," << particles << "," << solver << "," << order << "," << stage << "," << t[stage].get<double>()
          << "," << r.peak_rss_MB << "\n";
    csv << c.dim << "," << particles << "," << solver << "," << order << ",process," << r.wall_s << "," << r.peak_rss_MB
        << "\n";
    csv.flush();
    std::printf("%dD  %9zu %-8s %-22s %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %7.3f %8.1f   k_eff %.6g\n",
                c.dim, particles, solver.c_str(), order.c_str(), t["packing"].get<double>(),
                t["contacts"].get<double>(), t["network"].get<double>(), t["analyze"].get<double>(),
                t["factorize"].get<double>(), t["solve"].get<double>(), t["keff"].get<double>(),
                t["total"].get<double>(), r.wall_s, r.peak_rss_MB, r.result["k_eff_W_per_mK"].get<double>());
  }
  csv.close();
  fs::remove_all(work);

  // Plot: total in-process time against N per dimension, log-log, with the growth exponent fitted
  // between the two largest sizes of each series.
  const fs::path gp = out / "scaling.gp";
  std::ofstream(gp)
      << "set datafile separator ','\nset terminal pngcairo size 900,600\nset output '"
      << (out / "scaling.png").string() << "'\nset logscale xy\nset grid\nset key top left\n"
      << "set xlabel 'particles N'\nset ylabel 'steady k_{eff} pipeline, wall time in the process (s)'\n"
      << "set title 'tpdnet steady pipeline (read CSV, contacts, assemble, solve, k_{eff}); 5%-vacant jittered "
         "lattices'\n"
      // the fit's log beside the plot, not fit.log in the working directory
      << "set fit logfile '" << (out / "scaling.fit.log").string() << "'\n"
      << "f2(x) = a2 * x**b2; a2 = 1e-6; b2 = 1\nf3(x) = a3 * x**b3; a3 = 1e-6; b3 = 1\n"
      << "fit [50000:*] f3(x) '" << (out / "scaling.csv").string()
      << "' using ($1 == 3 && strcol(5) eq 'total' && strcol(4) eq 'lattice+morton+rcm' && strcol(3) eq 'amg' ? $2 : "
         "1/0):6 via a3, b3\n"
      << "fit [5000:*] f2(x) '" << (out / "scaling.csv").string()
      << "' using ($1 == 2 && strcol(5) eq 'total' && strcol(4) eq 'lattice+morton+rcm' ? $2 : 1/0):6 via a2, b2\n"
      << "plot '" << (out / "scaling.csv").string()
      << "' using ($1 == 3 && strcol(5) eq 'total' && strcol(4) eq 'lattice+morton+rcm' && strcol(3) eq 'amg' ? $2 : "
         "1/0):6 with linespoints pt 7 "
         "title '3-D, AMG-PCG', '' using ($1 == 3 && strcol(5) eq 'total' && strcol(4) eq 'lattice+morton+rcm' && "
         "strcol(3) eq 'cholmod' ? $2 : 1/0):6 "
         "with points pt 5 ps 1.5 title '3-D, CHOLMOD', '' using ($1 == 2 && strcol(5) eq 'total' && strcol(4) eq "
         "'lattice+morton+rcm' ? $2 : 1/0):6 "
         "with linespoints pt 9 title '2-D, CHOLMOD', f3(x) title sprintf('3-D fit: N^{%.2f}', b3) dt 2, "
         "f2(x) title sprintf('2-D fit: N^{%.2f}', b2) dt 3\n";
  const std::string cmd = "gnuplot " + gp.string() + " 2>" + (out / "scaling.gnuplot.log").string();
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "bench_scaling: gnuplot failed (see scaling.gnuplot.log)\n");
  std::printf("wrote %s and %s\n", (out / "scaling.csv").c_str(), (out / "scaling.png").c_str());
}
