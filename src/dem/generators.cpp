// Builds the seed's 2-D and 3-D beds: starting placements, walls and piston, the softened contact law,
// then DEM settling; the settled positions and elastic contact forces become a Packing and its contacts.
#include "tpdnet/dem/generators.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>

#include "base/format.hpp"
#include "dem/vec3_ops.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/base/spatial_index.hpp"
#include "tpdnet/geometry/porosity.hpp"
#include "tpdnet/physics/hertz.hpp"

namespace tpdnet::dem {

namespace {

constexpr double pi = 3.14159265358979323846;

// Uniform in [0, 1) from the generator's raw bits (the same on every platform, unlike
// std::uniform_real_distribution).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct Setup {
  DemSystem system;
  double reference_force_N = 0.0;
  double wall_area_or_length = 0.0;  // piston face (3-D area, 2-D length) for the solid fraction
  double solid_volume_m3 = 0.0;      // periodic3d: the spheres' (for the solid fraction of the cell)
};

Setup setup_bed2d(const BedSpec& s, std::mt19937_64& rng) {
  if (s.per_row < 2 || s.rows < 2) throw Error("DEM bed", "per_row, rows: bed2d needs at least 2 x 2 spheres");
  if (!(s.removal_fraction >= 0.0 && s.removal_fraction < 0.5))
    throw Error("DEM bed",
                "removal_fraction: must lie in [0, 0.5), got " + detail::format_number(s.removal_fraction, "%g"));
  const double r = s.radius_m, gap = 0.005, spacing = 2.0 * r * (1.0 + gap), jitter = 0.002 * r;
  std::vector<Vec3> sites;
  for (int row = 0; row < s.rows; ++row)
    for (int k = 0; k < s.per_row; ++k)
      sites.push_back({(k + 0.5 * (row % 2)) * spacing, row * spacing * std::sqrt(3.0) / 2.0, 0.0});
  // Remove a fraction at random: a Fisher-Yates shuffle on our own uniform numbers.
  std::vector<std::size_t> idx(sites.size());
  std::iota(idx.begin(), idx.end(), 0);
  for (std::size_t i = idx.size() - 1; i > 0; --i)
    std::swap(idx[i], idx[static_cast<std::size_t>(unit(rng) * static_cast<double>(i + 1))]);
  const auto removed = static_cast<std::size_t>(std::floor(s.removal_fraction * static_cast<double>(sites.size())));
  std::vector<bool> keep(sites.size(), true);
  for (std::size_t k = 0; k < removed; ++k) keep[idx[k]] = false;

  Setup out;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    if (!keep[i]) continue;
    Vec3 p = sites[i];
    p[0] += jitter * (2.0 * unit(rng) - 1.0);
    p[1] += jitter * (2.0 * unit(rng) - 1.0);
    out.system.position_m.push_back(p);
    out.system.radius_m.push_back(r);
  }
  out.system.planar = true;
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
  for (const Vec3& p : out.system.position_m) {
    x_lo = std::min(x_lo, p[0] - r), x_hi = std::max(x_hi, p[0] + r);
    y_lo = std::min(y_lo, p[1] - r), y_hi = std::max(y_hi, p[1] + r);
  }
  const bool parallel = s.direction == LoadDirection::parallel;  // heat flows along y
  PistonWall piston;
  piston.load_N = s.load_N;
  auto& planes = out.system.planes;
  if (parallel) {
    planes.push_back({{x_lo, 0, 0}, {1, 0, 0}});
    planes.push_back({{x_hi, 0, 0}, {-1, 0, 0}});
    planes.push_back({{0, y_lo, 0}, {0, 1, 0}});
    piston.plane = {{0, y_hi, 0}, {0, -1, 0}};
    out.wall_area_or_length = x_hi - x_lo;
  } else {
    planes.push_back({{0, y_lo, 0}, {0, 1, 0}});
    planes.push_back({{0, y_hi, 0}, {0, -1, 0}});
    planes.push_back({{x_lo, 0, 0}, {1, 0, 0}});
    piston.plane = {{x_hi, 0, 0}, {-1, 0, 0}};
    out.wall_area_or_length = y_hi - y_lo;
  }
  const double chains = out.wall_area_or_length / (2.0 * r);
  out.reference_force_N = s.load_N / chains;
  piston.mass_kg = chains;  // scaled below by the particle mass
  out.system.piston = piston;
  return out;
}

