// JSON, text and CSV output of a run.
#include "tpdnet/output/results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <tuple>

#include "base/atomic_file.hpp"
#include "base/format.hpp"

namespace tpdnet {

namespace {

const char* role_name(NodeRole r) {
  switch (r) {
    case NodeRole::free:
      return "free";
    case NodeRole::hot:
      return "hot";
    case NodeRole::cold:
      return "cold";
  }
  return "?";
}

// A map keyed by LAMMPS atom type as a JSON object ({"1": ..., "2": ...}).
template <class Value>
nlohmann::json by_atom_type(const std::map<long long, Value>& m) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [type, value] : m) out[std::to_string(type)] = value;
  return out;
}

}  // namespace

nlohmann::json fluid_to_json(const FluidReport& f) {
  nlohmann::json j;
  j["gas"] = f.gas;
  j["pressure_Pa"] = f.pressure_Pa;
  j["temperature_K"] = f.temperature_K;
  if (f.gas != "vacuum") {
    j["gas_conductivity_W_per_mK"] = f.gas_conductivity_W_per_mK;
    j["accommodation"] = f.accommodation;
    if (f.pressure_Pa > 0.0) {
      j["mean_free_path_m"] = f.mean_free_path_m;
      j["jump_distance_m"] = f.jump_distance_m;
    }
  }
  if (f.liquid) {
    j["liquid"] = *f.liquid;
    j["liquid_conductivity_W_per_mK"] = f.liquid_conductivity_W_per_mK;
    j["filling_angle_deg"] = f.filling_angle_deg;
    j["saturation"] = f.saturation;
    j["merged_bridge_fraction"] = f.merged_bridge_fraction;
  }
  return j;
}

nlohmann::json correlations_to_json(const CorrelationReport& c) {
  nlohmann::json j;
  if (!c.note.empty()) j["note"] = c.note;
  if (!c.applicable) return j;
  j["solid_W_per_mK"] = c.solid_W_per_mK;
  j["fluid_W_per_mK"] = c.fluid_W_per_mK;
  j["hashin_shtrikman_lower_W_per_mK"] = c.hashin_shtrikman_lower_W_per_mK;
  j["hashin_shtrikman_upper_W_per_mK"] = c.hashin_shtrikman_upper_W_per_mK;
  j["zbs_W_per_mK"] = c.zbs_W_per_mK;
  j["porosity"] = c.porosity;
  j["hadley_W_per_mK"] = c.hadley_W_per_mK ? nlohmann::json(*c.hadley_W_per_mK) : nlohmann::json(nullptr);
  if (!c.hadley_note.empty()) j["hadley_note"] = c.hadley_note;
  if (c.masamune_smith_W_per_mK) {
    j["masamune_smith_W_per_mK"] = *c.masamune_smith_W_per_mK;
    j["masamune_smith_vacuum_keff_W_per_mK"] = *c.vacuum_keff_W_per_mK;
  }
  return j;
}

nlohmann::json dem_summary_to_json(const dem::DemSummary& d) {
  const dem::SettleReport& r = d.settle;
  nlohmann::json j;
  j["statement"] = d.statement;
  j["converged"] = r.converged;
  j["steps"] = r.steps;
  j["time_step_s"] = r.time_step_s;
  j["simulated_time_s"] = r.simulated_time_s;
  j["wall_s"] = r.wall_s;
  j["particle_steps_per_s"] = r.particle_steps_per_s;
  j["modulus_scale"] = d.modulus_scale;
  j["reference_force_N"] = d.reference_force_N;
  j["kinetic_ratio"] = r.kinetic_ratio;
  j["max_unbalanced_force_ratio"] = r.force_ratio;
  if (r.target_stress_Pa > 0.0) {  // a periodic cell
    j["stress_Pa"] = r.stress_Pa;
    j["target_stress_Pa"] = r.target_stress_Pa;
    j["periodic_box_m"] = {d.periodic_length_m[0], d.periodic_length_m[1], d.periodic_length_m[2]};
  } else {
    j["piston_force_N"] = r.piston_force_N;
    j["load_N"] = r.load_N;
  }
  j["max_overlap_ratio"] = r.max_overlap_ratio;
  j["contacts"] = r.contacts;
  j["rattlers"] = r.rattlers;
  j["solid_fraction"] = d.solid_fraction;
  if (d.core_porosity) j["core_porosity"] = *d.core_porosity;
  j["friction"] = d.friction;
  if (d.target_settles > 0) j["target_porosity_settles"] = d.target_settles;
  j["mean_coordination"] = d.mean_coordination;
  j["mean_coordination_non_rattlers"] = d.mean_coordination_non_rattlers;
  return j;
}

