// The DEM contact law: softened Hertz normal force (physics/hertz) with restitution damping, Mindlin tangential spring
// with Coulomb's limit (the model of LIGGGHTS' hertz/history pair style; Johnson 1987 sections 4.2, 7.2).
#include <algorithm>
#include <cmath>

#include "base/format.hpp"
#include "dem/vec3_ops.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/dem/dem.hpp"
#include "tpdnet/physics/hertz.hpp"

namespace tpdnet::dem {

namespace {
// Dimensionless Hertz collision: x'' = -max(0, x^1.5 + c sqrt(1.5) x^0.25 x'), x(0) = 0, x'(0) = 1.
// (Length scaled by the maximum elastic overlap scale, time so that the spring constant is one; the
// damping term is c sqrt(m* dF/ddelta) v in these units.) Returns the rebound speed.
double dimensionless_rebound(double c) {
  const double cc = c * std::sqrt(1.5);
  auto accel = [cc](double x, double v) {
    if (x <= 0.0) return 0.0;
    return -std::max(0.0, std::pow(x, 1.5) + cc * std::pow(x, 0.25) * v);
  };
  double x = 0.0, v = 1.0;
  const double h = 2e-4;
  for (int step = 0; step < 1'000'000; ++step) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double x_new = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double v_new = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (x_new <= 0.0 && step > 0) return -v_new;
    x = x_new, v = v_new;
  }
  return 0.0;
}
}  // namespace

double restitution_for_damping(double damping_coefficient) {
  if (!(damping_coefficient >= 0.0)) throw Error("DEM damping", "the damping coefficient must be non-negative");
  return damping_coefficient == 0.0 ? 1.0 : dimensionless_rebound(damping_coefficient);
}

double damping_for_restitution(double restitution) {
  if (!(restitution >= 0.05 && restitution <= 1.0))
    throw Error("DEM settling", "restitution: must lie in [0.05, 1], got " + detail::format_number(restitution, "%g"));
  if (restitution == 1.0) return 0.0;
  double lo = 0.0, hi = 1.0;
  while (restitution_for_damping(hi) > restitution) hi *= 2.0;
  for (int it = 0; it < 60 && hi - lo > 1e-10 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (restitution_for_damping(mid) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

DemContactLaw make_contact_law(const Solid& solid, double restitution, double modulus_scale) {
  if (!(modulus_scale > 0.0 && modulus_scale <= 1.0))
    throw Error("DEM settling", "modulus_scale: must lie in (0, 1], got " + detail::format_number(modulus_scale, "%g"));
  const double E = solid.youngs_modulus_Pa * modulus_scale, nu = solid.poisson_ratio;
  DemContactLaw law;
  law.effective_modulus_Pa = hertz::effective_modulus_Pa(E, nu, E, nu);  // like spheres
  law.effective_shear_modulus_Pa = hertz::effective_shear_modulus_Pa(E, nu, E, nu);
  law.wall_effective_modulus_Pa = law.effective_modulus_Pa;  // a wall of the same solid
  law.friction = solid.friction_coefficient;
  law.damping_coefficient = damping_for_restitution(restitution);
  law.density_kg_per_m3 = solid.density_kg_per_m3;
  return law;
}

PairForce pair_force(const PairKinematics& k, const DemContactLaw& law, double dt_s, Vec3& shear_m) {
  PairForce out;
  if (k.overlap_m <= 0.0) {
    shear_m = {0.0, 0.0, 0.0};
    return out;
  }
  const Vec3& n = k.normal;
  const hertz::NormalContact hz = hertz::normal_contact(k.overlap_m, k.effective_radius_m, law.effective_modulus_Pa);
  out.elastic_normal_N = hz.force_N;
  const double kn = hz.stiffness_N_per_m;
  const double vn = dot(k.relative_velocity_m_per_s, n);  // > 0: approaching
  out.normal_N =
      std::max(0.0, out.elastic_normal_N + law.damping_coefficient * std::sqrt(k.effective_mass_kg * kn) * vn);

  const Vec3 vt = k.relative_velocity_m_per_s - vn * n;
  shear_m = shear_m - dot(shear_m, n) * n + dt_s * vt;  // keep the spring in the current tangent plane
  const double kt = hertz::tangential_stiffness_N_per_m(hz.contact_radius_m, law.effective_shear_modulus_Pa);
  const double spring = kt * norm(shear_m);
  const double limit = law.friction * out.normal_N;
  if (spring > limit) {
    if (spring > 0.0) shear_m = (limit / spring) * shear_m;
    out.tangential_N = -kt * shear_m;
    out.sliding = true;
  } else {
    out.tangential_N = -kt * shear_m - law.damping_coefficient * std::sqrt(k.effective_mass_kg * kt) * vt;
    const double t = norm(out.tangential_N);
    if (t > limit && t > 0.0) out.tangential_N = (limit / t) * out.tangential_N;
  }
  out.force_on_i_N = -out.normal_N * n + out.tangential_N;
  return out;
}

}  // namespace tpdnet::dem