Setup setup_coaxial3d(const BedSpec& s, std::mt19937_64& rng) {
  const double r = s.radius_m, R = s.cylinder_radius_m;
  if (s.particles < 10) throw Error("DEM bed", "particles: coaxial3d needs at least 10 particles");
  if (!(R > 3.0 * r)) throw Error("DEM bed", "cylinder_radius_m: must exceed three particle radii");
  // The settle's cell grid numbers cells by their index along each axis: a container of 1e30 m overflowed
  // them (undefined behaviour the sanitizers caught); no bed of spheres needs more than 1e4 radii across.
  if (!(R <= 1e4 * r))
    throw Error("DEM bed", "cylinder_radius_m: must not exceed 1e4 particle radii (" +
                               detail::format_number(1e4 * r, "%g") + " m), got " + detail::format_number(R, "%g"));
  if (!(s.initial_fraction > 0.0 && s.initial_fraction <= 0.33))
    throw Error("DEM bed", "initial_fraction: random placement works up to 0.33, got " +
                               detail::format_number(s.initial_fraction, "%g"));
  const double v_sphere = 4.0 / 3.0 * pi * r * r * r;
  const double length = s.particles * v_sphere / (s.initial_fraction * pi * R * R);
  // Random sequential placement without overlaps, checked on the spatial index (cells 2r wide).
  CellGrid placed(2.0 * r, {0.0, 0.0, 0.0});
  Setup out;
  auto& pos = out.system.position_m;
  const long long max_attempts = 2000LL * s.particles;
  long long attempts = 0;
  while (static_cast<int>(pos.size()) < s.particles) {
    if (++attempts > max_attempts)
      throw Error("DEM bed", "initial_fraction: random placement could not fit the particles; lower initial_fraction");
    const double rho = (R - r) * std::sqrt(unit(rng)), theta = 2.0 * pi * unit(rng);
    const Vec3 p{rho * std::cos(theta), rho * std::sin(theta), r + (length - 2.0 * r) * unit(rng)};
    bool free = true;
    placed.for_each_candidate_near(p, [&](int j) {
      const Vec3 d = pos[static_cast<std::size_t>(j)] - p;
      if (dot(d, d) < 4.0 * r * r * 1.0001) free = false;
    });
    if (!free) continue;
    placed.insert(p);
    pos.push_back(p);
  }
  out.system.radius_m.assign(pos.size(), r);
  out.system.planes.push_back({{0, 0, 0}, {0, 0, 1}});
  out.system.cylinders.push_back({2, {0, 0, 0}, R});
  PistonWall piston;
  piston.plane = {{0, 0, length}, {0, 0, -1}};
  piston.load_N = s.load_N;
  const double touching = 0.5 * (R / r) * (R / r);  // spheres against the piston: half its area, roughly
  out.reference_force_N = s.load_N / touching;
  piston.mass_kg = touching;
  out.system.piston = piston;
  out.wall_area_or_length = pi * R * R;
  return out;
}

