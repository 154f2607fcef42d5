// Richardson extrapolation from successive grid levels (see richardson.hpp).
#include "tpdnet/resolve/richardson.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/format.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet::resolve {

namespace {

// The p > 0 with (h0^p - h1^p) / (h1^p - h2^p) = q for h0 > h1 > h2 and q > 1, by bisection on ln p (the
// left side rises from ln(h0/h1) / ln(h1/h2) at p -> 0 without bound); NaN where no p > 0 solves it.
double observed_order(double q, double h0, double h1, double h2) {
  auto f = [&](double p) { return (std::pow(h0 / h2, p) - std::pow(h1 / h2, p)) / (std::pow(h1 / h2, p) - 1.0) - q; };
  double lo = 1e-6, hi = 30.0;
  if (!(f(lo) < 0.0) || !(f(hi) > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 200; ++k) {
    const double mid = std::sqrt(lo * hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

}  // namespace

Extrapolation richardson(const std::vector<double>& values, const std::vector<double>& spacings, double assumed_order) {
  if (values.empty()) throw InternalError("richardson", "no levels");
  if (spacings.size() != values.size()) throw InternalError("richardson", "one spacing per level");
  for (std::size_t l = 1; l < spacings.size(); ++l)
    if (!(spacings[l] < spacings[l - 1]) || !(spacings[l] > 0.0))
      throw InternalError("richardson", "the spacings must decrease and stay positive");
  Extrapolation out;
  const std::size_t n = values.size();
  const double finest = values[n - 1];
  out.value = finest;
  if (n == 1) {
    out.error_estimate = std::numeric_limits<double>::infinity();
    out.note = "one level: no error estimate";
    return out;
  }
  const double d2 = values[n - 1] - values[n - 2];
  const double h1 = spacings[n - 2], h2 = spacings[n - 1];
  if (n == 2) {
    out.observed_order = assumed_order;
    const double correction = d2 / (std::pow(h1 / h2, assumed_order) - 1.0);
    out.value = finest + correction;
    out.error_estimate = safety_factor_two_levels * std::abs(correction);
    out.note = "two-level Richardson, assumed order " + detail::format_number(assumed_order, "%g") +
               " (safety factor 3; nothing checks that the levels are asymptotic)";
    return out;
  }
  const double d1 = values[n - 2] - values[n - 3], h0 = spacings[n - 3];
  // Levels that agree to round-off (a uniform medium, whose linear field every grid holds exactly) have no
  // order to observe: their spread is the estimate.
  if (std::max(std::abs(d1), std::abs(d2)) <= 1e-12 * std::abs(finest)) {
    out.monotone = out.asymptotic = true;
    out.error_estimate = std::max(std::abs(d1), std::abs(d2));
    out.note = "the last three levels agree to round-off";
    return out;
  }
  const double spread = std::max(std::abs(d1), std::abs(d2));
  out.monotone = d1 * d2 > 0.0 && std::abs(d2) < std::abs(d1);
  const double p = out.monotone ? observed_order(d1 / d2, h0, h1, h2) : std::numeric_limits<double>::quiet_NaN();
  out.observed_order = std::isfinite(p) ? p : 0.0;
  const double correction = std::isfinite(p) ? d2 / (std::pow(h1 / h2, p) - 1.0) : 0.0;
  if (d1 * d2 <= 0.0)
    out.not_asymptotic = "the differences between the levels change sign";
  else if (!out.monotone)
    out.not_asymptotic = "the differences between the levels grow: they accelerate";
  else if (!(p >= min_asymptotic_order && p <= max_asymptotic_order))
    out.not_asymptotic = "the observed order " + (std::isfinite(p) ? detail::format_number(p, "%.3g") : "(none)") +
                         " lies outside [" + detail::format_number(min_asymptotic_order, "%g") + ", " +
                         detail::format_number(max_asymptotic_order, "%g") + "]";
  else if (std::abs(correction) > std::abs(d1 + d2))
    out.not_asymptotic = "the extrapolation (" + detail::format_number(correction, "%+.3g") +
                         ") reaches further than the levels span (" + detail::format_number(d1 + d2, "%+.3g") +
                         "; observed order " + detail::format_number(p, "%.3g") + ")";
  out.asymptotic = out.not_asymptotic.empty();
  if (!out.asymptotic) {
    // No extrapolation: three times the larger of the last two changes, which bounds nothing.
    out.error_estimate = safety_factor_two_levels * spread;
    out.note = "not asymptotic: the finest value, with 3 times the larger of the last two differences as a guess";
    return out;
  }
  out.value = finest + correction;
  out.error_estimate = safety_factor_three_levels * std::abs(correction);
  out.note = "three-level Richardson, observed order (safety factor 1.25)";
  return out;
}

}  // namespace tpdnet::resolve
