// Parameter sweeps over one scene.
#include "tpdnet/sweep.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>

#include "format.hpp"
#include "tpdnet/error.hpp"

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

SweepResult run_sweep(const Scene& base, const MaterialLibrary& materials, const SweepSpec& spec,
                      const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  if (spec.values.empty()) throw Error("sweep", "no values to sweep");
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
  std::vector<std::string> kinds, examples;
  std::vector<std::size_t> counts;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const RunResult r = runner.run(scenes[k]);
    SweepRow row;
    row.value = spec.values[k];
    row.ok = r.ok();
    row.message = r.steady.message;
    row.keff = r.keff;
    row.fluid = r.fluid;
    row.correlations = r.correlations;
    row.relative_residual = r.steady.relative_residual;
    row.max_biot = r.max_biot;
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row.refactorized = r.steady.refactorized;
    row.cg_iterations = r.steady.cg_iterations;
    out.factorizations += r.steady.refactorized;
    out.solver = r.steady.solver;
    out.particles = r.packing->size();
    out.contacts = r.contacts->size();
    for (const auto& w : r.warnings) {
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
    out.rows.push_back(std::move(row));
    if (progress) progress(k + 1, scenes.size());
  }
  for (std::size_t k = 0; k < kinds.size(); ++k)
    out.warnings.push_back("at " + std::to_string(counts[k]) + " of " + std::to_string(scenes.size()) +
                           " points, e.g.: " + examples[k]);
  out.analyses = runner.analyses();
  out.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace tpdnet
