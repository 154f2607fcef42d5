// Implementation of the tpdnet commands: parse the scene, run it, write the outputs.
#include "cli/commands.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "apps/compare.hpp"
#include "apps/figures.hpp"
#include "apps/validate.hpp"
#include "base/atomic_file.hpp"
#include "base/format.hpp"
#include "scene/scene_bed.hpp"
#include "solvers/parallel.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/bed/materials.hpp"
#include "tpdnet/network/contacts.hpp"
#include "tpdnet/output/resolve_output.hpp"
#include "tpdnet/output/results.hpp"
#include "tpdnet/output/sweep_output.hpp"
#include "tpdnet/output/transient_output.hpp"
#include "tpdnet/output/vtk_output.hpp"
#include "tpdnet/physics/conduction_model.hpp"
#include "tpdnet/resolve/resolve.hpp"
#include "tpdnet/run/keff_tensor.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/run/sweep.hpp"
#include "tpdnet/scene/scene.hpp"
#include "tpdnet/scene/scene_keys.hpp"

namespace tpdnet::cli {

namespace {

// A progress line for DEM settling on a terminal (stderr); nothing when stderr is not a terminal.
dem::SettleProgressFn settle_progress() {
  if (::isatty(STDERR_FILENO) == 0) return {};
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  return [last](const dem::SettleProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(250)) return;
    *last = now;
    if (p.target_stress_Pa > 0.0)
      std::fprintf(stderr, "\rDEM step %ld  t %.4g s  kinetic %.2e  unbalanced %.2e  stress %.5g / %.5g Pa   ", p.step,
                   p.time_s, p.kinetic_ratio, p.force_ratio, p.stress_Pa, p.target_stress_Pa);
    else
      std::fprintf(stderr, "\rDEM step %ld  t %.4g s  kinetic %.2e  unbalanced %.2e  piston %.5g / %.5g N   ", p.step,
                   p.time_s, p.kinetic_ratio, p.force_ratio, p.piston_force_N, p.load_N);
    std::fflush(stderr);
  };
}

// A progress line for a transient or explicit run on a terminal: the time reached of t_end_s (with
// until_steady, its limit); nothing when stderr is not a terminal or the run is steady.
TimeProgressFn time_progress(const Scene& scene) {
  if (::isatty(STDERR_FILENO) == 0 || scene.solve.mode == SolveMode::steady) return {};
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  const double t_end_s = scene.solve.t_end_s;
  const char* what = scene.solve.mode == SolveMode::transient ? "transient" : "explicit";
  return [last, t_end_s, what](double t_s) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(250)) return;
    *last = now;
    if (t_end_s > 0.0)
      std::fprintf(stderr, "\r%s  t %.4g s of %.4g s (%.1f%%)   ", what, t_s, t_end_s, 100.0 * t_s / t_end_s);
    else
      std::fprintf(stderr, "\r%s  t %.4g s (until steady)   ", what, t_s);
    std::fflush(stderr);
  };
}

void end_progress_line() {
  if (::isatty(STDERR_FILENO) != 0) std::fprintf(stderr, "\r\033[K");
}

std::filesystem::path with_suffix(const std::filesystem::path& csv, const std::string& suffix) {
  std::filesystem::path p = csv;
  if (p.extension() == ".csv") p.replace_extension();
  p += suffix;
  return p;
}

// The files a scene reads (the scene itself, its packing and contact files): no output may replace one.
std::vector<std::filesystem::path> scene_inputs(const Scene& scene, const std::optional<std::string>& scene_path) {
  std::vector<std::filesystem::path> inputs;
  if (scene_path) inputs.emplace_back(*scene_path);
  if (scene.packing.source == PackingSource::file && !scene.packing.embedded) {
    inputs.push_back(scene.packing.path);
    if (scene.packing.contacts_path) inputs.push_back(*scene.packing.contacts_path);
  }
  return inputs;
}

