// The figure set: scenes built around the shipped packings, sweeps and load series, CSV + PNG per
// figure, temperature snapshots, and report.md.
#include "apps/figures.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "apps/validate.hpp"
#include "base/atomic_file.hpp"
#include "base/csv.hpp"
#include "base/format.hpp"
#include "output/plot.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/dem/generators.hpp"
#include "tpdnet/output/results.hpp"
#include "tpdnet/output/sweep_output.hpp"
#include "tpdnet/physics/conduction_model.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/run/sweep.hpp"
#include "tpdnet/scene/scene.hpp"

namespace tpdnet {

namespace fs = std::filesystem;

const std::vector<double>& figure_loads_2d_kg() {
  static const std::vector<double> loads{2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 165.0};  // seed Table 1: 1.5-165 kg
  return loads;
}
const std::vector<double>& figure_loads_3d_kg() {
  static const std::vector<double> loads{2.0, 10.0, 50.0};
  return loads;
}

namespace {

std::string num(double x) { return detail::format_number(x, "%.17g"); }
std::string load_name(double kg) { return detail::format_number(kg, "%g") + "kg"; }

std::string bed2d_stem(double kg, dem::LoadDirection d) {
  return "bed2d_ss304_" + load_name(kg) + "_" + dem::to_string(d);
}
std::string bed3d_stem(double kg) { return "coaxial3d_ss304_" + load_name(kg); }

// The fluid part of a scene.
struct Fluid {
  std::string label;
  std::string toml;  // the [fluid] table's body
};
const Fluid vacuum{"vacuum", "gas = \"vacuum\"\n"};
const Fluid air{"air 1 atm", "gas = \"air\"\npressure_Pa = 101325.0\n"};
const Fluid wet{"water bridges (20 deg) + air",
                "gas = \"air\"\npressure_Pa = 101325.0\nliquid = \"water\"\nfilling_angle_deg = 20.0\n"};

class Figures {
 public:
  Figures(const FigureOptions& o, const MaterialLibrary& m) : o_(o), materials_(m) {
    fs::create_directories(o_.out_dir);
    work_ = fs::absolute(o_.out_dir / "work");
    fs::create_directories(work_);
  }

  FigureSummary run() {
    const auto t0 = std::chrono::steady_clock::now();
    ensure_2d_beds();
    fig4_snapshots();
    fig5_pressure_2d();
    fig6_pressure_3d();
    fig7_saturation_3d();
    fig8_9_load_2d();
    fig_models_bed_3d();
    fig_models_pressure_3d();
    fig10_validation();
    report();
    fs::remove_all(work_);
    summary_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return summary_;
  }

 private:
  void say(const std::string& line) const {
    if (o_.progress) o_.progress(line);
  }
  fs::path packing(const std::string& stem) const { return fs::absolute(o_.data_dir / "packings" / (stem + ".csv")); }
  fs::path contacts(const std::string& stem) const {
    return fs::absolute(o_.data_dir / "packings" / (stem + ".contacts.csv"));
  }

  // A scene reading a packing and its contact forces, with a fluid and a boundary.
  Scene scene(const fs::path& bed, const fs::path& forces, const Fluid& fluid, const std::string& boundary,
              const std::string& name, const std::string& model = "vargas2002") const {
    if (!fs::exists(bed)) throw Error(bed.string(), "missing packing: run scripts/make-packings.sh");
    const std::string text = "name = \"" + name + "\"\n[packing]\nsource = \"file\"\npath = \"" + bed.generic_string() +
                             "\"\ncontacts = \"" + forces.generic_string() + "\"\n[fluid]\n" + fluid.toml +
                             "[conduction]\nmodel = \"" + model + "\"\n" +
                             boundary;  // the seed's figures: the seed's model
    return parse_scene(text, name + " (figures)", work_);
  }
  static std::string slab_y() { return "[boundary]\nkind = \"slab\"\naxis = \"y\"\nhot_K = 310.0\ncold_K = 300.0\n"; }
  // The seed's co-axial set-up: a hot core of radius R1 and a cold shell beyond R2 (2 diameters each).
  static std::string coaxial() {
    return "[boundary]\nkind = \"coaxial\"\naxis = \"z\"\nhot_K = 310.0\ncold_K = 300.0\nR1_m = 0.012\nR2_m = 0.054\n";
  }