nlohmann::json scene_value_to_json(const SceneValue& value) {
  return std::visit(
      [](const auto& x) -> nlohmann::json {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::monostate>)
          return nullptr;
        else
          return x;
      },
      value);
}

nlohmann::json scene_to_json(const Scene& s) {
  // Every key of the schema (null: an optional key left out, or one of another packing source), then
  // what is not a key: where the scene came from and the materials it defines.
  nlohmann::json j;
  const std::vector<SceneValue> values = scene_values(s);
  for (std::size_t k = 0; k < values.size(); ++k) {
    const SceneKeyInfo& key = scene_keys()[k];
    nlohmann::json& section = key.section.empty() ? j : j[std::string(key.section)];
    section[std::string(key.name)] = scene_value_to_json(values[k]);
  }
  j["source"] = s.source;
  if (s.packing.embedded) j["packing"]["embedded"] = true;
  auto names = [](const auto& entries) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& e : entries) list.push_back(e.name);
    return list;
  };
  if (!s.materials.empty())
    j["materials_defined"] = {{"solids", names(s.materials.solids)},
                              {"gases", names(s.materials.gases)},
                              {"liquids", names(s.materials.liquids)}};
  return j;
}

nlohmann::json result_to_json(const Scene& scene, const RunResult& r) {
  nlohmann::json j;
  j["version"] = TPDNET_VERSION;
  j["status"] = r.ok() ? "ok" : "failed";
  if (!r.ok()) j["message"] = r.failure();
  j["mode"] = to_string(scene.solve.mode);
  if (r.dem) j["dem"] = dem_summary_to_json(*r.dem);
  {
    const BoundarySummary& bs = r.boundary;
    auto& b = j["boundary"];
    b["hot_particles"] = bs.hot_count;
    b["cold_particles"] = bs.cold_count;
    if (scene.boundary.kind == BoundaryKind::slab) {
      b["hot_layer_m"] = bs.hot_layer_m;
      b["cold_layer_m"] = bs.cold_layer_m;
      b["hot_rule"] = to_string(bs.hot_rule);
      b["cold_rule"] = to_string(bs.cold_rule);
      b["hot_coverage"] = bs.hot_coverage;
      b["cold_coverage"] = bs.cold_coverage;
    }
  }
  if (r.dump) {
    j["dump"] = {{"atom_dump", r.dump->atom_dump.string()},
                 {"timestep", r.dump->timestep},
                 {"atom_snapshots", r.dump->atom_snapshots}};
    if (r.dump->pair_dump) {
      j["dump"]["pair_dump"] = r.dump->pair_dump->string();
      j["dump"]["pair_layout"] = r.dump->pair_layout;
    }
    if (!r.dump->type_counts.empty()) {
      j["dump"]["atoms_per_type"] = by_atom_type(r.dump->type_counts);
    }
  }
  if (r.transient) {
    const TransientReport& t = *r.transient;
    const TransientResult& s = t.series;
    nlohmann::json tj;
    tj["method"] = s.method;
    tj["t_final_s"] = s.t_final_s;
    tj["reached_steady"] = s.reached_steady;
    tj["steady_k_eff_W_per_mK"] = t.steady_k_eff_W_per_mK;
    tj["steady_heat_flow_W"] = t.steady_heat_flow_W;
    tj["t99_s"] = t.t99_s ? nlohmann::json(*t.t99_s) : nlohmann::json(nullptr);
    tj["t_limit_s"] = t.t_limit_s ? nlohmann::json(*t.t_limit_s) : nlohmann::json(nullptr);
    tj["max_deviation_from_steady"] = t.steady_deviation;
    tj["final_state_steady"] = t.final_state_steady;
    tj["final_heat_flow_hot_W"] = t.final_hot_W;
    tj["final_heat_flow_cold_W"] = t.final_cold_W;
    tj["wall_s"] = s.wall_s;
    tj["diagnostics"] = {{"steps", s.steps},
                         {"rhs_evals", s.rhs_evals},
                         {"jacobian_evals", s.jac_evals},
                         {"linear_setups", s.linear_setups},
                         {"error_test_fails", s.error_test_fails},
                         {"nonlinear_conv_fails", s.nonlinear_conv_fails},
                         {"linear_iterations", s.linear_iterations},
                         {"preconditioner_solves", s.preconditioner_solves},
                         {"preconditioner_factorizations", s.preconditioner_factorizations}};
    if (scene.solve.mode == SolveMode::explicit_tpd)
      tj["explicit"] = {
          {"form", to_string(scene.solve.explicit_form)},
          {"dt_s", t.explicit_report.dt_s},
          // infinite when no free particle has two neighbours: the exponential update is then
          // stable at any step (JSON null)
          {"dt_bound_s", std::isfinite(t.explicit_report.dt_bound_s) ? nlohmann::json(t.explicit_report.dt_bound_s)
                                                                     : nlohmann::json(nullptr)},
          {"energy_error", t.explicit_report.energy_error}};
    j["transient"] = tj;
  }
  const KeffResult& k = r.keff;
  if (r.has_keff()) {
    j["k_eff_W_per_mK"] = k.k_eff_W_per_mK;
    if (r.uniform_medium_ratio) {
      j["uniform_medium_ratio"] = *r.uniform_medium_ratio;
      j["k_eff_normalized_W_per_mK"] = r.k_eff_normalized_W_per_mK();
    }
    if (r.interior_fit.available) {
      j["k_eff_interior_W_per_mK"] = r.interior_fit.k_eff_W_per_mK;
      j["k_eff_interior_standard_error_W_per_mK"] = r.interior_fit.standard_error_W_per_mK;
      j["interior_fit"] = {{"particles", r.interior_fit.particles},
                           {"from_m", r.interior_fit.from_m},
                           {"to_m", r.interior_fit.to_m},
                           {"note", r.interior_fit.note}};
    } else {
      j["k_eff_interior_W_per_mK"] = nullptr;
      j["interior_fit"] = {{"note", r.interior_fit.note}};
    }
    j["heat_flow_W"] = k.heat_flow_W;
    j["heat_flow_cold_W"] = k.heat_flow_cold_W;
    j["energy_balance"] = k.energy_balance;
    j["breakdown"] = {{"contact", k.breakdown.contact}, {"gas", k.breakdown.gas}, {"liquid", k.breakdown.liquid}};
    j["dimension"] = k.dimension;
    j["porosity"] = r.porosity.porosity;
    j["porosity_region"] = r.porosity.region;
    if (k.dimension == 2) j["area_porosity"] = r.porosity.area_porosity;
    if (scene.boundary.kind == BoundaryKind::slab) {
      j["geometry"] = {{"kind", "slab"}, {"length_m", k.length_m}, {"cross_section_m2", k.cross_section_m2}};
    } else {
      j["geometry"] = {{"kind", "coaxial"},
                       {"inner_radius_m", k.inner_radius_m},
                       {"outer_radius_m", k.outer_radius_m},
                       {"height_m", k.height_m}};
    }
  } else {
    j["k_eff_W_per_mK"] = nullptr;
    if (r.ok())
      j["k_eff_note"] = "the final state is not steady (max deviation " +
                        detail::format_number(r.transient->steady_deviation, "%.3g") +
                        " of dT from the steady solution): no k_eff is defined there; the network's steady k_eff is "
                        "transient.steady_k_eff_W_per_mK";
  }
  j["particles"] = r.packing->size();
  j["contacts"] = r.contacts->size();
  j["near_pairs"] = r.near_pairs ? r.near_pairs->size() : 0;
  j["conduction_model"] = r.conduction_model;
  j["interior"] = to_string(r.interior);
  j["network"] = {
      {"nodes", r.network.node_count()}, {"edges", r.network.bed_edge_count()}, {"free_nodes", r.network.free_count()}};
  if (r.network.is_part()) j["network"]["distributed_over_ranks"] = r.network.part.parts;
  j["pruned_particles"] = r.network.pruned.particles;
  j["pruned"] = {{"rattlers", r.network.pruned.rattlers},
                 {"clusters", r.network.pruned.clusters},
                 {"particles", r.network.pruned.particles},
                 {"zero_conductance_contacts", r.network.pruned.zero_contacts}};
  j["solver"] = r.steady.solver;
  j["solver_reason"] = r.solver_reason;
  if (r.steady.solver == "amg") j["amg_iterations"] = r.steady.cg_iterations;
  if (r.steady.solver == "pcg-ic") j["pcg_iterations"] = r.steady.cg_iterations;
  j["relative_residual"] = r.steady.relative_residual;
  if (!r.steady.refactorized && r.steady.solver == "cholmod") j["cg_iterations"] = r.steady.cg_iterations;
  j["max_biot"] = r.max_biot;
  j["hertz_radius"] = to_string(scene.models.hertz_radius);
  j["fluid"] = fluid_to_json(r.fluid);
  j["correlations"] = correlations_to_json(r.correlations);
  j["warnings"] = r.warnings;
  j["timings_s"] = {
      {"packing", r.times.packing_s}, {"contacts", r.times.contacts_s}, {"near_pairs", r.times.near_pairs_s},
      {"network", r.times.network_s}, {"analyze", r.times.analyze_s},   {"factorize", r.times.factorize_s},
      {"solve", r.times.solve_s},     {"keff", r.times.keff_s},         {"uniform_medium", r.times.uniform_medium_s},
      {"total", r.times.total_s}};
  j["scene"] = scene_to_json(scene);
  return j;
}