// No output carries a non-finite number: one would mean a bug upstream, so it is refused, not written.
void require_finite(const nlohmann::json& j, const std::string& source, const std::string& key = "") {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw std::logic_error(source + ": the result's " + key + " is not finite (please report this)");
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it)
      require_finite(*it, source, key.empty() ? it.key() : key + "." + it.key());
  if (j.is_array())
    for (std::size_t k = 0; k < j.size(); ++k) require_finite(j[k], source, key + "[" + std::to_string(k) + "]");
}

}  // namespace

int run_command(const RunArgs& args) {
  const Scene scene = args.scene_path ? load_scene(*args.scene_path) : default_scene();
  if (args.out_dir && scene.solve.mode == SolveMode::steady)
    throw Error(scene.source + ": [solve] mode",
                "--out writes transient outputs: it needs mode = \"transient\" or "
                "\"explicit\" (use --temperatures for a steady field)");
  if (args.tensor && scene.boundary.kind != BoundaryKind::periodic)
    throw Error(scene.source + ": [boundary] kind",
                "--tensor needs a periodic cell (kind = \"periodic\"): a bounded bed has one gradient, between its "
                "sets");
  const MaterialLibrary materials = MaterialLibrary::builtin();
  const bool root = parallel::is_root();  // under mpirun, only rank 0 reports and writes
  const bool json_to_stdout = args.json_path && *args.json_path == "-";
  // Every output path is checked, and its temporary created, before the solve.
  OutputSet outputs(scene_inputs(scene, args.scene_path));
  std::optional<std::filesystem::path> json_tmp, temperatures_tmp, contacts_tmp, out_tmp, vtk_tmp;
  if (root) {
    if (args.json_path && !json_to_stdout) json_tmp = outputs.add(*args.json_path);
    if (args.temperatures_path) temperatures_tmp = outputs.add(*args.temperatures_path);
    if (args.contacts_path) contacts_tmp = outputs.add(*args.contacts_path);
    if (args.out_dir) out_tmp = outputs.add_folder(*args.out_dir);
    if (args.vtk_path) vtk_tmp = outputs.add(*args.vtk_path);
  }
  // Over several ranks each keeps its part of the network, unless an output lists contacts or edges.
  const bool distribute = parallel::size() > 1 && !args.contacts_path && !args.vtk_path &&
                          scene.boundary.kind != BoundaryKind::periodic;  // a periodic cell is solved whole
  const RunResult result = run_scene(scene, materials, root ? settle_progress() : dem::SettleProgressFn{},
                                     root ? time_progress(scene) : TimeProgressFn{}, distribute);
  end_progress_line();
  if (!root) return result.ok() ? exit_ok : exit_numerical_error;

  std::ostream& human = json_to_stdout ? std::cerr : std::cout;
  if (!result.ok()) {
    std::cerr << "tpdnet: " << scene.source << ": solve failed: " << result.failure() << "\n";
    return exit_numerical_error;
  }
  nlohmann::json json = result_to_json(scene, result);
  std::optional<KeffTensor> tensor;
  if (args.tensor) {
    tensor = periodic_keff_tensor(scene, materials, result);
    json["k_eff_tensor"] = tensor_to_json(*tensor);
  }
  require_finite(json, scene.source);
  if (temperatures_tmp) write_temperatures_csv(result, *temperatures_tmp);
  if (contacts_tmp) write_contacts_csv(result, *contacts_tmp);
  if (out_tmp) write_transient_outputs(scene, result, *out_tmp);
  if (vtk_tmp) write_vtu(result, result.final_rise_K(), *vtk_tmp, true);
  if (json_tmp) write_text_atomically(*json_tmp, json.dump(2) + "\n");
  outputs.commit();
  if (json_to_stdout) std::cout << json.dump(2) << "\n" << std::flush;
  if (!args.quiet) human << summary_text(scene, result) << (tensor ? tensor_summary_text(*tensor) : "") << std::flush;
  return exit_ok;
}