  // The shipped steel bed as a glass bed (in the work folder, written once): the same geometry and forces.
  fs::path glass_copy(const std::string& stem) const {
    const fs::path glass_bed = work_ / (stem + "_as_glass.csv");
    if (fs::exists(glass_bed)) return glass_bed;
    Packing p = read_packing_csv(packing(stem), "ss304");
    p.material_names = {"glass"};
    for (auto& q : p.particles) q.material = 0;
    write_packing_csv(p, glass_bed);
    return glass_bed;
  }

  RunResult solve(const Scene& s) const {
    RunResult r = run_scene(s, materials_);
    if (!r.ok()) throw Error(s.source, "solve failed: " + r.failure());
    return r;
  }

  void wrote(const fs::path& p) { summary_.files.push_back(p); }

  void write_csv(const fs::path& path, const std::string& text) {
    write_text_atomically(path, text);
    wrote(path);
  }

  void write_plot(const LinePlot& plot, const fs::path& path) {
    write_line_plot_png(plot, path);
    wrote(path);
  }

  void ensure_2d_beds() {
    for (double kg : figure_loads_2d_kg())
      for (auto d : {dem::LoadDirection::parallel, dem::LoadDirection::perpendicular}) {
        const std::string stem = bed2d_stem(kg, d);
        if (fs::exists(packing(stem)) && fs::exists(contacts(stem))) continue;
        if (!o_.settle_missing) throw Error(packing(stem).string(), "missing packing: run scripts/make-packings.sh");
        say("settling " + stem + " by DEM (saved to " + packing(stem).string() + ")");
        dem::BedSpec spec;  // the seed's 2-D bed: 32 x 36 hexagonal, 5% removed, seed 1 (as the .dem.toml scenes)
        spec.load_N = kg * 9.80665;
        spec.direction = d;
        const dem::GeneratedBed bed = dem::generate_bed(spec, materials_.solid("ss304"), dem::DemSettings{});
        if (!bed.summary.settle.converged) throw Error(stem, "the DEM bed did not settle");
        write_packing_csv(bed.packing, packing(stem));
        write_contact_forces_csv(bed.contacts, contacts(stem));
      }
  }

  // Seed fig. 4: the steady temperature field of each bed.
  void fig4_snapshots() {
    say("fig. 4: temperature fields");
    const std::string s2 = bed2d_stem(10.0, dem::LoadDirection::parallel);
    const RunResult r2 = solve(scene(packing(s2), contacts(s2), air, slab_y(), "fig4-2d"));
    DiscPlot p2;
    p2.title = "Steady temperature, 2-D SS-304 bed, 10 kg parallel load, air 1 atm (hot bottom row, cold top row)";
    p2.x_label = "x (m)", p2.y_label = "y (m)", p2.colour_label = "T (K)";
    for (std::size_t v = 0; v < r2.network.node_count(); ++v) {
      const Particle& q = r2.packing->particles[static_cast<std::size_t>(r2.network.particle[v])];
      p2.discs.push_back({q.position_m[0], q.position_m[1], q.radius_m, r2.network.cold_K + r2.final_rise_K()[v]});
    }
    write_disc_plot_png(p2, o_.out_dir / "fig4_temperature_2d.png");
    wrote(o_.out_dir / "fig4_temperature_2d.png");
    write_temperatures_csv(r2, o_.out_dir / "fig4_temperature_2d.csv");
    wrote(o_.out_dir / "fig4_temperature_2d.csv");

    const std::string s3 = bed3d_stem(10.0);
    const RunResult r3 = solve(scene(packing(s3), contacts(s3), air, coaxial(), "fig4-3d"));
    double z_lo = 1e300, z_hi = -1e300;
    for (const auto& q : r3.packing->particles)
      z_lo = std::min(z_lo, q.position_m[2]), z_hi = std::max(z_hi, q.position_m[2]);
    const double z_mid = 0.5 * (z_lo + z_hi);
    DiscPlot p3;
    p3.title = "Steady temperature, 3-D SS-304 bed, 10 kg, air 1 atm: spheres within one radius of mid-height";
    p3.x_label = "x (m)", p3.y_label = "y (m)", p3.colour_label = "T (K)";
    for (std::size_t v = 0; v < r3.network.node_count(); ++v) {
      const Particle& q = r3.packing->particles[static_cast<std::size_t>(r3.network.particle[v])];
      const double dz = q.position_m[2] - z_mid;
      if (std::abs(dz) >= q.radius_m) continue;
      const double cut = std::sqrt(q.radius_m * q.radius_m - dz * dz);  // the sphere's section in the plane
      p3.discs.push_back({q.position_m[0], q.position_m[1], cut, r3.network.cold_K + r3.final_rise_K()[v]});
    }
    write_disc_plot_png(p3, o_.out_dir / "fig4_temperature_3d_slice.png");
    wrote(o_.out_dir / "fig4_temperature_3d_slice.png");
    keff_2d_air_ = r2.keff.k_eff_W_per_mK;
    keff_3d_air_ = r3.keff.k_eff_W_per_mK;
  }