// Random sequential placement in a periodic box: a bin grid of edge >= the largest diameter, wrapped.
class PeriodicPlacement {
 public:
  PeriodicPlacement(const Vec3& length_m, double edge_m) {
    box_.periodic = {true, true, true};
    box_.length_m = length_m;
    for (int d = 0; d < 3; ++d) n_[d] = std::max(1, static_cast<int>(std::floor(length_m[d] / edge_m)));
    bins_.resize(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]);
  }
  // Whether a sphere of radius r at p overlaps none placed (by the minimum image).
  bool free(const Vec3& p, double r, const std::vector<Vec3>& pos, const std::vector<double>& radius) const {
    const auto b = bin_of(p);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const std::array<int, 3> c{wrap(b[0] + dx, 0), wrap(b[1] + dy, 1), wrap(b[2] + dz, 2)};
          for (const int j : bins_[index(c)]) {
            const Vec3 d = box_.displacement(p, pos[static_cast<std::size_t>(j)]);
            const double reach = r + radius[static_cast<std::size_t>(j)];
            if (dot(d, d) < reach * reach * 1.0001) return false;
          }
        }
    return true;
  }
  void insert(int i, const Vec3& p) { bins_[index(bin_of(p))].push_back(i); }

 private:
  std::array<int, 3> bin_of(const Vec3& p) const {
    std::array<int, 3> b{};
    for (int d = 0; d < 3; ++d) b[d] = std::clamp(static_cast<int>(p[d] / box_.length_m[d] * n_[d]), 0, n_[d] - 1);
    return b;
  }
  int wrap(int i, int d) const { return ((i % n_[d]) + n_[d]) % n_[d]; }
  std::size_t index(const std::array<int, 3>& c) const {
    return static_cast<std::size_t>(c[0]) +
           static_cast<std::size_t>(n_[0]) * (c[1] + static_cast<std::size_t>(n_[1]) * c[2]);
  }
  PeriodicBox box_;
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::vector<int>> bins_;
};

Setup setup_periodic3d(const BedSpec& s, std::mt19937_64& rng) {
  const double r = s.radius_m;
  if (s.particles < 100) throw Error("DEM bed", "particles: periodic3d needs at least 100 particles");
  if (!(s.radius_spread >= 0.0 && s.radius_spread <= 0.5))
    throw Error("DEM bed", "radius_spread: must lie in [0, 0.5], got " + detail::format_number(s.radius_spread, "%g"));
  if (!(s.initial_fraction > 0.0 && s.initial_fraction <= 0.3))
    throw Error("DEM bed", "initial_fraction: random placement in a periodic cell works up to 0.3, got " +
                               detail::format_number(s.initial_fraction, "%g"));
  if (!(s.stress_Pa > 0.0 && std::isfinite(s.stress_Pa))) throw Error("DEM bed", "stress_Pa: must be positive");
  for (int d = 0; d < 3; ++d)
    if (!(s.box_aspect[d] >= 0.25 && s.box_aspect[d] <= 4.0))
      throw Error("DEM bed", "box_aspect: each edge's share must lie in [0.25, 4]");
  Setup out;
  auto& radius = out.system.radius_m;
  double volume = 0.0;
  for (int i = 0; i < s.particles; ++i) {
    radius.push_back(r * (1.0 + s.radius_spread * (2.0 * unit(rng) - 1.0)));
    volume += 4.0 / 3.0 * pi * radius.back() * radius.back() * radius.back();
  }
  const double r_max = r * (1.0 + s.radius_spread);
  const double scale = std::cbrt(volume / s.initial_fraction / (s.box_aspect[0] * s.box_aspect[1] * s.box_aspect[2]));
  PeriodicCell cell;
  for (int d = 0; d < 3; ++d) cell.length_m[d] = scale * s.box_aspect[d];
  // The cell must stay wider than two neighbour searches (the minimum image) when compressed to a solid
  // fraction of 0.7 (beyond any random packing).
  for (int d = 0; d < 3; ++d)
    if (!(cell.length_m[d] * std::cbrt(s.initial_fraction / 0.7) > 2.0 * (2.0 * r_max * 1.2)))
      throw Error("DEM bed",
                  "particles: too few for the periodic cell's shortest edge to stay more than four of the "
                  "largest diameters long; add particles or make box_aspect less uneven");
  PeriodicPlacement placed(cell.length_m, 2.0 * r_max);
  auto& pos = out.system.position_m;
  const long long max_attempts = 2000LL * s.particles;
  long long attempts = 0;
  for (int i = 0; i < s.particles; ++i) {
    for (;;) {
      if (++attempts > max_attempts)
        throw Error("DEM bed",
                    "initial_fraction: random placement could not fit the particles; lower initial_fraction");
      const Vec3 p{cell.length_m[0] * unit(rng), cell.length_m[1] * unit(rng), cell.length_m[2] * unit(rng)};
      if (!placed.free(p, radius[static_cast<std::size_t>(i)], pos, radius)) continue;
      placed.insert(i, p);
      pos.push_back(p);
      break;
    }
  }
  // A mean contact force from the stress: sigma = (N Z / 2) <f> <l> / (3 V) with l = 2 r, at a solid
  // fraction of about 0.6 and Z = 6: <f> = 4 pi r^2 sigma / (0.6 x 6).
  out.reference_force_N = 4.0 * pi * r * r * s.stress_Pa / 3.6;
  // The strain's mass: the particles on one face of the cell, as the piston's.
  const double face = std::cbrt(cell.length_m[0] * cell.length_m[1] * cell.length_m[2]);
  cell.mass_kg = (face / (2.0 * r)) * (face / (2.0 * r));  // scaled below by the particle mass
  cell.stress_Pa = s.stress_Pa;
  out.system.periodic = cell;
  out.solid_volume_m3 = volume;
  return out;
}

}  // namespace