int resolve_command(const ResolveArgs& args) {
  const Scene scene = load_scene(args.scene_path);
  const MaterialLibrary materials = MaterialLibrary::builtin();
  resolve::ResolveOptions options = args.options;
  options.keep_field = args.vtk_path.has_value();
  const bool json_to_stdout = args.json_path && *args.json_path == "-";
  OutputSet outputs(scene_inputs(scene, args.scene_path));
  std::optional<std::filesystem::path> json_tmp, temperatures_tmp, vtk_tmp;
  if (args.json_path && !json_to_stdout) json_tmp = outputs.add(*args.json_path);
  if (args.temperatures_path) {
    if (scene.boundary.kind == BoundaryKind::periodic)
      throw Error("--temperatures", "a periodic cell has no particles of the bed to list (the field is in --vtk)");
    temperatures_tmp = outputs.add(*args.temperatures_path);
  }
  if (args.vtk_path) {
    // A unit cell's grid is graded (RectilinearGrid, .vtr) unless grading = 1; a bed's is uniform (.vti).
    const bool graded = scene.boundary.kind == BoundaryKind::periodic && args.options.grading != 1.0;
    const std::string want = graded ? ".vtr" : ".vti";
    if (std::filesystem::path(*args.vtk_path).extension() != want)
      throw Error("--vtk " + *args.vtk_path,
                  std::string("this grid is written as ") +
                      (graded ? "a VTK RectilinearGrid: name it *.vtr" : "VTK ImageData: name it *.vti"));
    vtk_tmp = outputs.add(*args.vtk_path);
  }
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  auto progress = [&](const std::string& stage, double fraction) {
    if (!terminal) return;
    std::fprintf(stderr, "\r\033[Kresolve: %s (%.0f%% of the cells done)", stage.c_str(), 100.0 * fraction);
    std::fflush(stderr);
  };
  const resolve::ResolveResult result = resolve::resolve_scene(scene, materials, options, progress);
  end_progress_line();
  const nlohmann::json json = resolve_to_json(scene, result, options);
  require_finite(json, scene.source);
  if (temperatures_tmp) write_resolve_temperatures_csv(result, *temperatures_tmp);
  if (vtk_tmp) write_resolve_vtk(result, *vtk_tmp);
  if (json_tmp) write_text_atomically(*json_tmp, json.dump(2) + "\n");
  outputs.commit();
  std::ostream& human = json_to_stdout ? std::cerr : std::cout;
  if (json_to_stdout) std::cout << json.dump(2) << "\n" << std::flush;
  if (!args.quiet) human << resolve_summary_text(scene, result) << std::flush;
  return exit_ok;
}

int compare_command(const CompareArgs& args) {
  const Scene scene = load_scene(args.scene_path);
  CompareOptions options;
  options.models = args.models;
  options.repeats = args.repeats;
  options.resolve = args.resolve;
  options.out_dir = args.out_dir;
  if (::isatty(STDERR_FILENO) != 0)
    options.progress = [](const std::string& line) { std::fprintf(stderr, "\r\033[Kcompare: %s", line.c_str()); };
  if (!args.pressures_Pa.empty())
    compare_models_over_pressure(scene, MaterialLibrary::builtin(), options, args.pressures_Pa);
  else
    compare_models(scene, MaterialLibrary::builtin(), options);
  end_progress_line();
  std::ifstream report(args.out_dir + "/report.md");
  std::cout << report.rdbuf();
  return exit_ok;
}

