// tpdnet validate: measured beds against every gas model, ZBS and Hadley.
#include "apps/validate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "apps/measurements.hpp"
#include "base/atomic_file.hpp"
#include "base/csv.hpp"
#include "base/format.hpp"
#include "output/plot.hpp"
#include "scene/scene_bed.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/bed/packing.hpp"
#include "tpdnet/geometry/porosity.hpp"
#include "tpdnet/physics/conduction_model.hpp"
#include "tpdnet/physics/correlations.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/scene/scene.hpp"

namespace tpdnet {

namespace fs = std::filesystem;

namespace {

// Validation beds are settled at the seed's sphere size in a cylinder five diameters in radius under the
// seed's 10 kg load, then scaled to the row's diameter: the same spheres under the same load carry the
// same forces whatever their size, so positions and radii scale and the forces stay.
constexpr double bed_radius_m = 3e-3;
constexpr double bed_cylinder_radius_m = 0.03;
constexpr double default_diameter_m = 3e-3;  // where the source gives none, as the seed assumes
constexpr double porosity_tolerance = 0.01;

std::string num(double x) { return detail::format_number(x, "%.17g"); }
std::string short_num(double x) { return detail::format_number(x, "%.4g"); }

struct Bed {
  Packing packing;
  std::vector<ContactForce> contacts;
};

// Core porosity of a bed about the vertical axis through its centre: two mean diameters from the
// cylinder of its outermost surfaces and from its ends (as the DEM packer measures its own beds).
double core_porosity_of(const Packing& p) {
  const Box box = sphere_bounding_box(p);
  const Vec3 c = box.centre();
  double r_out = 0.0, r_mean = 0.0;
  for (const auto& q : p.particles) {
    r_out = std::max(r_out, std::hypot(q.position_m[0] - c[0], q.position_m[1] - c[1]) + q.radius_m);
    r_mean += q.radius_m;
  }
  r_mean /= static_cast<double>(p.size());
  const double margin = 4.0 * r_mean;
  return cylinder_core_porosity(p, c, r_out - margin, box.lo[2] + margin, box.hi[2] - margin);
}

class Validation {
 public:
  Validation(const ValidateOptions& o, const MaterialLibrary& m) : o_(o), materials_(m) {}

  ValidationSummary run() {
    const auto t0 = std::chrono::steady_clock::now();
    const auto rows = read_measurements(o_.data_dir / "validation" / "measurements.csv");
    summary_.rows = rows.size();
    fs::create_directories(o_.out_dir);
    work_ = fs::absolute(o_.out_dir / "work");
    fs::create_directories(work_);
    for (const auto& model : conduction_model_names())
      if (make_conduction_model(model)->info().has_gas_path) models_.push_back(model);
    for (const auto& row : rows) predict(row);
    write_outputs(rows);
    fs::remove_all(work_);
    summary_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return summary_;
  }

 private:
  struct Prediction {
    std::string id, model;
    double predicted_W_per_mK = 0.0, measured_W_per_mK = 0.0, ratio_s_f = 0.0;
    // The uniform medium's ratio between the bed's isothermal sets ([boundary] normalize); the correlations
    // have no sets: 1.
    double uniform_medium_ratio = 1.0;
    bool extrapolated = false, sphere = false;
    double normalized_W_per_mK() const { return predicted_W_per_mK / uniform_medium_ratio; }
  };

  void say(const std::string& s) const {
    if (o_.progress) o_.progress(s);
  }

  fs::path cache_path(double porosity) const {
    char name[96];
    std::snprintf(name, sizeof name, "coaxial3d_n%d_e%.3f", o_.bed_particles, porosity);
    return o_.data_dir / "packings" / "validation" / name;
  }

