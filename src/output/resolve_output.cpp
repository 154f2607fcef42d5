// The resolved solve's JSON, temperature CSV, VTK ImageData and human summary (see resolve_output.hpp).
#include "tpdnet/output/resolve_output.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "base/atomic_file.hpp"
#include "base/format.hpp"

namespace tpdnet {

namespace {

nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

}  // namespace

nlohmann::json resolve_to_json(const Scene& scene, const resolve::ResolveResult& r, const resolve::ResolveOptions& o) {
  nlohmann::json j;
  j["scene"] = scene.name;
  j["source"] = scene.source;
  j["domain"] = r.domain;
  j["k_eff_W_per_mK"] = r.k_eff.value;
  j["k_eff_error_estimate_W_per_mK"] = number_or_null(r.k_eff.error_estimate);
  j["observed_order"] = r.k_eff.observed_order;
  j["extrapolation"] = r.k_eff.note;
  j["monotone_convergence"] = r.k_eff.monotone;
  j["asymptotic"] = r.k_eff.asymptotic;  // false: the estimate is a guess, not a bound (the warnings say why)
  j["fluid_W_per_mK"] = r.fluid_W_per_mK;
  j["solid_W_per_mK"] = r.solid_W_per_mK;
  j["wall_jump_m"] = r.wall_jump_m;  // the gas's temperature-jump distance at each solid surface (0: none)
  if (r.fluid_W_per_mK > 0.0) {
    j["k_eff_over_fluid"] = r.k_eff.value / r.fluid_W_per_mK;
    j["contrast_solid_over_fluid"] = r.solid_W_per_mK / r.fluid_W_per_mK;
  }
  j["porosity"] = r.porosity;
  j["hashin_shtrikman_lower_W_per_mK"] = r.hashin_shtrikman_lower_W_per_mK;
  j["hashin_shtrikman_upper_W_per_mK"] = r.hashin_shtrikman_upper_W_per_mK;
  j["spheres"] = r.spheres;
  j["necks"] = r.necks;
  j["linked_necks"] = r.linked_necks;
  j["min_neck_radius_m"] = r.min_neck_radius_m;
  j["grading"] = r.grading;
  if (r.neck_check) {
    const auto& c = *r.neck_check;
    j["neck_check"] = {{"eighth_cell_vacuum_W_per_mK", c.eighth_vacuum_W_per_mK},
                       {"linked_block_vacuum_W_per_mK", c.block_vacuum_W_per_mK},
                       {"linked_block_error_estimate_W_per_mK", c.block_error_estimate_W_per_mK},
                       {"added_to_estimate_W_per_mK", c.added_W_per_mK}};
  }
  if (r.network_k_eff_W_per_mK) {
    j["network"] = {{"model", r.network_model},
                    {"k_eff_W_per_mK", *r.network_k_eff_W_per_mK},
                    {"relative_to_resolved", *r.network_k_eff_W_per_mK / r.k_eff.value - 1.0}};
  }
  j["options"] = {{"cells_per_diameter", r.levels.empty() ? 0.0 : r.levels.back().cells_per_diameter},
                  {"levels", o.levels},
                  {"refinement", o.refinement},
                  {"samples", o.samples},
                  {"neck_min_cells", o.neck_min_cells},
                  {"link_below_cells", o.link_below_cells},
                  {"grading", r.grading},
                  {"omit_necks", o.omit_necks},
                  {"temperature_jump", o.temperature_jump},
                  {"face_films", o.face_films},
                  {"film_core_links", o.film_core_links},
                  {"tolerance", o.tolerance},
                  {"balance_tolerance", o.balance_tolerance},
                  {"preconditioner", o.smg ? "smg" : "pfmg"}};
  nlohmann::json levels = nlohmann::json::array();
  for (const auto& l : r.levels)
    levels.push_back({{"cells_per_diameter", l.cells_per_diameter},
                      {"cells", {l.cells[0], l.cells[1], l.cells[2]}},
                      {"cell_count", l.cell_count},
                      {"k_eff_W_per_mK", l.k_eff_W_per_mK},
                      {"heat_flow_W", l.heat_flow_W},
                      {"heat_flow_cold_W", l.heat_flow_cold_W},
                      {"energy_balance", l.energy_balance},
                      {"iterations", l.iterations},
                      {"relative_residual", l.relative_residual},
                      {"final_tolerance", l.final_tolerance},
                      {"sampled_faces", l.sampled_faces},
                      {"unconnected_cells", l.unconnected_cells},
                      {"linked_necks", l.linked_necks},
                      {"film_core_links", l.film_core_links},
                      {"estimated_memory_GB", l.estimated_memory_GB},
                      {"discretize_s", l.discretize_s},
                      {"setup_s", l.setup_s},
                      {"solve_s", l.solve_s}});
  j["levels"] = levels;
  j["total_s"] = r.total_s;
  j["peak_rss_GB"] = r.peak_rss_GB;
  j["warnings"] = r.warnings;
  return j;
}

void write_resolve_temperatures_csv(const resolve::ResolveResult& r, const std::filesystem::path& path) {
  write_file_atomically(path, [&](std::ostream& os) {
    os << "particle,x_m,y_m,z_m,radius_m,role,temperature_K,network_temperature_K\n";
    char buf[320];
    for (const auto& p : r.particles) {
      auto field = [](double x) { return std::isfinite(x) ? detail::format_number(x, "%.12g") : std::string(); };
      std::snprintf(buf, sizeof buf, "%d,%.10g,%.10g,%.10g,%.10g,%s,", p.particle, p.position_m[0], p.position_m[1],
                    p.position_m[2], p.radius_m, p.role.c_str());
      os << buf << field(p.resolved_K) << ',' << field(p.network_K) << '\n';
    }
  });
}

void write_resolve_vtk(const resolve::ResolveResult& r, const std::filesystem::path& path) {
  const auto& n = r.field_cells;
  const auto& x = r.field_nodes_m;
  write_file_atomically(path, [&](std::ostream& os) {
    char buf[512];
    const char* type = r.field_uniform ? "ImageData" : "RectilinearGrid";
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type << "\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
    if (r.field_uniform) {
      std::snprintf(
          buf, sizeof buf,
          "  <ImageData WholeExtent=\"0 %d 0 %d 0 %d\" Origin=\"%.10g %.10g %.10g\" Spacing=\"%.10g %.10g %.10g\">\n",
          n[0], n[1], n[2], x[0].front(), x[1].front(), x[2].front(), x[0][1] - x[0][0], x[1][1] - x[1][0],
          x[2][1] - x[2][0]);
    } else {
      std::snprintf(buf, sizeof buf, "  <RectilinearGrid WholeExtent=\"0 %d 0 %d 0 %d\">\n", n[0], n[1], n[2]);
    }
    os << buf;
    std::snprintf(buf, sizeof buf, "    <Piece Extent=\"0 %d 0 %d 0 %d\">\n", n[0], n[1], n[2]);
    os << buf;
    if (!r.field_uniform) {
      os << "      <Coordinates>\n";
      for (int d = 0; d < 3; ++d) {
        os << "        <DataArray type=\"Float64\" Name=\""
           << "xyz"[d] << "_m\" format=\"ascii\">\n";
        for (const double v : x[static_cast<std::size_t>(d)]) {
          std::snprintf(buf, sizeof buf, "%.12g ", v);
          os << buf;
        }
        os << "\n        </DataArray>\n";
      }
      os << "      </Coordinates>\n";
    }
    os << "      <CellData Scalars=\"temperature_K\">\n"
          "        <DataArray type=\"Float64\" Name=\"temperature_K\" format=\"ascii\">\n";
    std::size_t k = 0;
    for (const double t : r.field_T_K) {
      if (std::isfinite(t)) {
        std::snprintf(buf, sizeof buf, "%.8g", t);
        os << buf;
      } else {
        os << "nan";
      }
      os << (++k % 8 == 0 ? '\n' : ' ');
    }
    os << "\n        </DataArray>\n      </CellData>\n    </Piece>\n  </" << type << ">\n</VTKFile>\n";
  });
}

std::string resolve_summary_text(const Scene& scene, const resolve::ResolveResult& r) {
  std::ostringstream os;
  char buf[256];
  os << scene.name << " (resolved: " << r.domain << ")\n";
  for (const auto& l : r.levels) {
    std::snprintf(buf, sizeof buf,
                  "  %6.3g cells/diameter  %4d x %4d x %4d = %10lld cells  k_eff %.8g W/(m K)  CG %d it, residual "
                  "%.2g  %.2f s\n",
                  l.cells_per_diameter, l.cells[0], l.cells[1], l.cells[2], l.cell_count, l.k_eff_W_per_mK,
                  l.iterations, l.relative_residual, l.discretize_s + l.setup_s + l.solve_s);
    os << buf;
  }
  std::snprintf(buf, sizeof buf, "k_eff = %.6g W/(m K) +- %.2g (%s; order %.2f)\n", r.k_eff.value,
                r.k_eff.error_estimate, r.k_eff.note.c_str(), r.k_eff.observed_order);
  os << buf;
  if (r.fluid_W_per_mK > 0.0) {
    std::snprintf(buf, sizeof buf, "k_eff / k_f = %.6g at k_s / k_f = %.6g\n", r.k_eff.value / r.fluid_W_per_mK,
                  r.solid_W_per_mK / r.fluid_W_per_mK);
    os << buf;
  }
  if (r.wall_jump_m > 0.0) {
    std::snprintf(buf, sizeof buf, "gas: temperature jump g = %.3g m at every solid surface (M = 2 g = %.3g m)\n",
                  r.wall_jump_m, 2.0 * r.wall_jump_m);
    os << buf;
  }
  if (r.linked_necks > 0) {
    std::snprintf(buf, sizeof buf,
                  "contacts: %zu of %zu necks, narrower than link_below_cells of the finest cells, are links between "
                  "their spheres' cells (the constriction the grid does not carry)\n",
                  r.linked_necks, r.necks);
    os << buf;
  }
  if (r.neck_check) {
    std::snprintf(buf, sizeof buf,
                  "necks: in vacuum the eighth cell's resolved necks give %.6g W/(m K), the periodic block's links "
                  "%.6g +- %.2g; the estimate includes +- %.2g for them\n",
                  r.neck_check->eighth_vacuum_W_per_mK, r.neck_check->block_vacuum_W_per_mK,
                  r.neck_check->block_error_estimate_W_per_mK, r.neck_check->added_W_per_mK);
    os << buf;
  }
  if (r.network_k_eff_W_per_mK) {
    std::snprintf(buf, sizeof buf, "network (%s): k_eff = %.6g W/(m K), %+.2f%% from the resolved value\n",
                  r.network_model.c_str(), *r.network_k_eff_W_per_mK,
                  100.0 * (*r.network_k_eff_W_per_mK / r.k_eff.value - 1.0));
    os << buf;
  }
  for (const auto& w : r.warnings) os << "warning: " << w << "\n";
  return os.str();
}

}  // namespace tpdnet