int sweep_command(const SweepArgs& args) {
  const Scene scene = load_scene(args.scene_path);
  const MaterialLibrary materials = MaterialLibrary::builtin();
  SweepSpec spec;
  spec.key = args.param;
  spec.threads = args.threads;
  const int given = args.log.has_value() + args.lin.has_value() + args.values.has_value();
  if (given != 1) throw Error("tpdnet sweep", "give exactly one of --log, --lin, --values");
  if (args.log) spec.spacing = SweepSpacing::log, spec.values = parse_sweep_range(*args.log, SweepSpacing::log);
  if (args.lin) spec.spacing = SweepSpacing::lin, spec.values = parse_sweep_range(*args.lin, SweepSpacing::lin);
  if (args.values)
    spec.spacing = SweepSpacing::values, spec.values = parse_sweep_range(*args.values, SweepSpacing::values);

  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  auto progress = [&](std::size_t done, std::size_t total) {
    if (!terminal) return;
    std::fprintf(stderr, "\rsweep %s: %zu/%zu points", spec.key.c_str(), done, total);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
  OutputSet outputs(scene_inputs(scene, args.scene_path));
  const std::string csv = args.out_prefix + ".csv", png = args.out_prefix + ".png";
  const std::filesystem::path csv_tmp = outputs.add(csv);
  const std::optional<std::filesystem::path> png_tmp =
      args.no_plot ? std::nullopt : std::optional<std::filesystem::path>(outputs.add(png));
  const SweepResult sweep = run_sweep(scene, materials, spec, progress);
  std::size_t failed = 0;
  double k_min = INFINITY, k_max = -INFINITY;
  for (const auto& r : sweep.rows) {
    failed += !r.ok;
    if (r.ok) k_min = std::min(k_min, r.keff.k_eff_W_per_mK), k_max = std::max(k_max, r.keff.k_eff_W_per_mK);
  }
  if (failed == sweep.rows.size()) {
    std::fprintf(stderr, "tpdnet: %s: every one of the %zu sweep points failed to solve; nothing was written\n",
                 scene.source.c_str(), sweep.rows.size());
    for (const auto& r : sweep.rows)
      if (!r.message.empty()) {
        std::fprintf(stderr, "tpdnet: first failure (%s = %g): %s\n", spec.key.c_str(), r.value, r.message.c_str());
        break;
      }
    return exit_numerical_error;
  }
  write_sweep_csv(sweep, csv_tmp);
  if (png_tmp) write_sweep_png(sweep, scene.name + ": k_eff against " + sweep_axis_label(spec.key), *png_tmp);
  outputs.commit();
  std::printf("sweep        %s over %zu points (%zu particles, %zu contacts)\n", spec.key.c_str(), sweep.rows.size(),
              sweep.particles, sweep.contacts);
  std::printf("k_eff        %.6g .. %.6g W/(m K)%s\n", k_min, k_max, failed ? " (over the points that solved)" : "");
  const char* reuse = sweep.solver == "cholmod"  ? "the rest by CG preconditioned with the previous factor"
                      : sweep.solver == "pcg-ic" ? "each CG starts from the best mix of the last points' solutions"
                                                 : "each point solved afresh";
  std::printf(
      "solver       %s: %d symbolic analysis(es) and %d numeric factorization(s) for %zu points (%s) on %u "
      "thread(s); %.3g s in all\n",
      sweep.solver.c_str(), sweep.analyses, sweep.factorizations, sweep.rows.size(), reuse, sweep.threads,
      sweep.total_s);
  std::printf("wrote        %s%s\n", csv.c_str(), args.no_plot ? "" : (", " + png).c_str());
  for (const auto& w : sweep.warnings) std::printf("warning: %s\n", w.c_str());
  if (failed > 0) {
    std::fprintf(stderr, "tpdnet: %zu of %zu sweep points failed to solve (status failed in the CSV)\n", failed,
                 sweep.rows.size());
    return exit_numerical_error;
  }
  return exit_ok;
}

int pack_command(const PackArgs& args) {
  const Scene scene = load_scene(args.scene_path, SceneUse::pack);
  if (scene.packing.source != PackingSource::dem)
    throw Error(scene.source + ": [packing] source", "tpdnet pack needs source = \"dem\"");
  const MaterialLibrary materials = MaterialLibrary::builtin();
  const std::filesystem::path packing_path = args.out_path;
  const std::filesystem::path contacts_path = with_suffix(packing_path, ".contacts.csv");
  const std::filesystem::path report_path = with_suffix(packing_path, ".dem.json");
  OutputSet outputs(scene_inputs(scene, args.scene_path));
  const auto packing_tmp = outputs.add(packing_path);
  const auto contacts_tmp = outputs.add(contacts_path);
  const auto report_tmp = outputs.add(report_path);
  const dem::GeneratedBed bed = settle_scene_bed(scene, materials, settle_progress());
  end_progress_line();
  if (bed.summary.settle.max_overlap_ratio > max_overlap_ratio)
    throw Error(scene.source + ": [packing] load_kg",
                "the settled bed's largest overlap is " +
                    detail::format_number(bed.summary.settle.max_overlap_ratio, "%g") + " of a radius (more than " +
                    detail::format_number(max_overlap_ratio, "%g") +
                    "): the load is too large for the softened DEM; lower load_kg or set [dem] modulus_scale higher");
  nlohmann::json report;
  report["scene"] = scene_to_json(scene);
  report["dem"] = dem_summary_to_json(bed.summary);
  report["particles"] = bed.packing.size();
  report["packing"] = packing_path.filename().string();
  report["contacts"] = contacts_path.filename().string();
  require_finite(report, scene.source);
  write_packing_csv(bed.packing, packing_tmp);
  write_contact_forces_csv(bed.contacts, contacts_tmp);
  write_text_atomically(report_tmp, report.dump(2) + "\n");
  outputs.commit();
  const dem::SettleReport& r = bed.summary.settle;
  std::printf("packed       %zu particles, %zu contacts (%s, seed %llu)\n", bed.packing.size(), bed.contacts.size(),
              dem::to_string(scene.packing.bed.generator).c_str(),
              static_cast<unsigned long long>(scene.packing.bed.seed));
  std::printf("settled      %ld steps of %.3g s in %.3g s wall (%.3g particle-steps/s)\n", r.steps, r.time_step_s,
              r.wall_s, r.particle_steps_per_s);
  const bool periodic = r.target_stress_Pa > 0.0;
  if (periodic)
    std::printf(
        "criteria     mean stress %.6g Pa for a target of %.6g Pa; largest unbalanced force %.2e of the mean "
        "contact force; kinetic energy %.2e of a contact force x radius\n",
        r.stress_Pa, r.target_stress_Pa, r.force_ratio, r.kinetic_ratio);
  else
    std::printf(
        "criteria     piston %.6g N for a load of %.6g N; largest unbalanced force %.2e of the mean contact "
        "force; kinetic energy %.2e of load x radius\n",
        r.piston_force_N, r.load_N, r.force_ratio, r.kinetic_ratio);
  std::printf(
      "bed          solid fraction %.4f, coordination %.3f (%.3f without the %zu rattlers), largest overlap "
      "%.3g of a radius (modulus scaled by %.3g for the dynamics)\n",
      bed.summary.solid_fraction, bed.summary.mean_coordination, bed.summary.mean_coordination_non_rattlers, r.rattlers,
      r.max_overlap_ratio, bed.summary.modulus_scale);
  std::printf("wrote        %s, %s, %s\n", packing_path.string().c_str(), contacts_path.string().c_str(),
              report_path.string().c_str());
  // The way on: the same scene with this bed as its packing runs, sweeps and resolves it.
  if (periodic) {
    const Vec3& L = bed.summary.periodic_length_m;
    std::printf(
        "next         to run this periodic cell, give a scene with [boundary] kind = \"periodic\" the packing table\n"
        "               [packing]\n"
        "               source = \"file\"\n"
        "               path = \"%s\"\n"
        "               contacts = \"%s\"\n"
        "               periodic_box_m = [%.17g, %.17g, %.17g]\n"
        "             (paths relative to that scene) and drop [dem]; then tpdnet run SCENE (--tensor for the whole\n"
        "             k_eff tensor)\n",
        packing_path.filename().string().c_str(), contacts_path.filename().string().c_str(), L[0], L[1], L[2]);
    return exit_ok;
  }
  std::printf(
      "next         to run this bed, give a scene with a [boundary] table (this one, if it has it) the packing table\n"
      "               [packing]\n"
      "               source = \"file\"\n"
      "               path = \"%s\"\n"
      "               contacts = \"%s\"\n"
      "             (paths relative to that scene) and drop [dem]; then tpdnet run SCENE, or tpdnet sweep SCENE\n"
      "             --param fluid.pressure_Pa --log 1:1e5:11 --out PREFIX\n",
      packing_path.filename().string().c_str(), contacts_path.filename().string().c_str());
  return exit_ok;
}

namespace {

// One timed line per step on a terminal; nothing when stderr is piped.
std::function<void(const std::string&)> terminal_step_progress() {
  if (::isatty(STDERR_FILENO) == 0) return {};
  const auto t0 = std::chrono::steady_clock::now();
  return [t0](const std::string& line) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "[%6.1f s] %s\n", s, line.c_str());
  };
}

}  // namespace

