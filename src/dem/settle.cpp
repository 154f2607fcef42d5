// Quasi-static DEM settling: velocity Verlet over particles (and the piston, or a periodic cell's strain), a
// Verlet neighbour list carrying each contact's tangential spring, pair forces in parallel, gathered per
// particle in a fixed order so that results do not depend on the number of threads.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "dem/neighbour_list.hpp"
#include "dem/team_size.hpp"
#include "dem/vec3_ops.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/dem/dem.hpp"
#include "tpdnet/physics/hertz.hpp"

namespace tpdnet::dem {

namespace {

constexpr double pi = 3.14159265358979323846;

struct WallHit {
  double overlap_m = 0.0;
  Vec3 normal{0.0, 0.0, 0.0};  // into the bed
  double approach_m_per_s = 0.0;
};

// Hertz force of a sphere against a flat wall (R* = r, m* = m), with damping, no friction.
double wall_force_N(const WallHit& h, double radius_m, double mass_kg, const DemContactLaw& law) {
  const hertz::NormalContact hz = hertz::normal_contact(h.overlap_m, radius_m, law.wall_effective_modulus_Pa);
  return std::max(
      0.0, hz.force_N + law.damping_coefficient * std::sqrt(mass_kg * hz.stiffness_N_per_m) * h.approach_m_per_s);
}

double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

class Integrator {
 public:
  Integrator(const DemSystem& system, const DemContactLaw& law, const DemParameters& p)
      : sys_(system), law_(law), p_(p), n_(system.position_m.size()) {
    if (n_ == 0) throw Error("DEM", "no particles to settle");
    x_ = system.position_m;
    v_.assign(n_, {0.0, 0.0, 0.0});
    if (!system.velocity_m_per_s.empty()) {
      if (system.velocity_m_per_s.size() != n_)
        throw InternalError("DEM", "initial velocities and positions differ in number");
      v_ = system.velocity_m_per_s;
    }
    w_.assign(n_, {0.0, 0.0, 0.0});
    f_.assign(n_, {0.0, 0.0, 0.0});
    t_.assign(n_, {0.0, 0.0, 0.0});
    unbalanced_.assign(n_, 0.0);
    mass_.resize(n_);
    inertia_.resize(n_);
    r_min_ = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n_; ++i) {
      const double r = system.radius_m[i];
      if (!(r > 0.0 && std::isfinite(r))) throw Error("DEM particle " + std::to_string(i), "radius must be positive");
      mass_[i] = law.density_kg_per_m3 * 4.0 / 3.0 * pi * r * r * r;
      inertia_[i] = 0.4 * mass_[i] * r * r;
      r_min_ = std::min(r_min_, r);
      r_mean_ += r / static_cast<double>(n_);
    }
    if (sys_.piston) {
      piston_ = sys_.piston->plane;
      if (!(sys_.piston->mass_kg > 0.0)) throw Error("DEM piston", "mass must be positive");
    }
    if (sys_.periodic) {
      if (sys_.piston || !sys_.planes.empty() || !sys_.cylinders.empty() || sys_.planar)
        throw InternalError("DEM", "a periodic cell has no walls and is three-dimensional");
      if (!(sys_.periodic->mass_kg > 0.0) || !(sys_.periodic->stress_Pa > 0.0))
        throw InternalError("DEM", "a periodic cell needs a strain mass and a target stress");
      box_.periodic = {true, true, true};
      box_.length_m = sys_.periodic->length_m;
      for (std::size_t i = 0; i < n_; ++i) box_.wrap(x_[i]);
    }
    for (std::size_t i = 0; i < n_; ++i) r_max_ = std::max(r_max_, system.radius_m[i]);
    skin_m_ = p.skin_fraction * r_min_;
    threaded_ = n_ >= 500;  // below this, starting threads costs more than it saves
    dt_ = p.time_step_s > 0.0 ? p.time_step_s : automatic_time_step();
    viscous_rate_ = p.viscous_decay_steps > 0.0 ? 1.0 / (p.viscous_decay_steps * dt_) : 0.0;
    rattler_rate_ = p.rattler_decay_steps > 0.0 ? 1.0 / (p.rattler_decay_steps * dt_) : 0.0;
    wall_count_.assign(n_, 0);
  }

