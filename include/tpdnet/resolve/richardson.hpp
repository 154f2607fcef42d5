// Richardson extrapolation of a grid-converging value from three (or two) resolutions, with the
// observed order of convergence and an error estimate of the extrapolated value.
#pragma once

#include <string>
#include <vector>

namespace tpdnet::resolve {

struct Extrapolation {
  double value = 0.0;           // the extrapolated value (the finest level's when no order is observed)
  double error_estimate = 0.0;  // |extrapolated - finest|: covers the extrapolated value's error when the
                                // levels are in the asymptotic range (the correction is larger than what it leaves)
  double observed_order = 0.0;  // p from three levels; `assumed_order` from two; 0 when none
  bool monotone = false;        // the differences between the levels keep their sign and shrink
  std::string note;             // how it was obtained
};

// `values[l]` on grids of spacing h_l = h_0 / ratio^l (coarsest first, ratio > 1). With three or more
// levels the last three give p = ln((v1 - v0)/(v2 - v1)) / ln(ratio), clamped to [0.5, 4]; with two,
// `assumed_order` is used; with one, the value and an unknown (infinite) error estimate.
Extrapolation richardson(const std::vector<double>& values, double ratio, double assumed_order = 1.0);

}  // namespace tpdnet::resolve