int figures_command(const FiguresArgs& args) {
  FigureOptions o;
  o.out_dir = args.out_dir;
  o.data_dir = args.data_dir;
  if (!std::filesystem::exists(std::filesystem::path(args.data_dir) / "packings"))
    throw Error(args.data_dir, "no packings/ folder here: run from the repository root or pass --data");
  o.progress = terminal_step_progress();
  const FigureSummary f = make_figures(o, MaterialLibrary::builtin());
  std::printf("figures      %zu files in %s (%.1f s); open %s\n", f.files.size(), args.out_dir.c_str(), f.seconds,
              (std::filesystem::path(args.out_dir) / "report.md").string().c_str());
  return exit_ok;
}

int validate_command(const ValidateArgs& args) {
  ValidateOptions o;
  o.out_dir = args.out_dir;
  o.data_dir = args.data_dir;
  if (!std::filesystem::exists(std::filesystem::path(args.data_dir) / "validation" / "measurements.csv"))
    throw Error(args.data_dir, "no validation/measurements.csv here: run from the repository root or pass --data");
  o.progress = terminal_step_progress();
  const ValidationSummary v = run_validation(o, MaterialLibrary::builtin());
  std::printf("validate     %zu of %zu rows built, %zu files in %s (%.1f s); open %s\n", v.rows_built, v.rows,
              v.files.size(), args.out_dir.c_str(), v.seconds,
              (std::filesystem::path(args.out_dir) / "report.md").string().c_str());
  for (const auto& s : v.skipped) std::printf("not built    %s\n", s.c_str());
  return exit_ok;
}