  SettledState run(const SettleProgressFn& progress) {
    const auto start = std::chrono::steady_clock::now();
    rebuild();
    compute_forces();
    SettleReport rep;
    rep.time_step_s = dt_;
    rep.load_N = sys_.piston ? sys_.piston->load_N : 0.0;
    long step = 0;
    for (; step < p_.stop.max_steps; ++step) {
      kick();
      drift();
      if (needs_rebuild()) rebuild();
      compute_forces();
      kick();
      if (threaded_) team_.step();
      if ((step + 1) % p_.stop.check_interval == 0) {
        const SettleProgress s = status(step + 1);
        if (progress) progress(s);
        // Compaction over (the bed has come nearly to rest once): damp harder for the quasi-static tail.
        if (!relaxing_ && s.kinetic_ratio < p_.relax_kinetic_ratio) relaxing_ = true;
        if (settled(s)) {
          rep.converged = true;
          ++step;
          break;
        }
      }
    }
    const SettleProgress s = status(step);
    rep.steps = step;
    rep.simulated_time_s = static_cast<double>(step) * dt_;
    rep.kinetic_ratio = s.kinetic_ratio;
    rep.force_ratio = s.force_ratio;
    rep.piston_force_N = s.piston_force_N;
    rep.stress_Pa = s.stress_Pa;
    rep.target_stress_Pa = s.target_stress_Pa;
    rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rep.particle_steps_per_s = static_cast<double>(step) * static_cast<double>(n_) / std::max(rep.wall_s, 1e-9);
    return finish(rep);
  }

 private:
  // 0.2 of the period scale sqrt(m / k) of the stiffest contact expected: ten times the reference force.
  double automatic_time_step() const {
    if (!(p_.reference_force_N > 0.0)) throw Error("DEM", "an automatic time step needs a reference contact force");
    const double m = law_.density_kg_per_m3 * 4.0 / 3.0 * pi * r_min_ * r_min_ * r_min_;
    const double F = 10.0 * p_.reference_force_N;
    double dt = std::numeric_limits<double>::infinity();
    for (const auto& [R, mstar, E] : {std::tuple{0.5 * r_min_, 0.5 * m, law_.effective_modulus_Pa},
                                      std::tuple{r_min_, m, law_.wall_effective_modulus_Pa}}) {
      const double k = hertz::normal_contact(hertz::overlap_from_force_m(F, R, E), R, E).stiffness_N_per_m;
      dt = std::min(dt, 0.2 * std::sqrt(mstar / k));
    }
    return dt;
  }

  // A particle has moved half the skin since the list was built; in a periodic cell, its move besides the
  // cell's strain (by the minimum image), with the strain's own change of the pair distances.
  bool needs_rebuild() const {
    const double s = sys_.periodic ? box_.length_m[0] / built_length_m_[0] : 1.0;
    double worst = 0.0;
#pragma omp parallel for schedule(static) if (threaded_) num_threads(team_.threads()) reduction(max : worst)
    for (long i = 0; i < static_cast<long>(n_); ++i) {
      const Vec3 d = box_.displacement(s * x_built_[i], x_[i]);
      worst = std::max(worst, dot(d, d));
    }
    return 2.0 * std::sqrt(worst) + std::abs(1.0 - s) * (2.0 * r_max_ + skin_m_) > skin_m_;
  }

  void rebuild() {
    list_ = rebuild_neighbour_list(list_, x_, sys_.radius_m, skin_m_, box_);
    x_built_ = x_;
    built_length_m_ = box_.length_m;
    pair_force_.assign(list_.pairs.size(), {0.0, 0.0, 0.0});
    pair_torque_.assign(list_.pairs.size(), {0.0, 0.0, 0.0});
    pair_tangential_.assign(list_.pairs.size(), {0.0, 0.0, 0.0});
    pair_elastic_.assign(list_.pairs.size(), 0.0);
    pair_active_.assign(list_.pairs.size(), 0);
    pair_virial_.assign(list_.pairs.size(), 0.0);
  }

