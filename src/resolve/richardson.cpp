// Richardson extrapolation from successive grid levels (see richardson.hpp).
#include "tpdnet/resolve/richardson.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tpdnet/base/error.hpp"

namespace tpdnet::resolve {

Extrapolation richardson(const std::vector<double>& values, double ratio, double assumed_order) {
  if (values.empty()) throw InternalError("richardson", "no levels");
  if (!(ratio > 1.0)) throw InternalError("richardson", "the refinement ratio must exceed 1");
  Extrapolation out;
  const std::size_t n = values.size();
  const double finest = values[n - 1];
  out.value = finest;
  if (n == 1) {
    out.error_estimate = std::numeric_limits<double>::infinity();
    out.note = "one level: no error estimate";
    return out;
  }
  double p = assumed_order;
  if (n >= 3) {
    const double d1 = values[n - 2] - values[n - 3], d2 = values[n - 1] - values[n - 2];
    out.monotone = d1 * d2 > 0.0 && std::abs(d2) < std::abs(d1);
    if (d2 == 0.0) {
      out.observed_order = 0.0;
      out.error_estimate = std::abs(d1);
      out.monotone = false;
      out.note = "the last two levels agree exactly: the finest value, the earlier difference as the error";
      return out;
    }
    if (!out.monotone) {
      // Not in the asymptotic range: no extrapolation; the largest recent change bounds the error.
      out.error_estimate = std::max(std::abs(d1), std::abs(d2));
      out.note =
          "the levels do not converge monotonically: the finest value, the larger of the last two "
          "differences as the error";
      return out;
    }
    p = std::clamp(std::log(d1 / d2) / std::log(ratio), 0.5, 4.0);
    out.observed_order = p;
    out.note = "three-level Richardson, observed order";
  } else {
    out.observed_order = p;
    out.note = "two-level Richardson, assumed order";
  }
  const double d = values[n - 1] - values[n - 2];
  const double correction = d / (std::pow(ratio, p) - 1.0);
  out.value = finest + correction;
  out.error_estimate = std::abs(correction);
  return out;
}

}  // namespace tpdnet::resolve
