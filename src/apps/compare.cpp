// tpdnet compare: each conduction model's network against the resolved solve of the same scene.
#include "apps/compare.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "base/atomic_file.hpp"
#include "base/csv.hpp"
#include "base/format.hpp"
#include "output/plot.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/physics/conduction_model.hpp"
#include "tpdnet/run/run.hpp"

namespace tpdnet {

namespace {

using Clock = std::chrono::steady_clock;

std::string fmt(double x, const char* f = "%.6g") { return detail::format_number(x, f); }

ModelRow run_model(const Scene& base, const std::string& name, const MaterialLibrary& materials, int repeats) {
  ModelRow row;
  row.model = name;
  Scene scene = base;
  scene.models.conduction = name;
  scene.models.interior = make_conduction_model(name)->info().default_interior;
  try {
    validate_scene(scene);
  } catch (const Error& e) {
    row.note = e.what();
    return row;
  }
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < std::max(1, repeats); ++k) {
    const auto t0 = Clock::now();
    const RunResult r = run_scene(scene, materials);
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    if (!r.has_keff()) {
      row.note = "solve failed: " + r.failure();
      return row;
    }
    row.k_eff_W_per_mK = r.keff.k_eff_W_per_mK;
    row.contact_fraction = r.keff.breakdown.contact;
  }
  row.run_s = best;
  return row;
}

std::string report_text(const Scene& scene, const CompareResult& c) {
  std::ostringstream os;
  const auto& r = c.resolved;
  os << "# Conduction models against the resolved solve: " << scene.name << "\n\n";
  os << "Resolved over " << r.domain << ": k_eff = " << fmt(r.k_eff.value) << " W/(m K) +- "
     << fmt(r.k_eff.error_estimate, "%.2g") << " (" << r.k_eff.note << "), " << r.levels.size() << " levels up to "
     << (r.levels.empty() ? 0 : r.levels.back().cell_count) << " cells, " << fmt(r.total_s, "%.1f")
     << " s. k_s/k_f = " << fmt(r.solid_W_per_mK / std::max(r.fluid_W_per_mK, 1e-300), "%.4g") << ", porosity "
     << fmt(r.porosity, "%.4f") << ".\n\n";
  for (const auto& w : r.warnings) os << "- warning: " << w << "\n";
  if (!r.warnings.empty()) os << "\n";
  os << "| model | k_eff (W/(m K)) | error vs resolved | run time (ms) | contact share of Q | note |\n";
  os << "|---|---|---|---|---|---|\n";
  for (const auto& m : c.rows) {
    if (m.k_eff_W_per_mK)
      os << "| " << m.model << " | " << fmt(*m.k_eff_W_per_mK) << " | " << fmt(100.0 * m.relative_error, "%+.1f")
         << "% | " << fmt(1e3 * m.run_s, "%.1f") << " | " << fmt(m.contact_fraction, "%.3f") << " | |\n";
    else
      os << "| " << m.model << " | | | | | " << m.note << " |\n";
  }
  const ModelRow* best = nullptr;
  for (const auto& m : c.rows)
    if (m.k_eff_W_per_mK && (!best || std::abs(m.relative_error) < std::abs(best->relative_error))) best = &m;
  if (best)
    os << "\nClosest to the resolved value: **" << best->model << "** (" << fmt(100.0 * best->relative_error, "%+.1f")
       << "%).\n";
  return os.str();
}

}  // namespace

CompareResult compare_models(const Scene& scene, const MaterialLibrary& materials, const CompareOptions& options) {
  namespace fs = std::filesystem;
  if (options.out_dir.empty()) throw Error("compare", "no output folder");
  std::vector<std::string> models = options.models.empty() ? conduction_model_names() : options.models;
  const auto known = conduction_model_names();
  for (const auto& m : models)
    if (std::find(known.begin(), known.end(), m) == known.end())
      throw Error("--models " + m, "unknown conduction model (tpdnet models lists them)");
  fs::create_directories(options.out_dir);
  OutputSet outputs;
  const fs::path csv_tmp = outputs.add(options.out_dir / "compare.csv");
  const fs::path png_tmp = outputs.add(options.out_dir / "compare.png");
  const fs::path report_tmp = outputs.add(options.out_dir / "report.md");

  CompareResult out;
  if (options.progress) options.progress("resolving " + scene.name);
  out.resolved = resolve::resolve_scene(scene, materials, options.resolve);
  const double reference = out.resolved.k_eff.value;
  for (const auto& m : models) {
    if (options.progress) options.progress("model " + m);
    ModelRow row = run_model(scene, m, materials, options.repeats);
    if (row.k_eff_W_per_mK) row.relative_error = *row.k_eff_W_per_mK / reference - 1.0;
    out.rows.push_back(row);
  }

  write_file_atomically(csv_tmp, [&](std::ostream& os) {
    os << "model,k_eff_W_per_mK,relative_error,run_s,contact_fraction,note\n";
    os << "resolved," << fmt(reference, "%.10g") << ",0," << fmt(out.resolved.total_s, "%.6g") << ",,\""
       << "error estimate " << fmt(out.resolved.k_eff.error_estimate, "%.3g") << " W/(m K)\"\n";
    for (const auto& r : out.rows) {
      std::string note = r.note;
      std::replace(note.begin(), note.end(), '"', '\'');
      os << r.model << ',' << (r.k_eff_W_per_mK ? fmt(*r.k_eff_W_per_mK, "%.10g") : "") << ','
         << (r.k_eff_W_per_mK ? fmt(r.relative_error, "%.6g") : "") << ','
         << (r.k_eff_W_per_mK ? fmt(r.run_s, "%.6g") : "") << ','
         << (r.k_eff_W_per_mK ? fmt(r.contact_fraction, "%.6g") : "") << ",\"" << note << "\"\n";
    }
  });
  LinePlot plot;
  plot.title = scene.name + ": conduction models against the resolved k_eff";
  plot.x_label = "run time (s)";
  plot.y_label = "|k_{eff} / k_{eff,resolved} - 1|";
  plot.log_x = plot.log_y = true;
  plot.y_from_zero = false;
  for (const auto& r : out.rows)
    if (r.k_eff_W_per_mK)
      plot.series.push_back({r.model, {{r.run_s, std::max(std::abs(r.relative_error), 1e-6)}}, "points pt 7 ps 2"});
  plot.series.push_back(
      {"resolved (its error estimate)",
       {{out.resolved.total_s, std::max(out.resolved.k_eff.error_estimate / std::max(reference, 1e-300), 1e-6)}},
       "points pt 5 ps 2"});
  write_line_plot_png(plot, png_tmp);
  write_text_atomically(report_tmp, report_text(scene, out));
  outputs.commit();
  out.files = {options.out_dir / "compare.csv", options.out_dir / "compare.png", options.out_dir / "report.md"};
  return out;
}

}  // namespace tpdnet