  void kick() {
    const double h = 0.5 * dt_;
#pragma omp parallel for schedule(static) if (threaded_) num_threads(team_.threads())
    for (long i = 0; i < static_cast<long>(n_); ++i) {
      v_[i] += (h / mass_[i]) * f_[i];
      w_[i] += (h / inertia_[i]) * t_[i];
    }
    if (piston_) {
      piston_speed_ += h * piston_accel_;
      const double cap = sys_.piston->max_speed_m_per_s;
      if (cap > 0.0) piston_speed_ = std::clamp(piston_speed_, -cap, cap);
    }
    if (sys_.periodic) {
      strain_rate_ += h * strain_accel_;
      const double cap = sys_.periodic->max_speed_m_per_s / (2.0 * r_mean_);
      if (cap > 0.0) strain_rate_ = std::clamp(strain_rate_, -cap, cap);
    }
  }

  void drift() {
#pragma omp parallel for schedule(static) if (threaded_) num_threads(team_.threads())
    for (long i = 0; i < static_cast<long>(n_); ++i) x_[i] += dt_ * v_[i];
    if (piston_) piston_->point_m += (dt_ * piston_speed_) * piston_->normal;
    if (sys_.periodic) {  // the cell and every position with it (the velocities are relative to that flow)
      const double s = 1.0 + dt_ * strain_rate_;
      for (double& L : box_.length_m) L *= s;
#pragma omp parallel for schedule(static) if (threaded_) num_threads(team_.threads())
      for (long i = 0; i < static_cast<long>(n_); ++i) {
        x_[i] = s * x_[i];
        box_.wrap(x_[i]);
      }
    }
  }