  SweepResult sweep(const Scene& base, const std::string& key, SweepSpacing spacing, const std::string& range) const {
    SweepSpec spec;
    spec.key = key;
    spec.spacing = spacing;
    spec.values = parse_sweep_range(range, spacing);
    SweepResult s = run_sweep(base, materials_, spec);
    for (const auto& r : s.rows)
      if (!r.ok) throw Error(base.source, "sweep point " + num(r.value) + " failed: " + r.message);
    return s;
  }

  // Seed fig. 5: the 2-D bed against gas pressure for air, CO2 and helium.
  void fig5_pressure_2d() {
    say("fig. 5: 2-D bed against gas pressure (air, CO2, helium)");
    const std::string stem = bed2d_stem(10.0, dem::LoadDirection::parallel);
    LinePlot plot;
    plot.title = "Fig. 5 analogue: 2-D SS-304 bed (10 kg, parallel) against gas pressure";
    plot.x_label = "gas pressure (Pa)";
    plot.y_label = "k_{eff} (W/(m K))";
    plot.log_x = true;
    std::ostringstream csv;
    csv << "gas,pressure_Pa,k_eff_W_per_mK,contact,gas_fraction,zbs_W_per_mK\n";
    for (const char* gas : {"air", "co2", "helium"}) {
      Scene s = scene(packing(stem), contacts(stem),
                      Fluid{gas, std::string("gas = \"") + gas + "\"\npressure_Pa = 101325.0\n"}, slab_y(),
                      std::string("fig5-") + gas);
      const SweepResult sw = sweep(s, "fluid.pressure_Pa", SweepSpacing::log, "1:101325:13");
      PlotSeries net{std::string("tpdnet, ") + gas, {}, "linespoints lw 2 pt 7"};
      PlotSeries zbs{std::string("ZBS, ") + gas, {}, "lines lw 1 dt 2"};
      for (const auto& r : sw.rows) {
        net.points.emplace_back(r.value, r.keff.k_eff_W_per_mK);
        zbs.points.emplace_back(r.value, r.correlations.zbs_W_per_mK);
        csv << gas << "," << num(r.value) << "," << num(r.keff.k_eff_W_per_mK) << "," << num(r.keff.breakdown.contact)
            << "," << num(r.keff.breakdown.gas) << "," << num(r.correlations.zbs_W_per_mK) << "\n";
      }
      fig5_[gas] = {sw.rows.front().keff.k_eff_W_per_mK, sw.rows.back().keff.k_eff_W_per_mK,
                    sw.rows.back().correlations.zbs_W_per_mK};
      plot.series.push_back(net);
      plot.series.push_back(zbs);
    }
    write_csv(o_.out_dir / "fig5_pressure_2d.csv", csv.str());
    write_plot(plot, o_.out_dir / "fig5_pressure_2d.png");
  }

  // k_eff against air pressure on a log axis.
  static LinePlot against_air_pressure(const std::string& title) {
    LinePlot plot;
    plot.title = title;
    plot.x_label = "air pressure (Pa)";
    plot.y_label = "k_{eff} (W/(m K))";
    plot.log_x = true;
    return plot;
  }
  // A sweep's ZBS values as a dashed line.
  static PlotSeries zbs_line(const std::string& label, const SweepResult& sw) {
    PlotSeries zbs{label, {}, "lines lw 1 dt 2 lc rgb 'black'"};
    for (const auto& r : sw.rows) zbs.points.emplace_back(r.value, r.correlations.zbs_W_per_mK);
    return zbs;
  }