  // The bed at `porosity` from the cache, or settled (and cached); nullopt with the reason when out of reach.
  std::optional<Bed> bed_at(double porosity, std::string& reason) {
    const auto key = static_cast<long>(std::lround(porosity * 1000.0));
    if (auto it = beds_.find(key); it != beds_.end()) {
      reason = failures_[key];
      return it->second;
    }
    const fs::path stem = cache_path(porosity);
    const fs::path csv = stem.string() + ".csv", contacts = stem.string() + ".contacts.csv";
    std::optional<Bed> bed;
    if (fs::exists(csv) && fs::exists(contacts)) {
      Bed b;
      b.packing = read_packing_csv(csv, "ss304");
      b.contacts = read_contact_forces_csv(contacts, b.packing.size());
      const double core = core_porosity_of(b.packing);
      if (std::abs(core - porosity) <= porosity_tolerance)
        bed = std::move(b);
      else
        say("cached " + csv.string() + " has core porosity " + short_num(core) + ", not " + short_num(porosity) +
            ": settling it again");
    }
    // The porosities friction 0 and 1 reach, from an earlier search: targets beyond them need no settle.
    if (!bed) {
      const fs::path range = stem.parent_path() / ("coaxial3d_n" + std::to_string(o_.bed_particles) + "_reach.csv");
      if (fs::exists(range) && trials_.empty()) {
        detail::CsvReader in(range);
        const int f = in.required_column("friction"), e = in.required_column("core_porosity");
        std::map<double, double> reach;
        while (in.next()) reach[in.number(f, "friction")] = in.number(e, "core_porosity");
        reach_ = {reach.count(0.0) ? reach[0.0] : -INFINITY, reach.count(1.0) ? reach[1.0] : INFINITY};
      }
      if (reach_ && (porosity < reach_->first - porosity_tolerance || porosity > reach_->second + porosity_tolerance)) {
        failures_[key] = short_num(porosity) +
                         " is out of reach: friction 0..1 settles this packer's beds to core porosities " +
                         (std::isfinite(reach_->first) ? short_num(reach_->first) : std::string("?")) + ".." +
                         (std::isfinite(reach_->second) ? short_num(reach_->second) : std::string("?")) + " (" +
                         range.string() + ")";
        beds_[key] = std::nullopt;
        reason = failures_[key];
        return std::nullopt;
      }
    }
    if (!bed && !o_.settle_missing) {
      failures_[key] = "no cached bed in " + stem.parent_path().string() + " (tpdnet validate settles it)";
      beds_[key] = std::nullopt;
      reason = failures_[key];
      return std::nullopt;
    }
    if (!bed) {
      say("settling a bed of " + std::to_string(o_.bed_particles) + " spheres to core porosity " + short_num(porosity) +
          " (DEM, several settles; cached in " + stem.parent_path().string() + ")");
      const std::string text =
          "name = \"validation-bed\"\n[packing]\nsource = \"dem\"\ngenerator = \"coaxial3d\"\n"
          "particles = " +
          std::to_string(o_.bed_particles) + "\nradius_m = " + num(bed_radius_m) +
          "\ncylinder_radius_m = " + num(bed_cylinder_radius_m) +
          "\nload_kg = 10.0\nseed = 1\n"
          "[dem]\ntarget_porosity = " +
          num(porosity) +
          "\n[solid]\nmaterial = \"ss304\"\n"
          "[boundary]\nkind = \"coaxial\"\naxis = \"z\"\nR1_m = 0.009\nR2_m = 0.021\n";
      try {
        const dem::GeneratedBed g =
            settle_scene_bed(parse_scene(text, "validation bed", work_), materials_, {}, &trials_);
        Bed b;
        b.packing = g.packing;
        b.contacts = g.contacts;
        fs::create_directories(stem.parent_path());
        write_packing_csv(b.packing, csv);
        write_contact_forces_csv(b.contacts, contacts);
        bed = std::move(b);
      } catch (const Error& e) {
        failures_[key] = e.what();
      }
      // Whichever ends of the friction range were settled bound the reachable porosities.
      std::string rows;
      auto end = [&](double friction, double& bound) {
        const auto it = trials_.find(friction);
        if (it == trials_.end() || !it->second.summary.core_porosity) return;
        bound = *it->second.summary.core_porosity;
        rows += num(friction) + "," + num(bound) + "\n";
      };
      std::pair<double, double> reach{-INFINITY, INFINITY};
      end(0.0, reach.first);
      end(1.0, reach.second);
      if (!rows.empty()) {
        reach_ = reach;
        write_text_atomically(stem.parent_path() / ("coaxial3d_n" + std::to_string(o_.bed_particles) + "_reach.csv"),
                              "friction,core_porosity\n" + rows);
      }
    }
    beds_[key] = bed;
    reason = failures_[key];
    return bed;
  }