  void compute_forces() {
    const auto& pairs = list_.pairs;
    const long np = static_cast<long>(pairs.size());
#pragma omp parallel for schedule(static) if (threaded_) num_threads(team_.threads())
    for (long k = 0; k < np; ++k) {
      const int i = pairs[k].first, j = pairs[k].second;
      const Vec3 d = box_.displacement(x_[i], x_[j]);
      const double ri = sys_.radius_m[i], rj = sys_.radius_m[j];
      const double d2 = dot(d, d);
      if (d2 >= (ri + rj) * (ri + rj) || d2 == 0.0) {  // apart: no force, the spring is released
        if (pair_active_[k]) {
          list_.shear_m[k] = {0.0, 0.0, 0.0};
          pair_tangential_[k] = {0.0, 0.0, 0.0};
          pair_elastic_[k] = 0.0;
          pair_active_[k] = 0;
        }
        pair_virial_[k] = 0.0;
        continue;
      }
      const double dist = std::sqrt(d2);
      PairKinematics kin;
      kin.overlap_m = ri + rj - dist;
      pair_active_[k] = 1;
      kin.normal = (1.0 / dist) * d;
      kin.effective_radius_m = ri * rj / (ri + rj);
      kin.effective_mass_kg = mass_[i] * mass_[j] / (mass_[i] + mass_[j]);
      // (in a periodic cell the strain's flow adds -rate d to i's velocity relative to j's)
      kin.relative_velocity_m_per_s = v_[i] - v_[j] - strain_rate_ * d + cross(ri * w_[i] + rj * w_[j], kin.normal);
      const PairForce pf = pair_force(kin, law_, dt_, list_.shear_m[k]);
      pair_force_[k] = pf.force_on_i_N;
      pair_torque_[k] = cross(kin.normal, pf.tangential_N);
      pair_tangential_[k] = pf.tangential_N;
      pair_elastic_[k] = pf.elastic_normal_N;
      pair_virial_[k] = -dot(pf.force_on_i_N, d);  // f . l of the pair, positive when it pushes apart
    }

    const double alpha = relaxing_ ? p_.relax_local_damping : p_.local_damping;
    // The piston's reaction is summed below in particle order: an OpenMP sum reduction adds in an order
    // that depends on the team, and its last bits then steered the piston, and the whole bed, apart on
    // 1 and 2 threads (positions up to 7 mm apart on a 500-sphere settle).
    if (piston_) piston_part_.assign(n_, 0.0);
#pragma omp parallel for schedule(static) if (threaded_) num_threads(team_.threads())
    for (long i = 0; i < static_cast<long>(n_); ++i) {
      Vec3 f{0.0, 0.0, 0.0}, t{0.0, 0.0, 0.0};
      const double ri = sys_.radius_m[i];
      int touching = 0;
      for (int e = list_.offsets[i]; e < list_.offsets[i + 1]; ++e) {
        const auto [k, is_first] = list_.incidence[e];
        if (!pair_active_[k]) continue;
        ++touching;
        if (is_first)
          f += pair_force_[k];
        else
          f -= pair_force_[k];
        t += ri * pair_torque_[k];
      }
      int walls = 0;
      auto apply = [&](const WallHit& h) {
        const double fn = wall_force_N(h, ri, mass_[i], law_);
        f += fn * h.normal;
        ++walls;
        return fn;
      };
      for (const PlaneWall& w : sys_.planes) {
        const double gap = dot(x_[i] - w.point_m, w.normal) - ri;
        if (gap < 0.0) apply({-gap, w.normal, -dot(v_[i], w.normal)});
      }
      for (const CylinderWall& c : sys_.cylinders) {
        Vec3 rho = x_[i] - c.centre_m;
        rho[c.axis] = 0.0;
        const double rr = norm(rho);
        const double overlap = rr + ri - c.radius_m;
        if (overlap > 0.0 && rr > 0.0) {
          const Vec3 inward = (-1.0 / rr) * rho;
          apply({overlap, inward, -dot(v_[i], inward)});
        }
      }
      if (piston_) {
        const double gap = dot(x_[i] - piston_->point_m, piston_->normal) - ri;
        if (gap < 0.0) piston_part_[i] = apply({-gap, piston_->normal, piston_speed_ - dot(v_[i], piston_->normal)});
      }
      f += mass_[i] * sys_.gravity_m_per_s2;
      if (sys_.planar) f[2] = 0.0, t[0] = 0.0, t[1] = 0.0;
      unbalanced_[i] = norm(f);
      wall_count_[i] = walls;
      // Cundall's local damping: oppose each velocity component by a fraction of the force on it.
      // A mild viscous drag on every particle, and a strong one on particles touching nothing (rattlers in
      // their cages, loose particles) so that none flies or spins for ever. Neither acts at rest.
      const double drag = touching + walls == 0 ? rattler_rate_ : viscous_rate_;
      for (int d = 0; d < 3; ++d) {
        f[d] -= alpha * std::abs(f[d]) * sign(v_[i][d]) + drag * mass_[i] * v_[i][d];
        t[d] -= alpha * std::abs(t[d]) * sign(w_[i][d]) + drag * inertia_[i] * w_[i][d];
      }
      f_[i] = f;
      t_[i] = t;
    }
    if (piston_) {
      double piston_reaction = 0.0;
      for (const double part : piston_part_) piston_reaction += part;
      piston_reaction_ = piston_reaction;
      double a = (sys_.piston->load_N - piston_reaction) / sys_.piston->mass_kg;
      a -= alpha * std::abs(a) * sign(piston_speed_);
      piston_accel_ = a;
    }
    if (sys_.periodic) {
      // The mean stress summed in pair order (any team gives the same bits), and the cell's strain driven
      // like a piston on each face: (stress - target) x face area over the mass, per edge length.
      double virial = 0.0;
      for (const double v : pair_virial_) virial += v;
      const Vec3& L = box_.length_m;
      const double volume = L[0] * L[1] * L[2];
      stress_Pa_ = virial / (3.0 * volume);
      const double face = std::cbrt(volume) * std::cbrt(volume);
      double a = (stress_Pa_ - sys_.periodic->stress_Pa) * face / (sys_.periodic->mass_kg * std::cbrt(volume));
      a -= alpha * std::abs(a) * sign(strain_rate_);
      strain_accel_ = a;
    }
  }

  SettleProgress status(long step) const {
    SettleProgress s;
    s.step = step;
    s.time_s = static_cast<double>(step) * dt_;
    double kinetic = 0.0, worst = 0.0, sum = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      kinetic += 0.5 * mass_[i] * dot(v_[i], v_[i]) + 0.5 * inertia_[i] * dot(w_[i], w_[i]);
      worst = std::max(worst, unbalanced_[i]);
    }
    for (double e : pair_elastic_)
      if (e > 0.0) sum += e, ++count;
    const double mean_force = count > 0 ? sum / static_cast<double>(count) : 0.0;
    const double load = sys_.piston ? sys_.piston->load_N : p_.reference_force_N;
    s.kinetic_ratio = kinetic / (std::max(load, 1e-300) * r_mean_);
    s.force_ratio = mean_force > 0.0 ? worst / mean_force : std::numeric_limits<double>::infinity();
    s.piston_force_N = piston_reaction_;
    s.load_N = sys_.piston ? sys_.piston->load_N : 0.0;
    if (sys_.periodic) s.stress_Pa = stress_Pa_, s.target_stress_Pa = sys_.periodic->stress_Pa;
    return s;
  }