int models_command() {
  std::printf(
      "auto (default)\n  radical_face on a 3-D bed, vargas2002 (the seed's) on a bed one particle deep, which has no\n"
      "  3-D tessellation; the result's conduction_model says which ran (docs/models.md: The default model)\n\n");
  for (const auto& name : conduction_model_names()) {
    const auto model = make_conduction_model(name);
    const ConductionModelInfo& i = model->info();
    std::string paths;
    for (const auto& [has, path] :
         {std::pair{i.has_solid_path, "solid contact"}, std::pair{i.has_gas_path, "gas"},
          std::pair{i.has_liquid_path, "liquid bridge"}, std::pair{i.has_near_pairs, "near pairs apart"}})
      if (has) paths += (paths.empty() ? "" : ", ") + std::string(path);
    std::printf("%s%s\n  formula   %s\n  paths     %s\n  interior  %s\n  validity  %s\n  source    %s\n\n",
                name.c_str(),
                name == "radical_face" ? " (auto on 3-D beds)"
                : name == "vargas2002" ? " (auto on 2-D beds)"
                                       : "",
                i.summary.c_str(), paths.c_str(), i.interior_note.c_str(), i.validity.c_str(), i.source.c_str());
  }
  std::printf(
      "Choose one with [conduction] model = \"NAME\"; [conduction] interior = \"none\" | \"cylinder\" overrides the\n"
      "model's interior (a solid cylinder of radius 0.71 r_eff and length R per particle in series with the gas\n"
      "and liquid paths; Peeketi et al. 2018).\n");
  return exit_ok;
}