  void predict(const Measurement& row) {
    say(row.id + ": " + row.solid + " in " + row.fluid + ", porosity " + short_num(row.porosity));
    auto skip = [&](const std::string& why) { summary_.skipped.push_back(row.id + ": " + why); };
    if (row.saturation > 0.0) return skip("wet beds are not validated yet");
    if (!materials_.has_gas(row.fluid)) return skip("no gas \"" + row.fluid + "\" in data/fluids.toml");
    const Gas& gas = materials_.gas(row.fluid);
    if (!(gas.accommodation > 0.0))
      return skip("no accommodation coefficient is on record for " + row.fluid + " (data/fluids.toml)");
    std::string reason;
    const std::optional<Bed> bed = bed_at(row.porosity, reason);
    if (!bed) return skip("the bed cannot be built at this porosity: " + reason);
    const double d = row.diameter_m.value_or(default_diameter_m), scale = d / (2.0 * bed_radius_m);
    Packing scaled = bed->packing;
    scaled.material_names = {"bed"};
    for (auto& p : scaled.particles) {
      for (double& x : p.position_m) x *= scale;
      p.radius_m *= scale;
      p.material = 0;
    }
    const fs::path csv = work_ / (row.id + ".csv"), contacts = work_ / (row.id + ".contacts.csv");
    write_packing_csv(scaled, csv);
    write_contact_forces_csv(bed->contacts, contacts);
    // The row gives k_s only: the other solid properties (the modulus matters, through the Hertz contact
    // radius) are soda-lime glass's (data/materials.toml).
    const Solid& glass = materials_.solid("glass");
    const std::string solid =
        "[solid]\nmaterial = \"bed\"\n[solid.bed]\ndensity_kg_per_m3 = " + num(glass.density_kg_per_m3) +
        "\npoisson_ratio = " + num(glass.poisson_ratio) + "\nyoungs_modulus_Pa = " + num(glass.youngs_modulus_Pa) +
        "\nconductivity_W_per_mK = " + num(row.solid_W_per_mK) +
        "\nheat_capacity_J_per_kgK = " + num(glass.heat_capacity_J_per_kgK) +
        "\n[solid.bed.source]\ndensity_kg_per_m3 = \"glass\"\npoisson_ratio = \"glass\"\n"
        "youngs_modulus_Pa = \"glass\"\nconductivity_W_per_mK = \"" +
        row.id + "\"\nheat_capacity_J_per_kgK = \"glass\"\n";
    const std::string fluid = "[fluid]\ngas = \"" + row.fluid + "\"\npressure_Pa = " + num(row.pressure_Pa) +
                              "\ntemperature_K = " + num(row.temperature_K) + "\n";
    const std::string boundary = "[boundary]\nkind = \"coaxial\"\naxis = \"z\"\nR1_m = " + num(1.5 * d) +
                                 "\nR2_m = " + num(3.5 * d) + "\nnormalize = true\n";
    const double k_g = gas.conductivity_W_per_mK.at(row.temperature_K, row.fluid + " conductivity");
    Prediction base;
    base.id = row.id;
    base.measured_W_per_mK = row.k_eff_measured_W_per_mK;
    base.ratio_s_f = row.solid_W_per_mK / k_g;
    base.extrapolated = row.extrapolated;
    base.sphere = row.shape == "sphere";
    std::vector<Prediction> preds;
    for (const auto& model : models_) {
      const std::string text = "name = \"" + row.id + "-" + model + "\"\n[packing]\nsource = \"file\"\npath = \"" +
                               csv.generic_string() + "\"\ncontacts = \"" + contacts.generic_string() + "\"\n" + solid +
                               fluid + "[conduction]\nmodel = \"" + model + "\"\n" + boundary;
      RunResult r;
      try {
        r = run_scene(parse_scene(text, row.id + " (" + model + ")", work_), materials_);
      } catch (const Error& e) {
        return skip(model + ": " + e.what());
      }
      if (!r.ok()) return skip(model + ": " + r.failure());
      Prediction p = base;
      p.model = model;
      p.predicted_W_per_mK = r.keff.k_eff_W_per_mK;
      p.uniform_medium_ratio = r.uniform_medium_ratio.value_or(1.0);
      preds.push_back(p);
    }
    // The correlations at the row's own porosity and diameter.
    correlations::ZbsInputs z;
    z.solid_W_per_mK = row.solid_W_per_mK;
    z.fluid_W_per_mK = k_g;
    z.porosity = row.porosity;
    z.particle_diameter_m = d;
    z.smoluchowski_length_m =
        correlations::smoluchowski_length_m(gas.accommodation, row.temperature_K, row.pressure_Pa,
                                            gas.molar_mass_kg_per_mol, k_g, gas.heat_capacity_J_per_kgK);
    Prediction zbs = base;
    zbs.model = "zbs";
    zbs.predicted_W_per_mK = correlations::zbs_W_per_mK(z);
    preds.push_back(zbs);
    if (const auto h = correlations::hadley_W_per_mK(row.solid_W_per_mK, k_g, row.porosity)) {
      Prediction had = base;
      had.model = "hadley";
      had.predicted_W_per_mK = *h;
      preds.push_back(had);
    }
    predictions_.insert(predictions_.end(), preds.begin(), preds.end());
    ++summary_.rows_built;
  }