std::string summary_text(const Scene& scene, const RunResult& r) {
  std::ostringstream os;
  char buf[256];
  os << "scene        " << scene.name << " (" << scene.source << ")\n";
  std::snprintf(buf, sizeof buf, "particles    %zu, contacts %zu, pruned %zu (%zu rattlers, %zu clusters)\n",
                r.packing->size(), r.contacts->size(), r.network.pruned.particles, r.network.pruned.rattlers,
                r.network.pruned.clusters);
  os << buf;
  if (r.dem) {
    const dem::SettleReport& d = r.dem->settle;
    char load[96];
    if (d.target_stress_Pa > 0.0)  // a periodic cell
      std::snprintf(load, sizeof load, "mean stress %.5g Pa of %.5g Pa", d.stress_Pa, d.target_stress_Pa);
    else
      std::snprintf(load, sizeof load, "piston %.5g N of %.5g N", d.piston_force_N, d.load_N);
    std::snprintf(buf, sizeof buf,
                  "DEM          settled in %ld steps (%.3g s): %s, unbalanced force %.2g of the mean, solid fraction "
                  "%.4f, coordination %.3f\n",
                  d.steps, d.wall_s, load, d.force_ratio, r.dem->solid_fraction, r.dem->mean_coordination);
    os << buf;
  }
  if (!r.ok()) {
    os << "solve FAILED: " << r.failure() << "\n";
    return os.str();
  }
  if (r.transient) {
    const TransientReport& t = *r.transient;
    std::snprintf(buf, sizeof buf, "transient    %s to t = %.6g s in %ld steps, %.3g s wall%s\n",
                  t.series.method.c_str(), t.series.t_final_s, t.series.steps, t.series.wall_s,
                  t.series.reached_steady ? " (steady)" : "");
    os << buf;
    std::snprintf(buf, sizeof buf,
                  "             steady k_eff %.6g W/(m K); final state within %.3g of dT of it; t99 %s\n",
                  t.steady_k_eff_W_per_mK, t.steady_deviation,
                  t.t99_s ? (detail::format_number(*t.t99_s, "%g") + " s").c_str() : "not reached");
    os << buf;
    if (scene.solve.mode == SolveMode::explicit_tpd) {
      const std::string bound = std::isfinite(t.explicit_report.dt_bound_s)
                                    ? detail::format_number(t.explicit_report.dt_bound_s, "%.4g") + " s"
                                    : std::string("none: stable at any step");
      std::snprintf(buf, sizeof buf, "explicit     dt %.4g s (bound %s), energy error %.3g\n", t.explicit_report.dt_s,
                    bound.c_str(), t.explicit_report.energy_error);
      os << buf;
    }
  }
  const KeffResult& k = r.keff;
  if (!r.has_keff()) {
    std::snprintf(buf, sizeof buf,
                  "k_eff        none: the final state is not steady (heat out of the hot set %.6g W, "
                  "into the cold set %.6g W)\n",
                  r.transient->final_hot_W, -r.transient->final_cold_W);
    os << buf;
    return os.str();
  }
  if (r.interior_fit.available) {
    // The bed's property first; the set-based value is the apparatus' (the sets' geometry in it).
    std::snprintf(buf, sizeof buf,
                  "k_eff bed    %.6g +- %.2g W/(m K)   (interior: the heat flow over the mean gradient of %zu free "
                  "particles 2 diameters or more from the sets and walls)\n",
                  r.interior_fit.k_eff_W_per_mK, r.interior_fit.standard_error_W_per_mK, r.interior_fit.particles);
    os << buf;
  }
  std::snprintf(buf, sizeof buf, "k_eff        %.6g W/(m K)   (%d-D %s%s)\n", k.k_eff_W_per_mK, k.dimension,
                to_string(scene.boundary.kind).c_str(),
                r.interior_fit.available ? ", between the held sets: their layers' geometry is in it" : "");
  os << buf;
  if (r.uniform_medium_ratio) {
    std::snprintf(buf, sizeof buf,
                  "normalized   %.6g W/(m K)   (k_eff / %.6g: a uniform medium gives %.6g k between these sets)\n",
                  r.k_eff_normalized_W_per_mK(), *r.uniform_medium_ratio, *r.uniform_medium_ratio);
    os << buf;
  }
  std::snprintf(buf, sizeof buf, "heat flow    %.6g W at dT = %.6g K; energy balance %.2e\n", k.heat_flow_W,
                scene.boundary.hot_K - scene.boundary.cold_K, k.energy_balance);
  os << buf;
  std::snprintf(buf, sizeof buf, "breakdown    contact %.3f, gas %.3f, liquid %.3f\n", k.breakdown.contact,
                k.breakdown.gas, k.breakdown.liquid);
  os << buf;
  std::snprintf(buf, sizeof buf, "solver       %s, relative residual %.2e, %.3g ms total\n", r.steady.solver.c_str(),
                r.steady.relative_residual, 1e3 * r.times.total_s);
  os << buf;
  if (!r.solver_reason.empty()) os << "             (" << r.solver_reason << ")\n";
  const bool automatic = scene.models.conduction != r.conduction_model;  // "auto" chose it for this bed
  std::snprintf(buf, sizeof buf, "model        %s (%sinterior %s), %zu contacts, %zu near pairs; porosity %.4g\n",
                r.conduction_model.c_str(), automatic ? "auto, " : "", to_string(r.interior).c_str(),
                r.contacts->size(), r.near_pairs ? r.near_pairs->size() : std::size_t{0}, r.porosity.porosity);
  os << buf;
  std::snprintf(buf, sizeof buf, "max Biot     %.3g\n", r.max_biot);
  os << buf;
  const FluidReport& f = r.fluid;
  if (f.gas != "vacuum" && f.pressure_Pa > 0.0) {
    std::snprintf(buf, sizeof buf, "gas          %s at %.6g Pa, %.6g K: k_g %.4g W/(m K), mean free path %.3g m\n",
                  f.gas.c_str(), f.pressure_Pa, f.temperature_K, f.gas_conductivity_W_per_mK, f.mean_free_path_m);
    os << buf;
  } else {
    os << "gas          vacuum\n";
  }
  if (f.liquid) {
    std::snprintf(buf, sizeof buf, "liquid       %s: filling angle %.4g deg, saturation %.4g\n", f.liquid->c_str(),
                  f.filling_angle_deg, f.saturation);
    os << buf;
  }
  const CorrelationReport& c = r.correlations;
  if (c.applicable) {
    std::snprintf(buf, sizeof buf, "correlations ZBS %.4g, Hashin-Shtrikman [%.4g, %.4g]", c.zbs_W_per_mK,
                  c.hashin_shtrikman_lower_W_per_mK, c.hashin_shtrikman_upper_W_per_mK);
    os << buf;
    if (c.hadley_W_per_mK) {
      std::snprintf(buf, sizeof buf, ", Hadley %.4g", *c.hadley_W_per_mK);
      os << buf;
    }
    if (c.masamune_smith_W_per_mK) {
      std::snprintf(buf, sizeof buf, ", Masamune-Smith %.4g", *c.masamune_smith_W_per_mK);
      os << buf;
    }
    os << " W/(m K)\n";
  }
  for (const auto& w : r.warnings) os << "warning: " << w << "\n";
  return os.str();
}