  bool settled(const SettleProgress& s) const {
    if (s.kinetic_ratio > p_.stop.kinetic_ratio || s.force_ratio > p_.stop.force_ratio) return false;
    if (sys_.piston && std::abs(s.piston_force_N - s.load_N) > p_.stop.load_ratio * s.load_N) return false;
    if (sys_.periodic && std::abs(s.stress_Pa - s.target_stress_Pa) > p_.stop.load_ratio * s.target_stress_Pa)
      return false;
    return true;
  }

  SettledState finish(SettleReport rep) const {
    SettledState out;
    out.position_m = x_;
    out.wall_contact_count = wall_count_;
    std::vector<int> degree(wall_count_.begin(), wall_count_.end());
    for (std::size_t k = 0; k < list_.pairs.size(); ++k) {
      if (pair_elastic_[k] <= 0.0) continue;
      const auto [i, j] = list_.pairs[k];
      out.contacts.push_back({i, j, pair_elastic_[k]});
      out.tangential_N.push_back(pair_tangential_[k]);
      ++degree[i], ++degree[j];
      const Vec3 d = box_.displacement(x_[i], x_[j]);
      const double overlap = sys_.radius_m[i] + sys_.radius_m[j] - norm(d);
      rep.max_overlap_ratio = std::max(rep.max_overlap_ratio, overlap / std::min(sys_.radius_m[i], sys_.radius_m[j]));
    }
    rep.contacts = out.contacts.size();
    rep.rattlers = static_cast<std::size_t>(std::count_if(degree.begin(), degree.end(), [](int d) { return d < 2; }));
    if (piston_) out.piston_point_m = piston_->point_m;
    if (sys_.periodic) out.periodic_length_m = box_.length_m;
    out.report = rep;
    return out;
  }

  const DemSystem& sys_;
  const DemContactLaw law_;
  const DemParameters p_;
  const std::size_t n_;
  std::vector<Vec3> x_, v_, w_, f_, t_, x_built_;
  std::vector<double> mass_, inertia_, unbalanced_;
  std::vector<int> wall_count_;
  bool threaded_ = false;
  TeamSize team_{omp_get_max_threads()};
  bool relaxing_ = false;  // past compaction: the stronger local damping applies
  PeriodicBox box_;        // the periodic cell's axes and current edges (none: walls)
  Vec3 built_length_m_{0.0, 0.0, 0.0};
  double strain_rate_ = 0.0, strain_accel_ = 0.0, stress_Pa_ = 0.0;  // d ln L / dt, its rate, the mean stress
  std::vector<double> pair_virial_;                                  // f . l per pair (periodic cell)
  double r_max_ = 0.0;
  double r_min_ = 0.0, r_mean_ = 0.0, skin_m_ = 0.0, dt_ = 0.0, viscous_rate_ = 0.0, rattler_rate_ = 0.0;
  NeighbourList list_;
  std::vector<Vec3> pair_force_, pair_torque_, pair_tangential_;
  std::vector<double> pair_elastic_;
  std::vector<char> pair_active_;  // touching at the last force evaluation
  std::optional<PlaneWall> piston_;
  double piston_speed_ = 0.0, piston_accel_ = 0.0, piston_reaction_ = 0.0;
  std::vector<double> piston_part_;  // each particle's push on the piston this step
};

}  // namespace

SettledState settle(const DemSystem& system, const DemContactLaw& law, const DemParameters& parameters,
                    const SettleProgressFn& progress) {
  if (system.radius_m.size() != system.position_m.size())
    throw InternalError("DEM", "positions and radii differ in number");
  if (parameters.stop.check_interval < 1) throw Error("DEM", "check_interval must be at least 1");
  Integrator integrator(system, law, parameters);
  return integrator.run(progress);
}

}  // namespace tpdnet::dem