  void write_outputs(const std::vector<Measurement>& rows) {
    std::ostringstream csv;
    csv << "id,model,k_eff_predicted_W_per_mK,k_eff_measured_W_per_mK,k_s_over_k_f,extrapolated,sphere,"
           "uniform_medium_ratio,k_eff_normalized_W_per_mK\n";
    for (const auto& p : predictions_)
      csv << detail::csv_field(p.id) << "," << detail::csv_field(p.model) << "," << num(p.predicted_W_per_mK) << ","
          << num(p.measured_W_per_mK) << "," << num(p.ratio_s_f) << "," << p.extrapolated << "," << p.sphere << ","
          << num(p.uniform_medium_ratio) << "," << num(p.normalized_W_per_mK()) << "\n";
    write(o_.out_dir / "validation.csv", csv.str());

    std::vector<std::string> names = models_;
    names.push_back("zbs");
    names.push_back("hadley");
    LinePlot plot;
    plot.title = "Predicted against measured k_eff (Yagi & Kunii 1957, Table 3); hollow: extrapolated or not spheres";
    plot.x_label = "k_{eff} measured (W/(m K))";
    plot.y_label = "k_{eff} predicted (W/(m K))";
    plot.log_x = plot.log_y = true;
    plot.y_from_zero = false;
    double lo = INFINITY, hi = 0.0;
    for (const auto& p : predictions_) {
      lo = std::min({lo, p.measured_W_per_mK, p.predicted_W_per_mK});
      hi = std::max({hi, p.measured_W_per_mK, p.predicted_W_per_mK});
    }
    int point_type = 4;
    for (const auto& name : names) {
      PlotSeries filled{name, {}, "points pt " + std::to_string(point_type + 1) + " ps 1.5"};
      PlotSeries hollow{name + " (hollow)", {}, "points pt " + std::to_string(point_type) + " ps 1.5"};
      for (const auto& p : predictions_)
        if (p.model == name)
          ((p.extrapolated || !p.sphere) ? hollow : filled)
              .points.emplace_back(p.measured_W_per_mK, p.predicted_W_per_mK);
      if (!filled.points.empty()) plot.series.push_back(filled);
      if (!hollow.points.empty()) plot.series.push_back(hollow);
      point_type += 2;
    }
    if (hi > 0.0) {
      for (const auto& [label, f, style] : {std::tuple{"y = x", 1.0, "lines lw 1 lc rgb 'black'"},
                                            std::tuple{"+25%", 1.25, "lines lw 1 dt 2 lc rgb 'gray'"},
                                            std::tuple{"-25%", 0.75, "lines lw 1 dt 2 lc rgb 'gray'"}})
        plot.series.push_back(PlotSeries{label, {{0.8 * lo, f * 0.8 * lo}, {1.25 * hi, f * 1.25 * hi}}, style});
      write_line_plot_png(plot, o_.out_dir / "fig10_validation.png");
      summary_.files.push_back(o_.out_dir / "fig10_validation.png");
    }
    write(o_.out_dir / "report.md", report(rows, names));
    summary_.stagnant_summary = stagnant_summary_;
  }

