// Correlations for the effective conductivity of packed beds.
#include "tpdnet/physics/correlations.hpp"

#include <cmath>
#include <numbers>

namespace tpdnet::correlations {

double hashin_shtrikman_lower_W_per_mK(double k_s, double k_f, double e) {
  if (k_f <= 0.0) return 0.0;
  if (k_s == k_f) return k_s;
  return k_f + (1.0 - e) / (1.0 / (k_s - k_f) + e / (3.0 * k_f));
}

double hashin_shtrikman_upper_W_per_mK(double k_s, double k_f, double e) {
  if (k_s == k_f) return k_s;
  return k_s + e / (1.0 / (k_f - k_s) + (1.0 - e) / (3.0 * k_s));
}

double zbs_W_per_mK(const ZbsInputs& in) {
  const double e = in.porosity;
  const double root = std::sqrt(1.0 - e);
  if (in.fluid_W_per_mK <= 0.0) return root * in.flattening * in.solid_W_per_mK;  // vacuum: k_G -> 0 limit
  const double kG = 1.0 / (1.0 + in.smoluchowski_length_m / in.particle_diameter_m);
  // A gas so rarefied that k_G underflows conducts nothing: the vacuum limit, which the formula tends to
  // as k_G -> 0 (the fluid term and k_c k_f both vanish) but cannot evaluate at k_G = 0 (1/k_G).
  if (!(kG > 0.0)) return root * in.flattening * in.solid_W_per_mK;
  const double kp = in.solid_W_per_mK / in.fluid_W_per_mK;
  const double B = in.shape_factor * std::pow((1.0 - e) / e, 10.0 / 9.0);
  const double N = (1.0 / kG) * (1.0 - B * kG / kp) - B * (1.0 / kG - 1.0);
  const double kc = 2.0 / N *
                    (B * (kp - 1.0) / (N * N * kG * kp) * std::log(kp / (B * (kG + (1.0 - kG) * kp))) -
                     (B + 1.0) / 2.0 - (B - 1.0) / (N * kG));
  const double bed = (1.0 - root) * e / (e - 1.0 + 1.0 / kG) + root * (in.flattening * kp + (1.0 - in.flattening) * kc);
  return bed * in.fluid_W_per_mK;
}

double smoluchowski_length_m(double a, double T, double P, double M, double k_g, double c_p) {
  constexpr double R = 8.314462618;
  if (P <= 0.0) return INFINITY;
  return 2.0 * (2.0 - a) / a * std::sqrt(2.0 * std::numbers::pi * R * T / M) * k_g / (P * (2.0 * c_p - R / M));
}

std::optional<double> hadley_W_per_mK(double k_s, double k_f, double e) {
  if (!(e >= 0.0 && e < hadley_max_porosity) || !(k_f > 0.0)) return std::nullopt;
  const double alpha = k_s / k_f, f0 = 0.8 + 0.1 * e;
  const double log_a0 = e < 0.0827  ? -4.898 * e
                        : e < 0.298 ? -0.405 - 3.154 * (e - 0.0827)
                                    : -1.084 - 6.778 * (e - 0.298);
  const double a0 = std::pow(10.0, log_a0);
  const double first = (1.0 - a0) * (e * f0 + alpha * (1.0 - e * f0)) / (1.0 - e * (1.0 - f0) + alpha * e * (1.0 - f0));
  const double second =
      a0 * (2.0 * alpha * alpha * (1.0 - e) + (1.0 + 2.0 * e) * alpha) / ((2.0 + e) * alpha + 1.0 - e);
  return k_f * (first + second);
}

double masamune_smith_delta(const MasamuneSmithInputs& in) {
  return in.vacuum_keff_W_per_mK / ((1.0 - in.alpha * in.porosity) * in.solid_W_per_mK);
}

double masamune_smith_W_per_mK(const MasamuneSmithInputs& in) {
  const double ae = in.alpha * in.porosity;
  const double delta = masamune_smith_delta(in);
  const double series =
      in.rarefied_gas_W_per_mK > 0.0
          ? 1.0 / (in.film_ratio / in.rarefied_gas_W_per_mK + (1.0 - in.film_ratio) / in.solid_W_per_mK)
          : 0.0;
  return ae * in.gas_W_per_mK + (1.0 - ae) * (1.0 - delta) * series + (1.0 - ae) * delta * in.solid_W_per_mK;
}

}  // namespace tpdnet::correlations
