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

// The options' models (every model when none), each checked by name.
std::vector<std::string> models_to_compare(const CompareOptions& options) {
  const auto known = conduction_model_names();
  for (const auto& m : options.models)
    if (std::find(known.begin(), known.end(), m) == known.end())
      throw Error("--models " + m, "unknown conduction model (tpdnet models lists them)");
  return options.models.empty() ? known : options.models;
}

std::string report_text(const Scene& scene, const CompareResult& c) {
  std::ostringstream os;
  const auto& r = c.resolved;
  os << "# Conduction models against the resolved solve: " << scene.name << "\n\n";
  os << "Resolved over " << r.domain << ": k_eff = " << fmt(r.k_eff.value) << " W/(m K) +- "
     << fmt(r.k_eff.error_estimate, "%.2g") << " (" << r.k_eff.note << "), " << r.levels.size() << " levels up to "
     << (r.levels.empty() ? 0 : r.levels.back().cell_count) << " cells, " << fmt(r.total_s, "%.1f") << " s. "
     << (r.fluid_W_per_mK > 0.0 ? "k_s/k_f = " + fmt(r.solid_W_per_mK / r.fluid_W_per_mK, "%.4g") : "in vacuum")
     << ", porosity " << fmt(r.porosity, "%.4f") << ".";
  if (r.linked_necks > 0)
    os << " Contacts: " << r.linked_necks << " of " << r.necks
       << " necks, narrower than the cells, are links between their spheres' cells.";
  os << "\n\n";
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
  const std::vector<std::string> models = models_to_compare(options);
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

namespace {

std::string pressure_report(const Scene& scene, const PressureCompareResult& c) {
  std::ostringstream os;
  os << "# Conduction models against the resolved solve over gas pressure: " << scene.name << "\n\n";
  os << "| pressure (Pa) | resolved k_eff (W/(m K)) | its estimate | resolve (s) |\n|---|---|---|---|\n";
  for (const auto& p : c.points)
    os << "| " << fmt(p.pressure_Pa, "%.4g") << " | "
       << (p.resolved_W_per_mK ? fmt(*p.resolved_W_per_mK) : "refused: " + p.resolved_note) << " | "
       << (p.resolved_W_per_mK ? "+-" + fmt(100.0 * p.resolved_estimate_W_per_mK / *p.resolved_W_per_mK, "%.2g") + "%"
                               : "")
       << " | " << fmt(p.resolve_s, "%.1f") << " |\n";
  os << "\nEach model's error against the resolved value (its k_eff where the resolve refused):\n\n| model |";
  for (const auto& p : c.points) os << " " << fmt(p.pressure_Pa, "%.4g") << " Pa |";
  os << "\n|---|";
  for (std::size_t k = 0; k < c.points.size(); ++k) os << "---|";
  os << "\n";
  for (std::size_t m = 0; m < c.points.front().rows.size(); ++m) {
    os << "| " << c.points.front().rows[m].model << " |";
    for (const auto& p : c.points) {
      const ModelRow& r = p.rows[m];
      if (!r.k_eff_W_per_mK)
        os << " n/a |";
      else if (p.resolved_W_per_mK)
        os << " " << fmt(100.0 * r.relative_error, "%+.1f") << "% |";
      else
        os << " (" << fmt(*r.k_eff_W_per_mK, "%.4g") << ") |";
    }
    os << "\n";
  }
  for (const auto& r : c.points.front().rows)  // why a model does not apply (the first pressure's note)
    if (!r.k_eff_W_per_mK) os << "\n- " << r.model << ": " << r.note;
  os << "\n";
  return os.str();
}

}  // namespace

PressureCompareResult compare_models_over_pressure(const Scene& scene, const MaterialLibrary& materials,
                                                   const CompareOptions& options,
                                                   const std::vector<double>& pressures_Pa) {
  namespace fs = std::filesystem;
  if (options.out_dir.empty()) throw Error("compare", "no output folder");
  if (pressures_Pa.empty()) throw Error("compare --pressures", "no pressures given");
  std::vector<Scene> scenes;
  for (double p : pressures_Pa) {  // every pressure checked before any solve
    Scene s = scene;
    try {
      set_scene_number(s, "fluid.pressure_Pa", p);
    } catch (const Error& e) {
      throw Error(scene.source + ": compare --pressures " + fmt(p, "%g"), e.what());
    }
    scenes.push_back(std::move(s));
  }
  const std::vector<std::string> models = models_to_compare(options);
  CreatedFolders out_dir(options.out_dir);
  OutputSet outputs;
  const fs::path csv_tmp = outputs.add(options.out_dir / "compare_pressure.csv");
  const fs::path png_tmp = outputs.add(options.out_dir / "compare_pressure.png");
  const fs::path report_tmp = outputs.add(options.out_dir / "report.md");

  PressureCompareResult out;
  std::optional<Error> first_refusal;
  for (const Scene& s : scenes) {
    PressurePoint point;
    point.pressure_Pa = s.fluid.pressure_Pa;
    if (options.progress) options.progress("resolving at " + fmt(point.pressure_Pa, "%g") + " Pa");
    const auto t0 = Clock::now();
    try {
      const resolve::ResolveResult r = resolve::resolve_scene(s, materials, options.resolve);
      point.resolved_W_per_mK = r.k_eff.value;
      point.resolved_estimate_W_per_mK = r.k_eff.error_estimate;
      point.resolved_note = r.k_eff.note;
    } catch (const Error& e) {  // refused at this pressure (a gas beyond the slip range): the models still run
      point.resolved_note = e.what();
      if (!first_refusal) first_refusal = e;
    }
    point.resolve_s = std::chrono::duration<double>(Clock::now() - t0).count();
    for (const auto& m : models) {
      if (options.progress) options.progress("model " + m + " at " + fmt(point.pressure_Pa, "%g") + " Pa");
      ModelRow row = run_model(s, m, materials, options.repeats);
      if (row.k_eff_W_per_mK && point.resolved_W_per_mK)
        row.relative_error = *row.k_eff_W_per_mK / *point.resolved_W_per_mK - 1.0;
      point.rows.push_back(row);
    }
    out.points.push_back(std::move(point));
  }
  if (std::none_of(out.points.begin(), out.points.end(), [](const PressurePoint& p) { return p.resolved_W_per_mK; }))
    throw *first_refusal;

  auto quoted = [](std::string note) {
    std::replace(note.begin(), note.end(), '"', '\'');
    return "\"" + note + "\"";
  };
  write_file_atomically(csv_tmp, [&](std::ostream& os) {
    os << "pressure_Pa,model,k_eff_W_per_mK,error_estimate_W_per_mK,relative_error,run_s,note\n";
    for (const auto& p : out.points) {
      os << fmt(p.pressure_Pa, "%.10g") << ",resolved,"
         << (p.resolved_W_per_mK ? fmt(*p.resolved_W_per_mK, "%.10g") + "," + fmt(p.resolved_estimate_W_per_mK, "%.3g")
                                 : std::string(","))
         << (p.resolved_W_per_mK ? ",0," : ",,") << fmt(p.resolve_s, "%.6g") << "," << quoted(p.resolved_note) << "\n";
      for (const auto& r : p.rows)
        os << fmt(p.pressure_Pa, "%.10g") << "," << r.model << ","
           << (r.k_eff_W_per_mK ? fmt(*r.k_eff_W_per_mK, "%.10g") : "") << ",,"
           << (r.k_eff_W_per_mK && p.resolved_W_per_mK ? fmt(r.relative_error, "%.6g") : "") << ","
           << (r.k_eff_W_per_mK ? fmt(r.run_s, "%.6g") : "") << "," << quoted(r.note) << "\n";
    }
  });
  LinePlot plot;
  plot.title = scene.name + ": k_eff against gas pressure, the models and the resolved solve";
  plot.x_label = "gas pressure (Pa)";
  plot.y_label = "k_{eff} (W/(m K))";
  plot.log_x = true;
  plot.y_from_zero = false;
  for (std::size_t m = 0; m < models.size(); ++m) {
    PlotSeries series{models[m], {}, "linespoints lw 2 pt 7"};
    for (const auto& p : out.points)
      if (p.rows[m].k_eff_W_per_mK) series.points.emplace_back(p.pressure_Pa, *p.rows[m].k_eff_W_per_mK);
    if (!series.points.empty()) plot.series.push_back(std::move(series));
  }
  PlotSeries resolved{"resolved", {}, "points pt 5 ps 2 lc rgb 'black'"};
  for (const auto& p : out.points)
    if (p.resolved_W_per_mK) resolved.points.emplace_back(p.pressure_Pa, *p.resolved_W_per_mK);
  plot.series.push_back(std::move(resolved));
  write_line_plot_png(plot, png_tmp);
  write_text_atomically(report_tmp, pressure_report(scene, out));
  outputs.commit();
  out_dir.keep();
  out.files = {options.out_dir / "compare_pressure.csv", options.out_dir / "compare_pressure.png",
               options.out_dir / "report.md"};
  return out;
}

}  // namespace tpdnet
