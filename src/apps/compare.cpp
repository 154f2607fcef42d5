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
    RunResult r;
    try {
      r = run_scene(scene, materials);
    } catch (const Error& e) {  // the model does not apply to this bed (no conducting path, ...): a row's note
      row.note = e.what();
      return row;
    }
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
  const double u = r.k_eff.error_estimate / std::max(r.k_eff.value, 1e-300);
  const auto closest = possibly_closest_models(c.rows, u);
  auto error_of = [&](const std::string& name) {
    for (const auto& m : c.rows)
      if (m.model == name) return fmt(100.0 * m.relative_error, "%+.1f") + "%";
    return std::string();
  };
  if (closest.size() == 1)
    os << "\nClosest to the resolved value: **" << closest.front() << "** (" << error_of(closest.front())
       << "), nearer than any other model by more than the resolve's estimate (+-" << fmt(100.0 * u, "%.2g") << "%).\n";
  else if (!closest.empty()) {
    os << "\nThe resolve's estimate (+-" << fmt(100.0 * u, "%.2g") << "%) cannot tell which is closest among ";
    for (std::size_t k = 0; k < closest.size(); ++k)
      os << (k == 0                    ? ""
             : k + 1 == closest.size() ? " and "
                                       : ", ")
         << "**" << closest[k] << "** (" << error_of(closest[k]) << ")";
    os << "; nearest at its value: " << closest.front()
       << ". A finer resolve (more cells per diameter or levels) narrows the estimate.\n";
  }
  return os.str();
}

}  // namespace

std::vector<std::string> possibly_closest_models(const std::vector<ModelRow>& rows, double relative_estimate) {
  std::vector<const ModelRow*> ranked;
  for (const auto& m : rows)
    if (m.k_eff_W_per_mK) ranked.push_back(&m);
  std::stable_sort(ranked.begin(), ranked.end(), [](const ModelRow* a, const ModelRow* b) {
    return std::abs(a->relative_error) < std::abs(b->relative_error);
  });
  std::vector<std::string> names;
  for (const ModelRow* m : ranked)
    if (names.empty() ||
        std::abs(m->relative_error) - relative_estimate <= std::abs(ranked.front()->relative_error) + relative_estimate)
      names.push_back(m->model);
  return names;
}

CompareResult compare_models(const Scene& scene, const MaterialLibrary& materials, const CompareOptions& options) {
  namespace fs = std::filesystem;
  if (options.out_dir.empty()) throw Error("compare", "no output folder");
  std::vector<std::string> models = options.models.empty() ? conduction_model_names() : options.models;
  const auto known = conduction_model_names();
  for (const auto& m : models)
    if (std::find(known.begin(), known.end(), m) == known.end())
      throw Error("--models " + m, "unknown conduction model (tpdnet models lists them)");
  CreatedFolders out_dir(options.out_dir);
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
  out_dir.keep();
  out.files = {options.out_dir / "compare.csv", options.out_dir / "compare.png", options.out_dir / "report.md"};
  return out;
}

}  // namespace tpdnet