ParticleTable particle_table(const RunResult& r) {
  // Rows in input order, `particle` the input row (the run may have renumbered the bed).
  std::vector<std::pair<int, std::size_t>> rows;
  for (std::size_t v = 0; v < r.network.node_count(); ++v) rows.emplace_back(r.input_row(r.network.particle[v]), v);
  std::sort(rows.begin(), rows.end());
  ParticleTable t;
  for (const auto& [row, v] : rows) {
    const Particle& p = r.packing->particles[static_cast<std::size_t>(r.network.particle[v])];
    t.particle.push_back(row);
    t.position_m.push_back(p.position_m);
    t.radius_m.push_back(p.radius_m);
    t.role.emplace_back(role_name(r.network.role[v]));
    t.temperature_K.push_back(r.network.cold_K + r.final_rise_K()[v]);
  }
  return t;
}

PairTable pair_table(const RunResult& r) {
  // Pairs named by input rows (i < j), sorted as a contact file is: contacts, then near pairs apart
  // (gap_m > 0, gas only), in the order of the conductances.
  const std::size_t n_contacts = r.contacts->size();
  const std::size_t n_near = r.near_pairs && r.conductances.per_contact.size() > n_contacts ? r.near_pairs->size() : 0;
  auto pair_at = [&](std::size_t k) -> const Contact& {
    return k < n_contacts ? (*r.contacts)[k] : (*r.near_pairs)[k - n_contacts];
  };
  std::vector<std::tuple<int, int, std::size_t>> rows;
  for (std::size_t k = 0; k < n_contacts + n_near; ++k) {
    const int a = r.input_row(pair_at(k).i), b = r.input_row(pair_at(k).j);
    rows.emplace_back(std::min(a, b), std::max(a, b), k);
  }
  std::sort(rows.begin(), rows.end());
  PairTable t;
  for (const auto& [i, j, k] : rows) {
    const Contact& c = pair_at(k);
    const EdgeConductance& H = r.conductances.per_contact[k];
    t.i.push_back(i), t.j.push_back(j);
    t.force_N.push_back(c.force_N);
    t.contact_radius_m.push_back(r.conductances.contact_radius_m[k]);
    t.H_contact_W_per_K.push_back(H.contact_W_per_K);
    t.H_gas_W_per_K.push_back(H.gas_W_per_K);
    t.H_liquid_W_per_K.push_back(H.liquid_W_per_K);
    t.gap_m.push_back(-c.overlap_m);
  }
  return t;
}