namespace {

// A table cell: '|' escaped, so that "lattice | file | dem" stays one cell on GitHub.
std::string markdown_cell(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

constexpr const char* not_keys_note =
    "Not keys of this table: [solid.NAME], [gas.NAME] and [liquid.NAME] define materials in the form of\n"
    "data/materials.toml and data/fluids.toml (tpdnet materials lists the built-in ones).\n";

void print_keys_markdown() {
  std::printf(
      "# Scene keys\n\n"
      "Every key a scene file may set, by section, in the order tpdnet reads them. This page is generated from\n"
      "the options schema by `tpdnet keys --markdown > docs/scene-keys.md`; a test fails when it is stale.\n"
      "How a scene is written, with examples: [scenes.md](scenes.md). Sweepable keys are the numbers\n"
      "`tpdnet sweep` and Python's `Model.k_eff` may vary on one bed.\n");
  std::string_view section = "-";
  for (const SceneKeyInfo& k : scene_keys()) {
    if (k.section != section) {
      section = k.section;
      if (section.empty())
        std::printf("\n## Top level\n\n");
      else
        std::printf("\n## [%s]\n\n", std::string(section).c_str());
      std::printf(
          "| key | type | unit | default | allowed | sweepable | what it is |\n|---|---|---|---|---|---|---|\n");
    }
    std::printf("| `%s` | %s | %s | %s | %s | %s | %s |\n", std::string(k.name).c_str(), to_string(k.type).c_str(),
                k.unit.empty() ? "-" : std::string(k.unit).c_str(), markdown_cell(k.default_value).c_str(),
                markdown_cell(k.allowed).c_str(), k.sweepable ? "yes" : "", markdown_cell(k.doc).c_str());
  }
  std::printf("\n%s", not_keys_note);
}

}  // namespace

int keys_command(bool markdown) {
  if (markdown) {
    print_keys_markdown();
    return exit_ok;
  }
  std::string_view section = "-";
  for (const SceneKeyInfo& k : scene_keys()) {
    if (k.section != section) {
      section = k.section;
      std::printf("%s%s\n", section.empty() ? "(top level)" : "[",
                  section.empty() ? "" : (std::string(section) + "]").c_str());
    }
    std::printf("  %-24s %-8s %-8s default %s; %s%s\n      %s\n", std::string(k.name).c_str(),
                to_string(k.type).c_str(), k.unit.empty() ? "-" : std::string(k.unit).c_str(),
                std::string(k.default_value).c_str(), std::string(k.allowed).c_str(), k.sweepable ? "; sweepable" : "",
                std::string(k.doc).c_str());
  }
  std::printf("\n%s", not_keys_note);
  return exit_ok;
}

int materials_command() {
  const MaterialLibrary lib = MaterialLibrary::builtin();
  for (const auto& name : lib.solid_names()) {
    const Solid& s = lib.solid(name);
    std::printf("%s (%s)\n", name.c_str(), s.description.c_str());
    auto line = [&](const char* key, double value) {
      const auto it = s.sources.find(key);
      std::printf("  %-26s %-12.6g %s\n", key, value, it == s.sources.end() ? "" : it->second.c_str());
    };
    line("density_kg_per_m3", s.density_kg_per_m3);
    line("poisson_ratio", s.poisson_ratio);
    line("youngs_modulus_Pa", s.youngs_modulus_Pa);
    line("conductivity_W_per_mK", s.conductivity_W_per_mK);
    line("heat_capacity_J_per_kgK", s.heat_capacity_J_per_kgK);
    line("friction_coefficient", s.friction_coefficient);
  }
  for (const auto& name : lib.gas_names()) {
    const Gas& g = lib.gas(name);
    std::printf(
        "gas %s: M %.6g kg/mol, d %.3g m, Pr %.3g, gamma %.4g, accommodation %s, k %.4g..%.4g W/(m K) over %g..%g K\n",
        name.c_str(), g.molar_mass_kg_per_mol, g.molecular_diameter_m, g.prandtl, g.heat_capacity_ratio,
        g.accommodation > 0 ? std::to_string(g.accommodation).c_str() : "none on record",
        g.conductivity_W_per_mK.value.front(), g.conductivity_W_per_mK.value.back(),
        g.conductivity_W_per_mK.T_K.front(), g.conductivity_W_per_mK.T_K.back());
  }
  for (const auto& name : lib.liquid_names()) {
    const Liquid& l = lib.liquid(name);
    std::printf("liquid %s: rho %.5g kg/m3, surface tension %.4g N/m, k %.4g..%.4g W/(m K) over %g..%g K\n",
                name.c_str(), l.density_kg_per_m3, l.surface_tension_N_per_m, l.conductivity_W_per_mK.value.front(),
                l.conductivity_W_per_mK.value.back(), l.conductivity_W_per_mK.T_K.front(),
                l.conductivity_W_per_mK.T_K.back());
  }
  std::printf("sources: data/materials.toml and data/fluids.toml name the source of every value\n");
  return exit_ok;
}

int default_scene_command() {
  std::cout << default_scene_text();
  return exit_ok;
}

}  // namespace tpdnet::cli
