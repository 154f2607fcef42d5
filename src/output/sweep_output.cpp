// Sweep CSV and PNG output.
#include "tpdnet/output/sweep_output.hpp"

#include <algorithm>
#include <cstdio>

#include "base/atomic_file.hpp"
#include "base/format.hpp"
#include "output/plot.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {

std::string num(double x) { return detail::format_number(x); }

bool any_masamune(const SweepResult& s) {
  for (const auto& r : s.rows)
    if (r.ok && r.correlations.masamune_smith_W_per_mK) return true;
  return false;
}

bool any_correlations(const SweepResult& s) {
  for (const auto& r : s.rows)
    if (r.ok && r.correlations.applicable) return true;
  return false;
}

bool wet(const SweepResult& s) { return !s.rows.empty() && s.rows.front().fluid.liquid.has_value(); }

}  // namespace

std::string sweep_axis_label(const std::string& key) {
  if (key == "fluid.pressure_Pa") return "gas pressure (Pa)";
  if (key == "fluid.temperature_K") return "fluid temperature (K)";
  if (key == "fluid.accommodation") return "accommodation coefficient (-)";
  if (key == "fluid.saturation") return "liquid saturation (-)";
  if (key == "fluid.filling_angle_deg") return "filling angle (deg)";
  if (key == "packing.contact_force_N") return "contact force (N)";
  if (key == "boundary.hot_K") return "hot temperature (K)";
  if (key == "boundary.cold_K") return "cold temperature (K)";
  return key;
}

void write_sweep_csv(const SweepResult& s, const std::filesystem::path& path) {
  const bool ms = any_masamune(s), corr = any_correlations(s), liquid = wet(s);
  const bool normalized = s.uniform_medium_ratio.has_value();
  const bool interior =
      std::any_of(s.rows.begin(), s.rows.end(), [](const SweepRow& r) { return r.interior_fit.available; });
  write_file_atomically(path, [&](std::ostream& os) {
    os << s.key << ",k_eff_W_per_mK";
    if (normalized) os << ",uniform_medium_ratio,k_eff_normalized_W_per_mK";
    if (interior) os << ",k_eff_interior_W_per_mK,k_eff_interior_standard_error_W_per_mK";
    os << ",contact_fraction,gas_fraction,liquid_fraction,energy_balance,relative_residual,"
          "max_biot";
    if (liquid) os << ",filling_angle_deg,saturation";
    if (corr) os << ",zbs_W_per_mK,hadley_W_per_mK,hashin_shtrikman_lower_W_per_mK,hashin_shtrikman_upper_W_per_mK";
    if (ms) os << ",masamune_smith_W_per_mK";
    os << ",status\n";
    for (const auto& r : s.rows) {
      os << num(r.value);
      if (r.ok) {
        os << ',' << num(r.keff.k_eff_W_per_mK);
        if (normalized)
          os << ',' << num(*s.uniform_medium_ratio) << ',' << num(r.keff.k_eff_W_per_mK / *s.uniform_medium_ratio);
        if (interior)
          os << ',' << (r.interior_fit.available ? num(r.interior_fit.k_eff_W_per_mK) : "") << ','
             << (r.interior_fit.available ? num(r.interior_fit.standard_error_W_per_mK) : "");
        os << ',' << num(r.keff.breakdown.contact) << ',' << num(r.keff.breakdown.gas) << ','
           << num(r.keff.breakdown.liquid) << ',' << num(r.keff.energy_balance) << ',' << num(r.relative_residual)
           << ',' << num(r.max_biot);
        if (liquid) os << ',' << num(r.fluid.filling_angle_deg) << ',' << num(r.fluid.saturation);
        if (corr) {
          const auto& c = r.correlations;
          if (c.applicable)
            os << ',' << num(c.zbs_W_per_mK) << ',' << (c.hadley_W_per_mK ? num(*c.hadley_W_per_mK) : "") << ','
               << num(c.hashin_shtrikman_lower_W_per_mK) << ',' << num(c.hashin_shtrikman_upper_W_per_mK);
          else
            os << ",,,,";
        }
        if (ms)
          os << ',' << (r.correlations.masamune_smith_W_per_mK ? num(*r.correlations.masamune_smith_W_per_mK) : "");
        os << ",ok\n";
      } else {
        os << ",,,,,,,";
        if (normalized) os << ",,";
        if (interior) os << ",,";
        if (liquid) os << ",,";
        if (corr) os << ",,,,";
        if (ms) os << ',';
        os << ",failed\n";
      }
    }
  });
}

void write_sweep_png(const SweepResult& s, const std::string& title, const std::filesystem::path& path) {
  LinePlot plot;
  plot.title = title;
  plot.x_label = sweep_axis_label(s.key);
  plot.y_label = "effective conductivity k_{eff} (W/(m K))";
  plot.log_x = s.spacing == SweepSpacing::log;
  plot.x_tight = true;
  PlotSeries net{"tpdnet network", {}, "linespoints lw 2 pt 7"};
  PlotSeries zbs{"Zehner-Bauer-Schluender (VDI Heat Atlas D6.3)", {}, "lines lw 2 dt 2"};
  PlotSeries hs{"Hashin-Shtrikman lower bound", {}, "lines lw 2 dt 3 lc rgb 'gray40'"};
  PlotSeries ms{"Masamune-Smith (seed eq. 21)", {}, "lines lw 2 dt 4"};
  for (const auto& r : s.rows) {
    if (!r.ok) continue;
    net.points.emplace_back(r.value, r.keff.k_eff_W_per_mK);
    if (r.correlations.applicable) {
      zbs.points.emplace_back(r.value, r.correlations.zbs_W_per_mK);
      hs.points.emplace_back(r.value, r.correlations.hashin_shtrikman_lower_W_per_mK);
    }
    if (r.correlations.masamune_smith_W_per_mK)
      ms.points.emplace_back(r.value, *r.correlations.masamune_smith_W_per_mK);
  }
  plot.series.push_back(std::move(net));
  if (any_correlations(s)) {
    plot.series.push_back(std::move(zbs));
    plot.series.push_back(std::move(hs));
  }
  if (any_masamune(s)) plot.series.push_back(std::move(ms));
  write_line_plot_png(plot, path);
}

}  // namespace tpdnet
