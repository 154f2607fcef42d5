// Richardson extrapolation of a grid-converging value from three (or two) resolutions, with the
// observed order of convergence and an error estimate of the extrapolated value (Roache's grid
// convergence index), and a verdict on whether the levels are in the asymptotic range at all.
#pragma once

#include <string>
#include <vector>

namespace tpdnet::resolve {

struct Extrapolation {
  double value = 0.0;           // the extrapolated value (the finest level's when the levels are not asymptotic)
  double error_estimate = 0.0;  // asymptotic: the safety factor times |extrapolated - finest|; otherwise a
                                // guess from the last differences that bounds nothing (the note says so)
  double observed_order = 0.0;  // p solved from the last three levels, unclamped (0 when none: two levels
                                // use `assumed_order`, reported here)
  bool monotone = false;        // the differences between the levels keep their sign and shrink
  bool asymptotic = false;      // monotone with an observed order in [min_order, max_order]: the estimate
                                // is Roache's GCI; false for two levels (nothing to check) and one
  std::string note;             // how it was obtained
  std::string not_asymptotic;   // why the levels are not asymptotic (three or more levels), empty when they are
};

// Outside this range of observed orders the levels are taken as not yet asymptotic (the scheme is second
// order where the fields are smooth and about first where a neck, a thin gap or a staircase surface limits
// it); so are levels whose extrapolation reaches further beyond the finest than the three levels span (an
// order well under 1). An order above the scheme's second (with a tenth for noise) is a staircase's uneven
// convergence, not the asymptotic range: on concentric spheres with a temperature jump, observed orders 2.41
// and 3.75 gave extrapolations that missed the exact value by 1.8 and 8 times their estimates.
inline constexpr double min_asymptotic_order = 0.5;
inline constexpr double max_asymptotic_order = 2.2;
// Roache's safety factors (Verification and Validation in Computational Science and Engineering, 1998):
// 1.25 with an observed order from three grids, 3 with an assumed order from two.
inline constexpr double safety_factor_three_levels = 1.25;
inline constexpr double safety_factor_two_levels = 3.0;

// `values[l]` on grids of representative spacing `spacings[l]` (coarsest first, decreasing; for a grid of N
// cells over a fixed domain h ~ N^(-1/3)). With three or more levels the last three give p from
// (v1 - v0) / (v2 - v1) = (h0^p - h1^p) / (h1^p - h2^p) (any ratios); with two, `assumed_order`; with one,
// the value and an unknown (infinite) error estimate.
Extrapolation richardson(const std::vector<double>& values, const std::vector<double>& spacings,
                         double assumed_order = 1.0);

}  // namespace tpdnet::resolve