  struct Stats {
    std::size_t n = 0;
    double mean_abs = 0.0, rms = 0.0, worst = 0.0;
    std::string worst_id;
  };
  template <class Keep>
  Stats stats(const std::string& model, Keep keep, bool normalized = false) const {
    Stats s;
    for (const auto& p : predictions_) {
      if (p.model != model || !keep(p)) continue;
      const double e = std::log10((normalized ? p.normalized_W_per_mK() : p.predicted_W_per_mK) / p.measured_W_per_mK);
      ++s.n;
      s.mean_abs += std::abs(e);
      s.rms += e * e;
      if (std::abs(e) > std::abs(s.worst)) s.worst = e, s.worst_id = p.id;
    }
    if (s.n > 0) s.mean_abs /= static_cast<double>(s.n), s.rms = std::sqrt(s.rms / static_cast<double>(s.n));
    return s;
  }

  std::string report(const std::vector<Measurement>& rows, const std::vector<std::string>& names) const {
    std::ostringstream md;
    md << "# tpdnet validate: predicted against measured k_eff\n\n"
       << "Measured beds: data/validation/measurements.csv (" << rows.size()
       << " rows; Yagi & Kunii, AIChE J. 3 (1957) 373, Table 3, via pymrm-gallery). Each row is rebuilt as a DEM bed "
       << "of " << o_.bed_particles << " spheres (coaxial3d, 10 kg load) settled to the row's porosity in its core "
       << "(within " << porosity_tolerance << "), scaled to the row's diameter (3 mm where none is given), with the "
       << "row's k_s and glass's other properties, solved with every model with a gas path. ZBS and Hadley at the "
       << "row's porosity. Error: log10(predicted / measured).\n\n![fig10](fig10_validation.png)\n\n";
    auto table = [&](const std::string& title, auto keep, bool normalized) {
      md << "### " << title << "\n\n";
      bool any = false;
      for (const auto& name : names) any = any || stats(name, keep, normalized).n > 0;
      if (!any) {
        md << "No rows.\n\n";
        return;
      }
      md << "| model | rows | mean abs log10 | RMS log10 | worst (row, log10) |\n|---|---|---|---|---|\n";
      for (const auto& name : names) {
        const Stats s = stats(name, keep, normalized);
        if (s.n == 0) continue;
        md << "| " << name << " | " << s.n << " | " << detail::format_number(s.mean_abs, "%.3f") << " | "
           << detail::format_number(s.rms, "%.3f") << " | " << s.worst_id << ", "
           << detail::format_number(s.worst, "%+.3f") << " |\n";
      }
      md << "\n";
    };
    auto stagnant = [](const Prediction& p) { return !p.extrapolated; };
    for (const bool normalized : {false, true}) {
      if (!normalized) {
        md << "## Stagnant rows\n\n";
      } else {
        double r_lo = INFINITY, r_hi = 0.0;
        for (const auto& p : predictions_)
          if (p.uniform_medium_ratio != 1.0)
            r_lo = std::min(r_lo, p.uniform_medium_ratio), r_hi = std::max(r_hi, p.uniform_medium_ratio);
        md << "## Stagnant rows, network models normalized\n\n"
           << "Each network model's k_eff divided by what a uniform medium gives on the same bed between the same "
           << "isothermal sets ([boundary] normalize, docs/results.md \"Normalized k_eff\"): the sets are whole "
              "spheres held "
           << "isothermal, which shortens the path by the factor r";
        if (r_hi > 0.0) md << " (here " << short_num(r_lo) << " to " << short_num(r_hi) << ")";
        md << ", and the apparatus measured has no such spheres. Geometry only: no measured value enters. ZBS and "
           << "Hadley unchanged.\n\n";
      }
      table("all stagnant rows", stagnant, normalized);
      table(
          "k_s/k_f < 10", [](const Prediction& p) { return !p.extrapolated && p.ratio_s_f < 10.0; }, normalized);
      table(
          "k_s/k_f 10-100",
          [](const Prediction& p) { return !p.extrapolated && p.ratio_s_f >= 10.0 && p.ratio_s_f <= 100.0; },
          normalized);
      table(
          "k_s/k_f > 100", [](const Prediction& p) { return !p.extrapolated && p.ratio_s_f > 100.0; }, normalized);
      // The best network model on the stagnant rows against the two correlations.
      std::string best;
      double best_error = INFINITY;
      for (const auto& m : models_) {
        const Stats s = stats(m, stagnant, normalized);
        if (s.n > 0 && s.mean_abs < best_error) best = m, best_error = s.mean_abs;
      }
      const Stats z = stats("zbs", stagnant), h = stats("hadley", stagnant);
      if (!best.empty()) {
        std::ostringstream line;
        line << "Best network model on the stagnant rows" << (normalized ? ", normalized" : "") << ": **" << best
             << "**, mean abs log10 error " << detail::format_number(best_error, "%.3f") << " against ZBS "
             << detail::format_number(z.mean_abs, "%.3f") << " and Hadley " << detail::format_number(h.mean_abs, "%.3f")
             << " (" << (best_error < z.mean_abs && best_error < h.mean_abs ? "below both" : "not below both")
             << ", over " << stats(best, stagnant).n << " rows).";
        if (!stagnant_summary_.empty()) stagnant_summary_ += " ";
        stagnant_summary_ += line.str();
        md << line.str() << "\n\n";
      }
    }
    md << "## Rows extrapolated from flow experiments\n\n";
    table(
        "all extrapolated rows", [](const Prediction& p) { return p.extrapolated; }, false);
    table(
        "all extrapolated rows, network models normalized", [](const Prediction& p) { return p.extrapolated; }, true);
    md << "## Rows not built\n\n";
    if (summary_.skipped.empty()) md << "None.\n";
    for (const auto& s : summary_.skipped) md << "- " << s << "\n";
    md << "\nCaveats: the solids are not spheres (sand, coal, pellets, cylinders, broken solids), while every "
       << "network model here describes spheres and every bed is one of settled spheres at the row's porosity; ZBS "
       << "and Hadley were fitted to measured beds of this kind, which is where a correlation can beat a model of "
       << "the bed's geometry. The solid modulus is glass's for every row (the source gives none; it enters "
       << "through the Hertz contact radius only).";
    double a_lo = INFINITY, a_hi = 0.0;
    for (const auto& p : predictions_)
      if (!p.extrapolated) a_lo = std::min(a_lo, p.ratio_s_f), a_hi = std::max(a_hi, p.ratio_s_f);
    if (a_hi > 0.0)
      md << " The stagnant rows built span k_s/k_f " << short_num(a_lo) << " to " << short_num(a_hi)
         << " (the pair models leave the Hashin-Shtrikman bounds below about 10; see docs/models.md).";
    md << "\n";
    return md.str();
  }

  void write(const fs::path& path, const std::string& text) {
    write_text_atomically(path, text);
    summary_.files.push_back(path);
  }

  const ValidateOptions& o_;
  const MaterialLibrary& materials_;
  fs::path work_;
  std::vector<std::string> models_;
  std::map<long, std::optional<Bed>> beds_;
  std::map<long, std::string> failures_;
  FrictionTrials trials_;                           // settles by friction, shared by the porosity searches
  std::optional<std::pair<double, double>> reach_;  // core porosity at friction 0 and 1
  std::vector<Prediction> predictions_;
  ValidationSummary summary_;
  mutable std::string stagnant_summary_;
};

}  // namespace

ValidationSummary run_validation(const ValidateOptions& options, const MaterialLibrary& materials) {
  return Validation(options, materials).run();
}

}  // namespace tpdnet
