// Work-precision of the transient modes: wall time against error at a fixed end time for CVODE
// (rtol 1e-3 .. 1e-10), the explicit TPD update (both forms, several dt), and the steady solve against
// explicit stepping to steady state. Beds: the seed-sized 2-D hex bed, a 3-D simple cubic lattice of
// 10 648 spheres (mild: one conductance), and the same lattice with 10% of its contacts made 1000x and
// 1e6 x more conductive (stand-ins for liquid bridges on part of the contacts: stiff, stiffer).
//   ./build/bench/bench_transient [OUT_PREFIX [BED]]   -> OUT_PREFIX.csv, OUT_PREFIX_<bed>.png (default
//   out/work_precision)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "solvers/solver_rule.hpp"  // the library's own rule, to time the back end a run would take
#include "tpdnet/run/run.hpp"
#include "tpdnet/solvers/explicit.hpp"
#include "tpdnet/solvers/steady.hpp"
#include "tpdnet/solvers/transient.hpp"

using namespace tpdnet;

namespace {

constexpr double kExplicitStepBudget = 3e6;  // explicit runs longer than this are timed briefly and extrapolated

struct Bed {
  std::string name;
  Network network;
  bool two_d = false;
};

Network network_of(const std::string& toml) {
  const Scene scene = parse_scene(toml, "bench", ".");
  return run_scene(scene, MaterialLibrary::builtin()).network;
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double max_error(const std::vector<double>& a, const std::vector<double>& b, double dT) {
  double e = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e / dT;
}

struct Row {
  std::string bed, method;
  double parameter, wall_s, error;
  long steps;
};

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines appear as they are printed
  const std::string prefix = argc > 1 ? argv[1] : "out/work_precision";
  std::filesystem::create_directories(std::filesystem::path(prefix).parent_path().empty()
                                          ? std::filesystem::path(".")
                                          : std::filesystem::path(prefix).parent_path());
  const std::string air = "[fluid]\ngas = \"air\"\npressure_Pa = 101325\n";
  std::vector<Bed> beds;
  beds.push_back({"hex2d-1152",
                  network_of("[packing]\nsource = \"lattice\"\nlattice = \"hex2d\"\ncells = [32, 36]\n"
                             "radius_m = 3e-3\ncontact_force_N = 3.0\n" +
                             air + "[boundary]\nkind = \"slab\"\naxis = \"y\"\n"),
                  true});
  const std::string sc =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [22, 22, 22]\nradius_m = 3e-3\n"
      "contact_force_N = 3.0\n" +
      air + "[conduction]\nmodel = \"vargas2002\"\n[boundary]\nkind = \"slab\"\naxis = \"z\"\n";
  beds.push_back({"sc3d-10648", network_of(sc), false});
  Network stiff = network_of(sc);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (auto& e : stiff.edges)
    if (u(rng) < 0.1) e.H.liquid_W_per_K = 999.0 * e.H.total_W_per_K();
  beds.push_back({"sc3d-10648-bridged", stiff, false});
  // Conductances spanning 1e6 (issue 17; the seed's fig. 7 puts liquid bridges of H_l >> H_c on part of a
  // steel bed): 10% of the contacts 1e6 times more conductive.
  Network stiffer = network_of(sc);
  std::mt19937 rng6(1);
  for (auto& e : stiffer.edges)
    if (u(rng6) < 0.1) e.H.liquid_W_per_K = (1e6 - 1.0) * e.H.total_W_per_K();
  beds.push_back({"sc3d-10648-bridged-1e6", stiffer, false});

  // A second argument runs that bed only.
  if (argc > 2) std::erase_if(beds, [&](const Bed& b) { return b.name != argv[2]; });
  std::vector<Row> rows;
  for (const Bed& bed : beds) {
    const Network& net = bed.network;
    const double dT = net.hot_K - net.cold_K;
    // End time: when a tight reference run takes in 90% of the steady heat flow at the cold set.
    auto t0 = std::chrono::steady_clock::now();
    // The steady back end a run of this bed gets (the solver rule), analysis and factorization included.
    const std::string solver = choose_steady_solver("auto", bed.two_d ? 2 : 3, net.free_count(), 1).solver;
    const SteadySolution steady = solve_steady(net, solver);
    const double steady_s = seconds(t0);
    double q_ss = 0.0;
    for (const auto& e : net.edges)
      if ((net.role[e.i] == NodeRole::cold) != (net.role[e.j] == NodeRole::cold))
        q_ss += e.H.total_W_per_K() * std::abs(steady.rise_K[e.i] - steady.rise_K[e.j]);
    CvodeOptions ref;
    ref.rtol = 1e-12;
    ref.atol_K = 1e-12;
    ref.two_dimensional = bed.two_d;
    TimeSpan probe;
    probe.until_steady = true;
    probe.steady_tol = 1e-3;
    probe.t_end_s = 1e9;
    const TransientResult scout =
        integrate_cvode(net, probe, CvodeOptions{1e-6, 1e-8, 1000000, TransientLinearSolver::automatic, bed.two_d});
    double t_end = scout.t_final_s;
    for (const auto& h : scout.history)
      if (-h.cold_W >= 0.9 * q_ss) {
        t_end = h.t_s;
        break;
      }
    TimeSpan span;
    span.t_end_s = t_end;
    span.output_times_s = {t_end};
    const TransientResult reference = integrate_cvode(net, span, ref);
    const std::vector<double> truth = reference.snapshots.back();
    std::printf("%s: %zu nodes, t_end %.4g s, reference %ld CVODE steps\n", bed.name.c_str(), net.node_count(), t_end,
                reference.steps);

    for (double rtol : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10}) {
      CvodeOptions o;
      o.rtol = rtol;
      o.atol_K = rtol * dT * 1e-2;
      o.two_dimensional = bed.two_d;
      t0 = std::chrono::steady_clock::now();
      const TransientResult r = integrate_cvode(net, span, o);
      rows.push_back({bed.name, r.method, rtol, seconds(t0), max_error(r.snapshots.back(), truth, dT), r.steps});
    }
    for (ExplicitForm form : {ExplicitForm::exponential, ExplicitForm::linear}) {
      const double bound = explicit_stable_dt_s(net, form);
      for (double f : {0.9, 0.45, 0.2, 0.1}) {
        // the last output snapshot is taken at the step nearest t_end; take a dt that divides t_end
        const double steps = std::ceil(t_end / (f * bound));
        ExplicitOptions o;
        o.form = form;
        o.dt_s = t_end / steps;
        o.max_steps = 100000000;
        ExplicitReport rep;
        if (steps > kExplicitStepBudget) {
          // Too many steps to run here: time a short stretch and extrapolate the wall time (error not measured).
          TimeSpan part;
          part.t_end_s = 20000.0 * *o.dt_s;
          t0 = std::chrono::steady_clock::now();
          integrate_explicit(net, part, o, rep);
          const double per_step = seconds(t0) / 20000.0;
          rows.push_back({bed.name,
                          to_string(form) == "linear" ? "explicit-linear-estimated" : "explicit-exponential-estimated",
                          *o.dt_s, per_step * steps, NAN, static_cast<long>(steps)});
          continue;
        }
        t0 = std::chrono::steady_clock::now();
        const TransientResult r = integrate_explicit(net, span, o, rep);
        rows.push_back({bed.name, r.method, *o.dt_s, seconds(t0), max_error(r.final_rise_K, truth, dT), r.steps});
      }
    }
    // Steady solve against explicit stepping (linear form, 0.9 of its bound) to steady state.
    ExplicitOptions o;
    o.form = ExplicitForm::linear;
    o.max_steps = 100000000;
    TimeSpan to_steady;
    to_steady.until_steady = true;
    to_steady.steady_tol = 1e-6;
    to_steady.t_end_s = 1e12;
    ExplicitReport rep;
    rows.push_back({bed.name, "steady-" + solver, 0.0, steady_s, 0.0, 1});
    // Steps to steady state scale like t_steady / dt; run them when affordable, else extrapolate from
    // the time per step (the same per-step cost as above).
    const double dt_lin = 0.9 * explicit_stable_dt_s(net, ExplicitForm::linear);
    const double steps_to_steady = std::ceil(scout.t_final_s / dt_lin);
    if (steps_to_steady <= kExplicitStepBudget) {
      t0 = std::chrono::steady_clock::now();
      const TransientResult x = integrate_explicit(net, to_steady, o, rep);
      const double x_s = seconds(t0);
      rows.push_back({bed.name, "explicit-linear-to-steady", rep.dt_s, x_s,
                      max_error(x.final_rise_K, steady.rise_K, dT), x.steps});
      std::printf("  steady solve %.4g s; explicit to steady %.4g s (%ld steps): %.0fx\n", steady_s, x_s, x.steps,
                  x_s / steady_s);
    } else {
      TimeSpan part;
      part.t_end_s = 20000.0 * dt_lin;
      o.dt_s = dt_lin;
      t0 = std::chrono::steady_clock::now();
      integrate_explicit(net, part, o, rep);
      const double x_s = seconds(t0) / 20000.0 * steps_to_steady;
      rows.push_back(
          {bed.name, "explicit-linear-to-steady-estimated", dt_lin, x_s, NAN, static_cast<long>(steps_to_steady)});
      std::printf("  steady solve %.4g s; explicit to steady estimated %.4g s (%.3g steps): %.0fx\n", steady_s, x_s,
                  steps_to_steady, x_s / steady_s);
    }
  }

