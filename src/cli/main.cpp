// tpdnet: effective thermal conductivity of granular beds from contact-conductance networks.
//
//   tpdnet run                      the embedded default scene (a 2-D SS-304 bed in vacuum)
//   tpdnet run scene.toml --json -  a scene file, machine result on stdout
//   tpdnet sweep scene.toml --param fluid.pressure_Pa --log 1:1e5:25 --out p
//   tpdnet pack bed.toml -o bed.csv settle a DEM scene, write the packing and its contact forces
//   tpdnet figures --out figs       the seed's figures and a report from the shipped packings
//   tpdnet materials                the material table with sources
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "solvers/parallel.hpp"
#include "tpdnet/base/error.hpp"

namespace {

// A run allocates and frees many large arrays (contacts, edges, matrices) stage after stage.
void tune_heap_for_one_run() {
  // By default glibc maps each large array afresh and unmaps it when freed, so every stage pays page
  // faults for new zeroed pages (expensive in a VM); keeping freed memory in the heap lets the next stage
  // reuse it. Measured on the 1e4 lattice: 2 479 -> 1 962 page faults, system time 50-52 -> 39-42 ms per
  // fresh process.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // The first touch of each 4 KiB page still faults: grow the heap by 128 MiB of address space at once
  // (nothing is touched) and ask for transparent huge pages there, so a 2 MiB page faults in at a time.
  // Measured on the 1e4 lattice (perf stat -r 30, alternated): 2 155 -> 577-630 page faults, 37.9-38.8
  // -> 30.2-30.3 ms per fresh process. A hint only: without THP (or under a sanitizer's allocator, whose
  // heap is not the brk heap) nothing changes.
  constexpr std::size_t pad = std::size_t{64} << 20, huge_page = std::size_t{2} << 20;
  mallopt(M_TOP_PAD, static_cast<int>(pad));
  void* probe = std::malloc(pad);  // moves the break up by about two pads, kept by M_TRIM_THRESHOLD
  const auto lo = (reinterpret_cast<std::uintptr_t>(probe) + huge_page - 1) & ~(huge_page - 1);
  const auto hi = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(huge_page - 1);
  if (probe != nullptr && hi > lo && hi - lo <= 3 * pad) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
  std::free(probe);
}

// The resolved solve's options, for `resolve` and `compare`.
void add_resolve_options(CLI::App* app, tpdnet::resolve::ResolveOptions& o) {
  app->add_option("--cells-per-diameter", o.cells_per_diameter,
                  "Finest level's cells per mean particle diameter (0: 96 for a unit cell, 16 for a bed)")
      ->check(CLI::Range(0.0, 1e4))
      ->capture_default_str();
  app->add_option("--levels", o.levels, "Resolutions for the Richardson extrapolation")
      ->check(CLI::Range(1, 6))
      ->capture_default_str();
  app->add_option("--refinement", o.refinement, "Ratio of successive levels' cells per diameter")
      ->check(CLI::Range(1.05, 4.0))
      ->capture_default_str();
  app->add_option("--samples", o.samples,
                  "Segments per axis along which each mixed face's conductivity is integrated: 1 joins the two cell "
                  "centres (right at any contrast in a fluid), more average the solid fraction (vacuum); 0: 1 in a "
                  "fluid, 4 in vacuum")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  app->add_option("--neck-min-cells", o.neck_min_cells,
                  "Cells across the smallest contact radius at the coarsest level, at least")
      ->check(CLI::Range(0.25, 100.0))
      ->capture_default_str();
  app->add_option("--link-below-cells", o.link_below_cells,
                  "Beds and periodic cells: a contact neck narrower than this many of the finest level's cells is a "
                  "link between its spheres' cells carrying its constriction, not a resolved solid (0: resolve "
                  "every neck)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app->add_option(
         "--grading", o.grading,
         "Unit cells: coarse over fine spacing about the planes of contacts and gaps (0: automatic, 1: uniform)")
      ->check(CLI::Range(0.0, 512.0))
      ->capture_default_str();
  app->add_flag(
      "--omit-necks", o.omit_necks,
      "Solve without the contact necks (then the network's solid contacts are not in it; said in the result)");
  app->add_flag_callback(
      "--no-temperature-jump", [&o] { o.temperature_jump = false; },
      "Solve the gas as the continuum's, without its temperature jump at the solid surfaces (the network keeps "
      "its Kennard term)");
  app->add_flag_callback(
      "--centre-line-films", [&o] { o.face_films = false; },
      "Take a gas gap between two spheres' cells on each face's centre line alone (before issue 37, for "
      "comparison; default: integrated over the face)");
  app->add_flag_callback(
      "--no-film-core-links", [&o] { o.film_core_links = false; },
      "Leave each film's core about a contact or narrow gap to the faces' lines (each with its cells' solid in "
      "series) instead of a link that carries the solids' constriction into it (for comparison)");
  app->add_flag("--overlap-contacts", o.overlap_contacts,
                "Overlapping spheres of a bed meet over their whole overlap circle (default: over the network's Hertz "
                "contact radius, the rest of the lens fluid)");
  app->add_flag("--smg", o.smg,
                "SMG instead of PFMG as CG's preconditioner (PFMG-CG that stops short is retried with SMG anyway)");
  app->add_option("--max-iterations", o.max_iterations, "CG iterations per level, at most")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app->add_option("--tolerance", o.tolerance, "CG's relative residual")
      ->check(CLI::Range(1e-14, 1e-3))
      ->capture_default_str();
  app->add_option("--max-memory-GB", o.max_memory_GB, "Refuse a level estimated to need more")
      ->check(CLI::Range(0.01, 1e4))
      ->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tpdnet::cli;
  tune_heap_for_one_run();
  CLI::App app{"tpdnet " TPDNET_VERSION
               ": effective thermal conductivity of granular beds (thermal particle dynamics, contact-conductance "
               "networks)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", TPDNET_VERSION);

  RunArgs run_args;
  CLI::App* run =
      app.add_subcommand("run", "Solve one scene for k_eff (the embedded default scene when none is given)");
  run->add_option("scene", run_args.scene_path, "Scene file (TOML); see data/scenes/ and docs/scenes.md");
  run->add_option("--json", run_args.json_path, "Write the result as JSON to PATH ('-' for stdout)")->type_name("PATH");
  run->add_option("--temperatures", run_args.temperatures_path, "Write particle temperatures as CSV to PATH")
      ->type_name("PATH");
  run->add_option("--contacts", run_args.contacts_path,
                  "Write per-contact forces, contact radii and conductance parts as CSV to PATH")
      ->type_name("PATH");
  run->add_option("--out", run_args.out_dir,
                  "Transient and explicit modes: write heat_flow.csv, layers.csv and VTK temperature fields into DIR")
      ->type_name("DIR");
  run->add_option("--vtk", run_args.vtk_path,
                  "Write the temperature field (the final one of a transient) with the network's edges and their heat "
                  "flows as VTK (.vtu) to PATH, for ParaView")
      ->type_name("PATH");
  run->add_flag("-q,--quiet", run_args.quiet, "No human summary");
  run->add_flag("--tensor", run_args.tensor,
                "A periodic cell's k_eff tensor: the gradient along x, y and z in turn (JSON k_eff_tensor, with "
                "its eigenvalues and anisotropy)");

  SweepArgs sweep_args;
  CLI::App* sweep =
      app.add_subcommand("sweep", "Solve a scene over values of one numeric key; writes PREFIX.csv and PREFIX.png");
  sweep->add_option("scene", sweep_args.scene_path, "Scene file (TOML)")->required();
  sweep
      ->add_option("--param", sweep_args.param,
                   "Scene key to vary: fluid.pressure_Pa, fluid.temperature_K, fluid.accommodation, fluid.saturation, "
                   "fluid.filling_angle_deg, packing.contact_force_N, boundary.hot_K, boundary.cold_K")
      ->required();
  auto* log = sweep->add_option("--log", sweep_args.log, "FROM:TO:COUNT, geometric spacing")->type_name("A:B:N");
  auto* lin = sweep->add_option("--lin", sweep_args.lin, "FROM:TO:COUNT, arithmetic spacing")->type_name("A:B:N");
  auto* values = sweep->add_option("--values", sweep_args.values, "Comma-separated values")->type_name("A,B,C");
  log->excludes(lin)->excludes(values);
  lin->excludes(values);
  sweep->add_option("-o,--out", sweep_args.out_prefix, "Output prefix: PREFIX.csv and PREFIX.png")->required();
  sweep->add_flag("--no-plot", sweep_args.no_plot, "Write the CSV only");
  sweep
      ->add_option("--threads", sweep_args.threads,
                   "Threads for a pcg-ic sweep's points: 1, or 2 and more for two solving from both ends (0: two on a "
                   "machine with two cores); a face model's sweep runs on one")
      ->check(CLI::Range(0u, 1024u))
      ->capture_default_str();

  ResolveArgs resolve_args;
  CLI::App* resolve = app.add_subcommand(
      "resolve", "Solve the conduction field itself on a grid over the bed (the reference for the network models)");
  resolve
      ->add_option("scene", resolve_args.scene_path,
                   "Scene file (TOML); a lattice with [boundary] kind = \"periodic\" "
                   "solves its unit cell")
      ->required();
  resolve->add_option("--json", resolve_args.json_path, "Write the result as JSON to PATH ('-' for stdout)")
      ->type_name("PATH");
  resolve
      ->add_option("--temperatures", resolve_args.temperatures_path,
                   "Write the particles' mean resolved temperatures (and the network's) as CSV to PATH")
      ->type_name("PATH");
  resolve
      ->add_option("--vtk", resolve_args.vtk_path,
                   "Write the finest level's field as VTK: ImageData (.vti) for a bed, RectilinearGrid (.vtr) for a "
                   "graded unit cell")
      ->type_name("PATH");
  add_resolve_options(resolve, resolve_args.options);
  resolve->add_flag("-q,--quiet", resolve_args.quiet, "No human summary");

  CompareArgs compare_args;
  CLI::App* compare = app.add_subcommand(
      "compare", "Every conduction model and the resolved solve on one scene: compare.csv, compare.png, report.md");
  compare->add_option("scene", compare_args.scene_path, "Scene file (TOML)")->required();
  compare->add_option("-o,--out", compare_args.out_dir, "Output folder")->required();
  compare->add_option("--models", compare_args.models, "Comma-separated model names (default: all)")->delimiter(',');
  compare->add_option("--repeats", compare_args.repeats, "Each model's run time is the fastest of N runs")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  compare
      ->add_option("--pressures", compare_args.pressures_Pa,
                   "Comma-separated gas pressures in Pa: the compare at each (compare_pressure.csv, .png, report.md)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  add_resolve_options(compare, compare_args.resolve);

  PackArgs pack_args;
  CLI::App* pack =
      app.add_subcommand("pack", "Settle a DEM scene (source = \"dem\") and write the packing and its contact forces");
  pack->add_option("scene", pack_args.scene_path, "Scene file (TOML) with [packing] source = \"dem\"")->required();
  pack->add_option("-o,--out", pack_args.out_path,
                   "Packing CSV to write; contacts go to NAME.contacts.csv, the settling report to NAME.dem.json")
      ->required();

  FiguresArgs figures_args;
  CLI::App* figures = app.add_subcommand(
      "figures", "Regenerate the seed's figures (CSV + PNG) and report.md from the shipped packings");
  figures->add_option("-o,--out", figures_args.out_dir, "Output folder")->required();
  figures->add_option("--data", figures_args.data_dir, "The repository's data folder (default: data)");

  CLI::App* materials = app.add_subcommand("materials", "List the built-in solid materials and their sources");
  ValidateArgs validate_args;
  CLI::App* validate = app.add_subcommand(
      "validate", "Predict the measured beds of data/validation with every gas model, ZBS and Hadley (fig. 10)");
  validate
      ->add_option("-o,--out", validate_args.out_dir, "Output folder (validation.csv, fig10_validation.png, report.md)")
      ->required();
  validate->add_option("--data", validate_args.data_dir, "The repository's data folder (default: data)");
  CLI::App* models = app.add_subcommand(
      "models", "List the conduction models ([conduction] model) with their paths, source and validity");
  CLI::App* keys = app.add_subcommand(
      "keys", "List every scene key: type, unit, default, allowed values, whether a sweep may vary it");
  bool keys_markdown = false;
  keys->add_flag("--markdown", keys_markdown, "As a Markdown page (docs/scene-keys.md is this output)");
  CLI::App* default_scene = app.add_subcommand("default-scene", "Print the embedded default scene (TOML)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? exit_ok : exit_usage_error;
  }

  try {
    // Under mpirun every rank runs the command; hypre's solve is distributed and rank 0 alone writes.
    if (tpdnet::parallel::launched_by_mpi()) tpdnet::parallel::ensure_started();
    if (*run) return run_command(run_args);
    if (*sweep) return sweep_command(sweep_args);
    if (*resolve) return resolve_command(resolve_args);
    if (*compare) return compare_command(compare_args);
    if (*pack) return pack_command(pack_args);
    if (*figures) return figures_command(figures_args);
    if (*materials) return materials_command();
    if (*models) return models_command();
    if (*keys) return keys_command(keys_markdown);
    if (*validate) return validate_command(validate_args);
    if (*default_scene) return default_scene_command();
  } catch (const tpdnet::SolverFailure& e) {
    std::cerr << "tpdnet: error: " << e.what() << "\n";
    return exit_numerical_error;
  } catch (const tpdnet::Error& e) {
    std::cerr << "tpdnet: error: " << e.what() << "\n";
    return exit_input_error;
  } catch (const std::bad_alloc&) {
    std::cerr << "tpdnet: error: out of memory\n";
    return exit_internal_error;
  } catch (const std::exception& e) {
    std::cerr << "tpdnet: internal error: " << e.what() << "\n";
    return exit_internal_error;
  }
  return exit_usage_error;
}