  // Seed fig. 6: the 3-D bed against air pressure at three loads.
  void fig6_pressure_3d() {
    say("fig. 6: 3-D bed against air pressure at three loads");
    LinePlot plot =
        against_air_pressure("Fig. 6 analogue: 3-D SS-304 co-axial bed in air against pressure, three loads");
    std::ostringstream csv;
    csv << "load_kg,pressure_Pa,k_eff_W_per_mK,contact,gas_fraction,zbs_W_per_mK\n";
    for (double kg : figure_loads_3d_kg()) {
      const std::string stem = bed3d_stem(kg);
      const SweepResult sw = sweep(scene(packing(stem), contacts(stem), air, coaxial(), "fig6-" + load_name(kg)),
                                   "fluid.pressure_Pa", SweepSpacing::log, "1:101325:11");
      PlotSeries net{"tpdnet, " + load_name(kg), {}, "linespoints lw 2 pt 7"};
      for (const auto& r : sw.rows) {
        net.points.emplace_back(r.value, r.keff.k_eff_W_per_mK);
        csv << kg << "," << num(r.value) << "," << num(r.keff.k_eff_W_per_mK) << "," << num(r.keff.breakdown.contact)
            << "," << num(r.keff.breakdown.gas) << "," << num(r.correlations.zbs_W_per_mK) << "\n";
      }
      plot.series.push_back(net);
      if (kg == 10.0) plot.series.push_back(zbs_line("ZBS (no load dependence)", sw));
    }
    write_csv(o_.out_dir / "fig6_pressure_3d.csv", csv.str());
    write_plot(plot, o_.out_dir / "fig6_pressure_3d.png");
  }

  // The seed's 3-D trend with pressure (fig. 6, 10 kg) by the two models auto chooses from, with ZBS, and the
  // resolved reference stored in data/reference/resolved_pressure_3d.csv (the bed's contacts as links; its
  // points outside the asymptotic range drawn open: their estimates are guesses).
  void fig_models_pressure_3d() {
    say("models against air pressure, 3-D bed");
    LinePlot plot = against_air_pressure(
        "3-D SS-304 co-axial bed (10 kg) in air against pressure: vargas2002 (the seed's) and radical_face");
    std::ostringstream csv;
    csv << "model,pressure_Pa,k_eff_W_per_mK,gas_fraction,zbs_W_per_mK\n";
    const std::string stem = bed3d_stem(10.0);
    for (const char* model : {"vargas2002", "radical_face"}) {
      const SweepResult sw =
          sweep(scene(packing(stem), contacts(stem), air, coaxial(), "pressure-" + std::string(model), model),
                "fluid.pressure_Pa", SweepSpacing::log, "0.1:101325:13");
      PlotSeries net{model, {}, "linespoints lw 2 pt 7"};
      for (const auto& r : sw.rows) {
        net.points.emplace_back(r.value, r.keff.k_eff_W_per_mK);
        csv << model << "," << num(r.value) << "," << num(r.keff.k_eff_W_per_mK) << "," << num(r.keff.breakdown.gas)
            << "," << num(r.correlations.zbs_W_per_mK) << "\n";
      }
      plot.series.push_back(net);
      if (std::string(model) == "radical_face") plot.series.push_back(zbs_line("ZBS", sw));
    }
    const fs::path reference = o_.data_dir / "reference" / "resolved_pressure_3d.csv";
    if (fs::exists(reference)) {
      detail::CsvReader in(reference);
      const int p = in.required_column("pressure_Pa"), k = in.required_column("k_eff_W_per_mK"),
                a = in.required_column("asymptotic");
      PlotSeries settled{"resolved, contacts as links", {}, "points pt 7 ps 2 lc rgb 'black'"};
      PlotSeries guessed{"resolved, levels not asymptotic", {}, "points pt 6 ps 2 lc rgb 'black'"};
      while (in.next())
        (in.integer(a, "asymptotic") != 0 ? settled : guessed)
            .points.emplace_back(in.number(p, "pressure_Pa"), in.number(k, "k_eff_W_per_mK"));
      plot.series.push_back(settled);
      plot.series.push_back(guessed);
    }
    write_csv(o_.out_dir / "models_pressure_3d.csv", csv.str());
    write_plot(plot, o_.out_dir / "models_pressure_3d.png");
  }