LoadDirection load_direction_from_string(std::string_view name) {
  if (name == "parallel") return LoadDirection::parallel;
  if (name == "perpendicular") return LoadDirection::perpendicular;
  throw Error("direction \"" + std::string(name) + "\"", "unknown load direction (known: parallel, perpendicular)");
}
std::string to_string(LoadDirection d) { return d == LoadDirection::parallel ? "parallel" : "perpendicular"; }

Generator generator_from_string(std::string_view name) {
  if (name == "bed2d") return Generator::bed2d;
  if (name == "coaxial3d") return Generator::coaxial3d;
  if (name == "periodic3d") return Generator::periodic3d;
  throw Error("generator \"" + std::string(name) + "\"", "unknown DEM generator (known: bed2d, coaxial3d, periodic3d)");
}
std::string to_string(Generator g) {
  return g == Generator::bed2d ? "bed2d" : g == Generator::coaxial3d ? "coaxial3d" : "periodic3d";
}

GeneratedBed generate_bed(const BedSpec& spec, const Solid& solid, const DemSettings& settings,
                          const SettleProgressFn& progress) {
  if (!(spec.radius_m > 0.0 && std::isfinite(spec.radius_m)))
    throw Error("DEM bed", "radius_m: must be a positive finite number");
  const bool periodic = spec.generator == Generator::periodic3d;
  if (!periodic && !(spec.load_N > 0.0 && std::isfinite(spec.load_N)))
    throw Error("DEM bed", "load_N: must be positive");
  std::mt19937_64 rng(spec.seed);
  Setup setup = spec.generator == Generator::bed2d       ? setup_bed2d(spec, rng)
                : spec.generator == Generator::coaxial3d ? setup_coaxial3d(spec, rng)
                                                         : setup_periodic3d(spec, rng);
  setup.system.gravity_m_per_s2 = settings.gravity_m_per_s2;
  if (setup.system.planar && settings.gravity_m_per_s2[2] != 0.0)
    throw Error("DEM settling",
                "gravity_m_per_s2: the 2-D bed moves in the x-y plane: gravity must have no z component");
  const double r = spec.radius_m;
  const double mass = solid.density_kg_per_m3 * 4.0 / 3.0 * pi * r * r * r;

  // Softening: the modulus for which the reference force gives the target overlap (never stiffer than real).
  const double real_E_star = hertz::effective_modulus_Pa(solid.youngs_modulus_Pa, solid.poisson_ratio,
                                                         solid.youngs_modulus_Pa, solid.poisson_ratio);
  const double target = settings.target_overlap_ratio * r;
  double scale = settings.modulus_scale;
  if (scale <= 0.0) {
    if (!(settings.target_overlap_ratio > 0.0 && settings.target_overlap_ratio < 0.05))
      throw Error("DEM settling", "target_overlap_ratio: must lie in (0, 0.05)");
    // Hertz's force is proportional to E*: the E* that gives the reference force at the target overlap.
    const double E_star = setup.reference_force_N / hertz::force_from_overlap_N(target, 0.5 * r, 1.0);
    scale = std::min(1.0, E_star / real_E_star);
  }
  const DemContactLaw law = make_contact_law(solid, settings.restitution, scale);

  // Compaction speed: a particle struck at this speed by the piston overlaps it by at most twenty target overlaps.
  // (the energy a Hertz wall contact stores up to overlap d is 0.4 F(d) d); a periodic cell's strain brings
  // neighbours together no faster.
  const double d = 20.0 * target;
  const double max_speed =
      std::sqrt(2.0 * 0.4 * hertz::force_from_overlap_N(d, r, law.wall_effective_modulus_Pa) * d / mass);
  if (setup.system.piston) {
    setup.system.piston->mass_kg *= mass;
    setup.system.piston->max_speed_m_per_s = max_speed;
  } else {
    setup.system.periodic->mass_kg *= mass;
    setup.system.periodic->max_speed_m_per_s = max_speed;
  }

  DemParameters parameters;
  parameters.time_step_s = settings.time_step_s;
  parameters.reference_force_N = setup.reference_force_N;
  parameters.local_damping = settings.local_damping;
  parameters.relax_local_damping = settings.relax_local_damping;
  parameters.viscous_decay_steps = settings.viscous_decay_steps;
  parameters.rattler_decay_steps = settings.rattler_decay_steps;
  parameters.stop = settings.stop;
  const SettledState state = settle(setup.system, law, parameters, progress);

  GeneratedBed bed;
  DemSummary& sum = bed.summary;
  sum.settle = state.report;
  sum.modulus_scale = scale;
  sum.reference_force_N = setup.reference_force_N;
  bed.packing.material_names.push_back(solid.name);
  for (std::size_t i = 0; i < state.position_m.size(); ++i)
    bed.packing.particles.push_back({state.position_m[i], setup.system.radius_m[i], 0});
  bed.contacts = state.contacts;
  bed.tangential_N = state.tangential_N;
  const double n = static_cast<double>(bed.packing.size());
  std::vector<int> degree(state.wall_contact_count);
  std::vector<int> particle_degree(bed.packing.size(), 0);
  for (const ContactForce& c : bed.contacts)
    ++degree[c.i], ++degree[c.j], ++particle_degree[c.i], ++particle_degree[c.j];
  sum.mean_coordination = 2.0 * static_cast<double>(bed.contacts.size()) / n;
  double total = 0.0, count = 0.0;
  for (std::size_t i = 0; i < degree.size(); ++i)
    if (degree[i] >= 2) total += particle_degree[i], count += 1.0;
  sum.mean_coordination_non_rattlers = count > 0.0 ? total / count : 0.0;

  // Solid fraction inside the walls.
  const Vec3& pp = state.piston_point_m;
  if (periodic) {
    // Wrapped into the cell [0, L): the packing's box, periodic along every axis.
    const Vec3& L = state.periodic_length_m;
    bed.packing.box.periodic = {true, true, true};
    bed.packing.box.lo_m = {0.0, 0.0, 0.0};
    bed.packing.box.length_m = L;
    sum.solid_fraction = setup.solid_volume_m3 / (L[0] * L[1] * L[2]);
    sum.core_porosity = 1.0 - sum.solid_fraction;  // the whole cell is its core: no walls
    sum.periodic_length_m = L;
  } else if (spec.generator == Generator::bed2d) {
    const bool parallel = spec.direction == LoadDirection::parallel;
    const double extent =
        parallel ? pp[1] - setup.system.planes[2].point_m[1] : pp[0] - setup.system.planes[2].point_m[0];
    sum.solid_fraction = n * pi * r * r / (setup.wall_area_or_length * extent);
  } else {
    sum.solid_fraction = n * 4.0 / 3.0 * pi * r * r * r / (setup.wall_area_or_length * pp[2]);
    const double margin = 4.0 * r;  // two diameters from every wall
    if (spec.cylinder_radius_m > margin + 2.0 * r && pp[2] > 2.0 * margin + 2.0 * r)
      sum.core_porosity =
          cylinder_core_porosity(bed.packing, {0.0, 0.0, 0.0}, spec.cylinder_radius_m - margin, margin, pp[2] - margin);
  }
  sum.friction = solid.friction_coefficient;
  std::ostringstream st;
  st << "contact forces from DEM (" << to_string(spec.generator) << ", seed " << spec.seed
     << ") with the modulus scaled by " << scale
     << " for the dynamics; conduction uses the solid's real E* with these equilibrium forces";
  sum.statement = st.str();
  return bed;
}

}  // namespace tpdnet::dem