void write_temperatures_csv(const RunResult& r, const std::filesystem::path& path) {
  const ParticleTable t = particle_table(r);
  write_file_atomically(path, [&](std::ostream& os) {
    os << "particle,x_m,y_m,z_m,radius_m,role,temperature_K\n";
    char buf[256];
    for (std::size_t k = 0; k < t.particle.size(); ++k) {
      const Vec3& x = t.position_m[k];
      std::snprintf(buf, sizeof buf, "%d,%.10g,%.10g,%.10g,%.10g,%s,%.12g\n", t.particle[k], x[0], x[1], x[2],
                    t.radius_m[k], t.role[k].c_str(), t.temperature_K[k]);
      os << buf;
    }
  });
}

void write_contacts_csv(const RunResult& r, const std::filesystem::path& path) {
  const PairTable t = pair_table(r);
  write_file_atomically(path, [&](std::ostream& os) {
    os << "i,j,force_N,contact_radius_m,H_contact_W_per_K,H_gas_W_per_K,H_liquid_W_per_K,gap_m\n";
    char buf[320];
    for (std::size_t k = 0; k < t.i.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%d,%d,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", t.i[k], t.j[k], t.force_N[k],
                    t.contact_radius_m[k], t.H_contact_W_per_K[k], t.H_gas_W_per_K[k], t.H_liquid_W_per_K[k],
                    t.gap_m[k]);
      os << buf;
    }
  });
}