  // Seed fig. 7: the 3-D bed against liquid saturation, water/glycerin/ethanol on glass and SS-304.
  void fig7_saturation_3d() {
    say("fig. 7: 3-D bed against liquid saturation");
    const std::string stem = bed3d_stem(10.0);
    // The glass bed re-uses the steel bed's settled geometry and forces: under a quasi-static load the
    // forces follow from the load and the geometry, not the modulus (tests/test_dem.cpp checks this), and
    // the conduction uses glass's own modulus and conductivity.
    const fs::path glass_bed = glass_copy(stem);
    LinePlot plot;
    plot.title = "Fig. 7 analogue: 3-D co-axial bed (10 kg) with pendular bridges in air, against saturation";
    plot.x_label = "liquid saturation (liquid volume / pore volume)";
    plot.y_label = "k_{eff} (W/(m K))";
    plot.log_y = true;
    std::ostringstream csv;
    csv << "solid,liquid,filling_angle_deg,saturation,k_eff_W_per_mK,contact,gas_fraction,liquid_fraction\n";
    for (const auto& [solid, bed] : {std::pair<std::string, fs::path>{"ss304", packing(stem)}, {"glass", glass_bed}})
      for (const char* liquid : {"water", "glycerin", "ethanol"}) {
        const Fluid f{liquid, std::string("gas = \"air\"\npressure_Pa = 101325.0\nliquid = \"") + liquid +
                                  "\"\nfilling_angle_deg = 10.0\n"};
        const SweepResult sw = sweep(scene(bed, contacts(stem), f, coaxial(), "fig7-" + solid + "-" + liquid),
                                     "fluid.filling_angle_deg", SweepSpacing::lin, "6:40:12");
        PlotSeries net{
            solid + ", " + liquid, {}, solid == "glass" ? "linespoints lw 2 pt 6 dt 2" : "linespoints lw 2 pt 7"};
        for (const auto& r : sw.rows) {
          net.points.emplace_back(r.fluid.saturation, r.keff.k_eff_W_per_mK);
          csv << solid << "," << liquid << "," << num(r.value) << "," << num(r.fluid.saturation) << ","
              << num(r.keff.k_eff_W_per_mK) << "," << num(r.keff.breakdown.contact) << "," << num(r.keff.breakdown.gas)
              << "," << num(r.keff.breakdown.liquid) << "\n";
        }
        plot.series.push_back(net);
      }
    write_csv(o_.out_dir / "fig7_saturation_3d.csv", csv.str());
    write_plot(plot, o_.out_dir / "fig7_saturation_3d.png");
  }

  // Seed figs. 8 and 9: the 2-D bed against load, parallel and perpendicular, and the mechanism fractions.
  void fig8_9_load_2d() {
    say("figs. 8 and 9: 2-D bed against load");
    LinePlot k_plot, f_plot;
    k_plot.title = "Fig. 8 analogue: 2-D SS-304 bed against load, parallel (solid) and perpendicular (dashed)";
    k_plot.x_label = "load (kg)";
    k_plot.y_label = "k_{eff} (W/(m K))";
    k_plot.log_x = k_plot.log_y = true;
    f_plot.title = "Fig. 9 analogue: fractions of the heat through contacts, gas and liquid (2-D, parallel load)";
    f_plot.x_label = "load (kg)";
    f_plot.y_label = "fraction of the heat flow (-)";
    f_plot.log_x = true;
    std::ostringstream csv;
    csv << "direction,load_kg,fluid,k_eff_W_per_mK,contact,gas_fraction,liquid_fraction\n";
    for (auto d : {dem::LoadDirection::parallel, dem::LoadDirection::perpendicular})
      for (const Fluid* f : {&vacuum, &air, &wet}) {
        PlotSeries k{dem::to_string(d) + ", " + f->label,
                     {},
                     d == dem::LoadDirection::parallel ? "linespoints lw 2 pt 7" : "linespoints lw 2 pt 6 dt 2"};
        PlotSeries contact{"contact (" + f->label + ")", {}, "linespoints lw 2 pt 7"};
        PlotSeries gas{"gas (" + f->label + ")", {}, "linespoints lw 2 pt 5"};
        PlotSeries liquid{"liquid (" + f->label + ")", {}, "linespoints lw 2 pt 9"};
        for (double kg : figure_loads_2d_kg()) {
          const std::string stem = bed2d_stem(kg, d);
          const RunResult r = solve(scene(packing(stem), contacts(stem), *f, slab_y(), "fig8-" + stem));
          const Breakdown& b = r.keff.breakdown;
          k.points.emplace_back(kg, r.keff.k_eff_W_per_mK);
          contact.points.emplace_back(kg, b.contact);
          gas.points.emplace_back(kg, b.gas);
          liquid.points.emplace_back(kg, b.liquid);
          csv << dem::to_string(d) << "," << kg << "," << f->label << "," << num(r.keff.k_eff_W_per_mK) << ","
              << num(b.contact) << "," << num(b.gas) << "," << num(b.liquid) << "\n";
        }
        k_plot.series.push_back(k);
        if (d == dem::LoadDirection::parallel && f != &vacuum) {
          f_plot.series.push_back(contact);
          f_plot.series.push_back(gas);
          if (f == &wet) f_plot.series.push_back(liquid);
        }
      }
    write_csv(o_.out_dir / "fig8_load_2d.csv", csv.str());
    write_csv(o_.out_dir / "fig9_fractions_2d.csv", csv.str());
    write_plot(k_plot, o_.out_dir / "fig8_load_2d.png");
    write_plot(f_plot, o_.out_dir / "fig9_fractions_2d.png");
  }