  {
    std::ofstream csv(prefix + ".csv");
    csv << "bed,method,parameter,wall_s,max_error_over_dT,steps\n";
    for (const Row& r : rows)
      csv << r.bed << ',' << r.method << ',' << r.parameter << ',' << r.wall_s << ',' << r.error << ',' << r.steps
          << '\n';
  }
  // Speed-up of CVODE over explicit stepping at equal error: the cheapest measured explicit run (either
  // form) at least as accurate; failing that, the most accurate one extrapolated with the first-order
  // law (time ~ 1/dt ~ 1/error).
  for (const Bed& bed : beds) {
    for (const Row& r : rows) {
      if (r.bed != bed.name || r.method.rfind("cvode", 0) != 0) continue;
      const Row* cheapest = nullptr;
      const Row* most_accurate = nullptr;
      for (const Row& x : rows) {
        if (x.bed != bed.name || x.method.rfind("explicit-", 0) != 0 || !std::isfinite(x.error) ||
            x.method.find("steady") != std::string::npos)
          continue;
        if (x.error <= r.error && (!cheapest || x.wall_s < cheapest->wall_s)) cheapest = &x;
        if (!most_accurate || x.error < most_accurate->error) most_accurate = &x;
      }
      if (!most_accurate) {
        // No explicit run was short enough to measure its error: the cheapest explicit run that is
        // stable at all (extrapolated from a timed stretch) bounds its cost at any error from below.
        const Row* fastest = nullptr;
        for (const Row& x : rows)
          if (x.bed == bed.name && x.method.find("estimated") != std::string::npos &&
              x.method.find("steady") == std::string::npos && (!fastest || x.wall_s < fastest->wall_s))
            fastest = &x;
        if (fastest)
          std::printf("  %s rtol %.0e: error %.2e in %.3g s; %s %.3g s (%ld steps, at any error): >= %.0fx\n",
                      bed.name.c_str(), r.parameter, r.error, r.wall_s, fastest->method.c_str(), fastest->wall_s,
                      fastest->steps, fastest->wall_s / r.wall_s);
        continue;
      }
      const bool measured = cheapest != nullptr;
      const Row& x = measured ? *cheapest : *most_accurate;
      const double explicit_time = measured ? x.wall_s : x.wall_s * x.error / r.error;
      std::printf("  %s rtol %.0e: error %.2e in %.3g s; %s %s %.3g s: %.1fx\n", bed.name.c_str(), r.parameter, r.error,
                  r.wall_s, x.method.c_str(), measured ? "(measured)" : "(extrapolated)", explicit_time,
                  explicit_time / r.wall_s);
    }
  }
  // Plots: one PNG per bed, wall time against error, log-log; runs whose error was not measured are left out.
  const std::vector<std::pair<std::string, std::string>> series{
      {"cvode-bdf/klu", "CVODE BDF + KLU"},
      {"cvode-bdf/gmres-cholmod", "CVODE BDF + GMRES/Cholesky"},
      {"explicit-exponential", "explicit TPD, exponential (seed eq. 5)"},
      {"explicit-linear", "explicit TPD, linear"}};
  for (const Bed& bed : beds) {
    const std::string data = prefix + "_" + bed.name + ".dat";
    std::ofstream d(data);
    std::string plot;
    int index = 0;
    for (const auto& [method, title] : series) {
      std::vector<const Row*> pts;
      for (const Row& r : rows)
        if (r.bed == bed.name && r.method == method && std::isfinite(r.error)) pts.push_back(&r);
      if (pts.empty()) continue;
      for (const Row* r : pts) d << std::max(r->error, 1e-16) << ' ' << r->wall_s << '\n';
      d << "\n\n";
      const int point_type = 7 + 2 * index;
      plot += std::string(plot.empty() ? "plot '" + data + "'" : ", ''") + " index " + std::to_string(index) +
              " with linespoints lw 2 pt " + std::to_string(point_type) + " title '" + title + "'";
      ++index;
    }
    d.close();
    std::ofstream gp(prefix + "_" + bed.name + ".gp");
    gp << "set terminal pngcairo size 900,600 font 'Sans,11'\nset output '" << prefix << "_" << bed.name << ".png'\n"
       << "set title 'Work-precision, " << bed.name << " (error at t_end against CVODE rtol 1e-12)' noenhanced\n"
       << "set logscale xy\nset xlabel 'max |T - T_{ref}| / {/Symbol D}T at t_{end}'\nset ylabel 'wall time (s)'\n"
       << "set key below\nset grid\n"
       << plot << '\n';
    gp.close();
    const std::string cmd = "gnuplot '" + prefix + "_" + bed.name + ".gp'";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "gnuplot failed for %s\n", bed.name.c_str());
    std::filesystem::remove(data);
    std::filesystem::remove(prefix + "_" + bed.name + ".gp");
  }
  std::printf("wrote %s.csv and %s_<bed>.png\n", prefix.c_str(), prefix.c_str());
  return 0;
}