nlohmann::json tensor_to_json(const KeffTensor& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : t.k_W_per_mK) rows.push_back({row[0], row[1], row[2]});
  return {{"k_W_per_mK", rows},
          {"eigenvalues_W_per_mK", {t.eigenvalues_W_per_mK[0], t.eigenvalues_W_per_mK[1], t.eigenvalues_W_per_mK[2]}},
          {"anisotropy", t.anisotropy},
          {"asymmetry", t.asymmetry},
          {"rows", "flux along x, y, z per unit mean gradient along x, y, z (columns)"}};
}

std::string tensor_summary_text(const KeffTensor& t) {
  char buf[256];
  std::string out;
  for (std::size_t b = 0; b < 3; ++b) {
    std::snprintf(buf, sizeof buf, "%s %11.6g %11.6g %11.6g   W/(m K)\n", b == 0 ? "tensor      " : "            ",
                  t.k_W_per_mK[b][0], t.k_W_per_mK[b][1], t.k_W_per_mK[b][2]);
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "eigenvalues  %.6g, %.6g, %.6g W/(m K); anisotropy %.4g, asymmetry %.2g\n",
                t.eigenvalues_W_per_mK[0], t.eigenvalues_W_per_mK[1], t.eigenvalues_W_per_mK[2], t.anisotropy,
                t.asymmetry);
  return out + buf;
}

}  // namespace tpdnet