  // The conduction models side by side: k_eff/k_f against k_s/k_f on the shipped 3-D bed in air at 1 atm
  // (the solid's conductivity varied, the glass bed's geometry and forces kept), with ZBS, Hadley and the
  // Hashin-Shtrikman bounds at the bed's porosity.
  void fig_models_bed_3d() {
    say("models: k_eff/k_f against k_s/k_f on the 3-D bed, every model with a gas path");
    const std::string stem = bed3d_stem(10.0);
    const fs::path glass_bed = glass_copy(stem);
    const std::vector<double> ratios{1.5, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0, 10000.0};
    LinePlot plot;
    plot.title = "Conduction models: 3-D co-axial bed (10 kg) in air at 1 atm, k_s varied";
    plot.x_label = "k_s / k_f";
    plot.y_label = "k_{eff} / k_f";
    plot.log_x = true;
    plot.log_y = true;
    plot.y_from_zero = false;
    std::ostringstream csv;
    csv << "model,k_s_over_k_f,k_eff_over_k_f,k_eff_W_per_mK,porosity,near_pairs\n";
    PlotSeries zbs{"ZBS", {}, "lines lw 1 dt 2 lc rgb 'black'"}, hadley{"Hadley", {}, "lines lw 1 dt 4 lc rgb 'black'"};
    PlotSeries lo{"Hashin-Shtrikman lower", {}, "lines lw 1 lc rgb 'gray'"},
        hi{"Hashin-Shtrikman upper", {}, "lines lw 1 lc rgb 'gray'"};
    for (const auto& model : conduction_model_names()) {
      if (!make_conduction_model(model)->info().has_gas_path) continue;
      PlotSeries net{model, {}, "linespoints lw 2 pt 7"};
      for (double ratio : ratios) {
        const double k_f = 0.0262;  // air, 300 K (data/fluids.toml); the run's own value is used below
        const std::string text =
            "name = \"models-" + model + "\"\n[packing]\nsource = \"file\"\npath = \"" + glass_bed.generic_string() +
            "\"\ncontacts = \"" + contacts(stem).generic_string() +
            "\"\n[solid]\nmaterial = \"glass\"\nconductivity_W_per_mK = " + num(ratio * k_f) +
            "\n[fluid]\ngas = \"air\"\npressure_Pa = 101325.0\ntemperature_K = 300.0\n[conduction]\nmodel = \"" +
            model + "\"\n" + coaxial();
        const RunResult r = solve(parse_scene(text, "models-" + model + " (figures)", work_));
        const double kf = r.fluid.gas_conductivity_W_per_mK;
        net.points.emplace_back(ratio, r.keff.k_eff_W_per_mK / kf);
        csv << model << "," << num(ratio) << "," << num(r.keff.k_eff_W_per_mK / kf) << "," << num(r.keff.k_eff_W_per_mK)
            << "," << num(r.porosity.porosity) << "," << r.near_pairs->size() << "\n";
        models_[model].push_back(r.keff.k_eff_W_per_mK / kf);
        if (model == "vargas2002") {
          const CorrelationReport& c = r.correlations;
          zbs.points.emplace_back(ratio, c.zbs_W_per_mK / kf);
          if (c.hadley_W_per_mK) hadley.points.emplace_back(ratio, *c.hadley_W_per_mK / kf);
          lo.points.emplace_back(ratio, c.hashin_shtrikman_lower_W_per_mK / kf);
          hi.points.emplace_back(ratio, c.hashin_shtrikman_upper_W_per_mK / kf);
          for (const auto& [name, value] : {std::pair<std::string, double>{"zbs", c.zbs_W_per_mK},
                                            {"hadley", c.hadley_W_per_mK.value_or(NAN)},
                                            {"hashin_shtrikman_lower", c.hashin_shtrikman_lower_W_per_mK},
                                            {"hashin_shtrikman_upper", c.hashin_shtrikman_upper_W_per_mK}}) {
            csv << name << "," << num(ratio) << "," << num(value / kf) << "," << num(value) << "," << num(c.porosity)
                << ",\n";
            models_[name].push_back(value / kf);
          }
          models_porosity_ = c.porosity;
        }
      }
      plot.series.push_back(net);
    }
    for (auto* s : {&zbs, &hadley, &lo, &hi}) plot.series.push_back(*s);
    models_ratios_ = ratios;
    write_csv(o_.out_dir / "models_bed_3d.csv", csv.str());
    write_plot(plot, o_.out_dir / "models_bed_3d.png");
  }

