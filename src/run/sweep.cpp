// Parameter sweeps over one scene.
#include "tpdnet/run/sweep.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "base/format.hpp"
#include "solvers/parallel.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {
double parse_number(std::string_view s, const std::string& what) {
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty() || !std::isfinite(x))
    throw Error(what, "\"" + std::string(s) + "\" is not a finite number");
  return x;
}
}  // namespace

std::vector<double> parse_sweep_range(std::string_view text, SweepSpacing spacing) {
  const std::string what = spacing == SweepSpacing::log ? "--log" : spacing == SweepSpacing::lin ? "--lin" : "--values";
  std::vector<double> out;
  if (spacing == SweepSpacing::values) {
    std::size_t start = 0;
    while (start <= text.size()) {
      const auto comma = text.find(',', start);
      const auto piece = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
      out.push_back(parse_number(piece, what));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    return out;
  }
  const auto c1 = text.find(':');
  const auto c2 = c1 == std::string_view::npos ? c1 : text.find(':', c1 + 1);
  if (c2 == std::string_view::npos) throw Error(what, "expected FROM:TO:COUNT, got \"" + std::string(text) + "\"");
  const double a = parse_number(text.substr(0, c1), what);
  const double b = parse_number(text.substr(c1 + 1, c2 - c1 - 1), what);
  const double n_real = parse_number(text.substr(c2 + 1), what);
  if (!(n_real >= 2 && n_real <= 100000 && n_real == std::floor(n_real)))
    throw Error(what, "COUNT must be a whole number from 2 to 100000");
  const int n = static_cast<int>(n_real);
  if (spacing == SweepSpacing::log && !(a > 0.0 && b > 0.0)) throw Error(what, "a log range needs FROM > 0 and TO > 0");
  for (int k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / (n - 1);
    // Interpolate in log space (or as a weighted mean): b / a or b - a may overflow where the points do not.
    out.push_back(spacing == SweepSpacing::log ? std::exp((1.0 - t) * std::log(a) + t * std::log(b))
                                               : (1.0 - t) * a + t * b);
  }
  out.front() = a;  // exact end points
  out.back() = b;
  return out;
}

SweepResult run_sweep(const Scene& base, const MaterialLibrary& materials, const SweepSpec& requested,
                      const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  if (requested.values.empty()) throw Error("sweep", "no values to sweep");
  // The parameter's name is checked (and a short name made dotted) before any point.
  SweepSpec spec = requested;
  try {
    spec.key = sweepable_key_named(requested.key);
  } catch (const Error& e) {
    throw Error(base.source + ": sweep --param", e.what());
  }
  // Validate every point's scene before any solve, so a bad value fails the sweep at once.
  std::vector<Scene> scenes;
  for (double v : spec.values) {
    Scene s = base;
    try {
      set_scene_number(s, spec.key, v);
    } catch (const Error& e) {
      throw Error(base.source + ": sweep " + spec.key + " = " + detail::format_number(v, "%g"), e.what());
    }
    scenes.push_back(std::move(s));
  }
  SweepResult out;
  out.key = spec.key;
  out.spacing = spec.spacing;
  SceneRunner runner(base, materials, {}, scenes.size());
  struct Point {
    SweepRow row;
    std::vector<std::string> warnings;
    std::string solver;
    std::size_t particles = 0, contacts = 0;
    std::optional<double> uniform_medium_ratio;
  };
  std::vector<Point> points(scenes.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  auto solve_point = [&](SceneRunner& solver, std::size_t k) {
    const auto t0 = std::chrono::steady_clock::now();
    const RunResult r = solver.run(scenes[k]);
    Point& p = points[k];
    p.row.value = spec.values[k];
    p.row.ok = r.ok();
    p.row.message = r.steady.message;
    p.row.keff = r.keff;
    p.row.interior_fit = r.interior_fit;
    p.row.fluid = r.fluid;
    p.row.correlations = r.correlations;
    p.row.relative_residual = r.steady.relative_residual;
    p.row.max_biot = r.max_biot;
    p.row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    p.row.refactorized = r.steady.refactorized;
    p.row.cg_iterations = r.steady.cg_iterations;
    p.warnings = r.warnings;
    p.solver = r.steady.solver;
    p.particles = r.packing->size();
    p.uniform_medium_ratio = r.uniform_medium_ratio;
    p.contacts = r.contacts->size();
    const std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    if (progress) progress(done, scenes.size());
  };
  solve_point(runner, 0);
  // With pcg-ic (pure code: no MPI, no BLAS threads) a second thread solves the points from the last one
  // backwards while this one goes on forwards: each warm-starts along its own run of neighbouring points.
  // They meet at the middle, the same split every run: with a meeting point set by the threads' timing a
  // point's warm start (and its last digits) changed from run to run, and a figure test comparing
  // neighbouring points to 1e-12 failed now and then.
  const std::size_t rest = scenes.size() - 1;
  const unsigned cores = spec.threads ? spec.threads : std::max(1u, std::thread::hardware_concurrency());
  // A face model's points cost their conductances more than their solve once the faces keep their quadrature:
  // those are parallel over pairs already and bound by memory, and a second runner would keep its own columns
  // (on the shipped DEM bed with radical_face, 25 points: 1.9 s on one thread, 2.1 s and 40% more memory on two).
  const unsigned threads = points[0].solver == "pcg-ic" && !runner.keeps_face_quadrature() &&
                                   !parallel::launched_by_mpi() && cores >= 2 && rest >= 2 * min_points_per_thread
                               ? 2u
                               : 1u;
  std::size_t front = 1, back = scenes.size() - 1;  // the next points of each end; claimed under the mutex
  const std::size_t meet = threads > 1 ? 1 + rest / 2 : scenes.size();  // forwards: [1, meet); backwards the rest
  bool stopped = false;
  std::mutex claim_mutex;
  auto claim = [&](bool forwards) -> std::optional<std::size_t> {
    const std::lock_guard<std::mutex> lock(claim_mutex);
    if (stopped) return std::nullopt;
    if (forwards) return front < meet ? std::optional<std::size_t>(front++) : std::nullopt;
    return back >= meet ? std::optional<std::size_t>(back--) : std::nullopt;
  };
  std::unique_ptr<SceneRunner> sibling = threads > 1 ? runner.sibling(base) : nullptr;
  std::exception_ptr failures[2];
  auto solve_run = [&](bool forwards) {
    SceneRunner& solver = forwards ? runner : *sibling;
    try {
      while (const auto k = claim(forwards)) solve_point(solver, *k);
    } catch (...) {
      failures[forwards ? 0 : 1] = std::current_exception();
      const std::lock_guard<std::mutex> lock(claim_mutex);
      stopped = true;  // the other thread stops too
    }
  };
  std::thread backwards;
  if (threads > 1) backwards = std::thread(solve_run, false);
  solve_run(true);
  if (backwards.joinable()) backwards.join();
  for (const std::exception_ptr& f : failures)
    if (f) std::rethrow_exception(f);
  out.threads = threads;

  std::vector<std::string> kinds, examples;
  std::vector<std::size_t> counts;
  for (Point& p : points) {
    out.factorizations += p.row.refactorized;
    out.solver = p.solver;
    out.particles = p.particles;
    out.contacts = p.contacts;
    out.uniform_medium_ratio = p.uniform_medium_ratio;
    for (const auto& w : p.warnings) {
      // Warnings of one kind differ only in their numbers: keep one line per kind, with a count.
      std::string kind;
      for (char ch : w) kind += (std::isdigit(static_cast<unsigned char>(ch)) || ch == '.') ? '#' : ch;
      auto it = std::find(kinds.begin(), kinds.end(), kind);
      if (it == kinds.end()) {
        kinds.push_back(kind);
        counts.push_back(0);
        examples.push_back(w);
        it = kinds.end() - 1;
      }
      ++counts[static_cast<std::size_t>(it - kinds.begin())];
    }
    out.rows.push_back(std::move(p.row));
  }
  for (std::size_t k = 0; k < kinds.size(); ++k)
    out.warnings.push_back("at " + std::to_string(counts[k]) + " of " + std::to_string(scenes.size()) +
                           " points, e.g.: " + examples[k]);
  out.analyses = runner.analyses() + (sibling ? sibling->analyses() : 0);
  out.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace tpdnet