  // Seed fig. 10 from the cached validation beds (tpdnet validate settles missing ones; here they are
  // listed as not built).
  void fig10_validation() {
    say("fig. 10: measured beds against every gas model (cached validation beds)");
    ValidateOptions v;
    v.data_dir = o_.data_dir;
    v.out_dir = o_.out_dir / "validation";
    v.settle_missing = false;
    validation_ = run_validation(v, materials_);
    for (const auto& f : validation_.files) wrote(f);
  }

  void report() {
    std::ostringstream md;
    md << "# tpdnet: the seed's figures, regenerated\n\n"
       << "Generated by `tpdnet figures --out " << o_.out_dir.filename().string() << "` from the DEM packings in "
       << "data/packings/ (SS-304 spheres of radius 3 mm; the 2-D bed of 1095 spheres one particle deep, the 3-D "
       << "co-axial bed of 10 000). Seed: W. L. Vargas and J. J. McCarthy, Int. J. Heat Mass Transfer 45 (2002).\n"
       << "Every figure has its data beside it as CSV.\n\n";
    md << "## Temperature fields (seed fig. 4)\n\n![2-D](fig4_temperature_2d.png)\n\n![3-D "
          "slice](fig4_temperature_3d_slice.png)\n\n"
       << "k_eff in air at 1 atm: 2-D bed " << detail::format_number(keff_2d_air_, "%.4g") << " W/(m K), 3-D bed "
       << detail::format_number(keff_3d_air_, "%.4g") << " W/(m K).\n\n";
    md << "## Gas pressure, 2-D bed (seed fig. 5)\n\n![fig5](fig5_pressure_2d.png)\n\n"
       << "| gas | k_eff at 1 Pa | k_eff at 1 atm | ZBS at 1 atm |\n|---|---|---|---|\n";
    for (const auto& [gas, v] : fig5_)
      md << "| " << gas << " | " << detail::format_number(v[0], "%.4g") << " | " << detail::format_number(v[1], "%.4g")
         << " | " << detail::format_number(v[2], "%.4g") << " |\n";
    md << "\nThe seed draws Masamune and Smith's correlation (its eq. 21) through these points; that needs two "
       << "bed parameters (alpha and the film ratio) which the seed does not print, so it is not drawn here. "
       << "Zehner-Bauer-Schluender (VDI Heat Atlas form with the Smoluchowski correction) is drawn instead.\n\n";
    md << "## Gas pressure at three loads, 3-D bed (seed fig. 6)\n\n![fig6](fig6_pressure_3d.png)\n\n";
    md << "## Liquid saturation, 3-D bed (seed fig. 7)\n\n![fig7](fig7_saturation_3d.png)\n\n"
       << "Filling angles 6 to 40 degrees (the printed liquid-area formula, seed eq. 14, turns negative below about 5 "
          "degrees at these contact radii), converted to saturation through the toroidal bridge volume. The glass "
       << "bed re-uses the steel bed's settled geometry and contact forces (quasi-static forces depend on the load "
       << "and the geometry, not on the modulus); its conduction uses glass's own modulus and conductivity. "
       << "Bridges on steel push the contact Biot number past the network model's small-Biot assumption, so the "
       << "wet steel values are over-predicted (runs warn).\n\n";
    md << "## Load, 2-D bed (seed figs. 8 and 9)\n\n![fig8](fig8_load_2d.png)\n\n![fig9](fig9_fractions_2d.png)\n\n";
    md << "## Conduction models (beyond the seed)\n\n![models](models_bed_3d.png)\n\n"
       << "The shipped 3-D bed (10 kg; its geometry and forces, the solid's conductivity varied) in air at 1 atm, "
       << "k_eff/k_f for every model with a gas path (`tpdnet models`), with ZBS, Hadley and the Hashin-Shtrikman "
       << "bounds at the bed's porosity " << detail::format_number(models_porosity_, "%.3f")
       << " (in the cylinder the spheres fill). Figures 4-9 use vargas2002, the seed's model. The same models "
       << "against the resolved solve on unit cells: models_3d.png (scripts/models-figure.py).\n\n| k_s/k_f |";
    for (const auto& [name, v] : models_) md << " " << name << " |";
    md << "\n|---|";
    for (std::size_t k = 0; k < models_.size(); ++k) md << "---|";
    md << "\n";
    for (std::size_t i = 0; i < models_ratios_.size(); ++i) {
      md << "| " << detail::format_number(models_ratios_[i], "%g") << " |";
      for (const auto& [name, v] : models_) md << " " << detail::format_number(v[i], "%.3g") << " |";
      md << "\n";
    }
    md << "\nEach model holds over the range `tpdnet models` states; outside it the table shows how far it goes "
       << "wrong (below k_s/k_f of about 10 the pair models leave the bounds, which there are only a few percent "
       << "apart).\n\n";
    md << "## Pressure by the two default models (beyond the seed)\n\n![pressure](models_pressure_3d.png)\n\n"
       << "The fig. 6 bed (10 kg) in air from 0.1 Pa to 1 atm by vargas2002 (the seed's, auto on 2-D beds) and "
       << "radical_face (auto on 3-D beds), with ZBS, and the resolved solve of the same bed with its contacts as "
       << "links from 100 Pa to 1 atm (data/reference/resolved_pressure_3d.csv; open circles: levels not "
       << "asymptotic, their estimates of 3-6% guesses): radical_face lies -0.9% to +3.5% from it, the seed's lens "
       << "+34% to -21%. radical_face takes Kennard's jump by each flux tube's own gap, and its rise spans 1 Pa to "
       << "about 1 atm (ZBS's 1 Pa to a few 10 kPa); the seed's lens saturates near 1 kPa.\n\n";
    md << "## Predicted against measured (seed fig. 10)\n\n![fig10](validation/fig10_validation.png)\n\n"
       << validation_.rows_built << " of " << validation_.rows << " measured rows built (Yagi & Kunii 1957, "
       << "Table 3; data/validation/measurements.csv). " << validation_.stagnant_summary << " Statistics by model, "
       << "band and row, and the rows not built with the reason: [validation/report.md](validation/report.md).\n\n";
    md << "## Where tpdnet deviates, and why\n\n"
       << "- vargas2002 (figures 4-9) counts only the force-carrying pairs of a DEM bed and has nothing in series "
       << "for the heat's way through the particle: as k_s/k_f falls it over-predicts, past the Hashin-Shtrikman "
       << "upper bound for glass in helium (runs warn). The other models (table above) add the near pairs apart "
       << "and the particle's own resistance.\n"
       << "- The runs report the Biot number H_t/(pi k_s r) and warn above 0.1 for models without an interior.\n";
    write_text_atomically(o_.out_dir / "report.md", md.str());
    wrote(o_.out_dir / "report.md");
  }

  const FigureOptions& o_;
  const MaterialLibrary& materials_;
  fs::path work_;
  FigureSummary summary_;
  std::map<std::string, std::array<double, 3>> fig5_;
  double keff_2d_air_ = 0.0, keff_3d_air_ = 0.0;
  std::map<std::string, std::vector<double>> models_;  // k_eff/k_f per model (and correlation) over models_ratios_
  std::vector<double> models_ratios_;
  ValidationSummary validation_;
  double models_porosity_ = 0.0;
};

}  // namespace

FigureSummary make_figures(const FigureOptions& options, const MaterialLibrary& materials) {
  if (options.out_dir.empty()) throw Error("tpdnet figures", "an output folder is required");
  Figures f(options, materials);
  return f.run();
}

}  // namespace tpdnet
