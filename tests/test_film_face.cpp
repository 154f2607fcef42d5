// The gas film across one grid face between two spheres (resolve/film_face, issue 37): the face's mean
// conductivity against a brute-force midpoint rule on a fine lateral grid (an independent quadrature of the same
// integrand), for films whose thinnest point lies at the face's corner, inside it, beside it and far from it,
// along and across the line of centres, with and without an excluded neck radius.
#include <gtest/gtest.h>

#include <cmath>

#include "resolve/discretize.hpp"
#include "resolve/film_face.hpp"

namespace tpdnet::test {
namespace {

using resolve::FilmFace;
using resolve::FilmPair;

resolve::SolidSphere sphere(double x, double y, double z, double r, double k) {
  resolve::SolidSphere s;
  s.centre_m = {x, y, z};
  s.radius_m = r;
  s.conductivity_W_per_mK = k;
  return s;
}

// The same mean by the midpoint rule on n x n lines.
double brute_force(const FilmFace& f, const FilmPair& p, const resolve::CentreLine& centre, double k_gas, int n) {
  const int a = f.axis, a1 = (a + 1) % 3, a2 = (a + 2) % 3;
  const double length = f.hi_m[a] - f.lo_m[a];
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = f.lo_m[a1] + (i + 0.5) / n * (f.hi_m[a1] - f.lo_m[a1]);
      const double v = f.lo_m[a2] + (j + 0.5) / n * (f.hi_m[a2] - f.lo_m[a2]);
      sum += length / resolve::film_line_resistance_m2K_per_W(f, p, centre, k_gas, u, v);
    }
  return sum / (static_cast<double>(n) * n);
}

struct Case {
  const char* what;
  Vec3 upper_centre;  // the lower sphere at the origin, radius 1 mm
  double upper_radius;
  Vec3 face_centre;  // the face's box: h x h laterally, h along the axis (z)
  double h;
  double excluded;
};

TEST(FilmFace, MatchesAFineMidpointRule) {
  const double r = 1e-3, k_s = 16.0, k_gas = 0.026, h = 1.25e-4;
  const double jumps = 2.0 * 1.25e-7 / k_gas;
  const double gap = 2e-7;
  const Case cases[] = {
      {"contact on the face's corner", {0, 0, 2 * r + gap}, r, {0.5 * h, 0.5 * h, r}, h, 0.0},
      {"contact inside the face", {0, 0, 2 * r + gap}, r, {0.2 * h, -0.3 * h, r}, h, 0.0},
      {"contact beside the face", {0, 0, 2 * r + gap}, r, {1.7 * h, 0.4 * h, r}, h, 0.0},
      {"contact far from the face", {0, 0, 2 * r + gap}, r, {2.6 * h, 0.5 * h, r}, h, 0.0},
      {"inclined pair, unequal radii", {0.9e-3, 0.4e-3, 1.55e-3}, 0.8e-3, {0.55e-3, 0.25e-3, 0.85e-3}, h, 0.0},
      {"overlapping pair, a neck excluded", {0, 0, 2 * r - 1e-6}, r, {0.3 * h, 0.1 * h, r}, h, 1.5e-5},
  };
  for (const Case& c : cases) {
    FilmFace face;
    face.axis = 2;
    for (int d = 0; d < 3; ++d) {
      face.lo_m[d] = c.face_centre[d] - 0.5 * c.h;
      face.hi_m[d] = c.face_centre[d] + 0.5 * c.h;
    }
    const FilmPair pair{sphere(0, 0, 0, r, k_s),
                        sphere(c.upper_centre[0], c.upper_centre[1], c.upper_centre[2], c.upper_radius, k_s),
                        c.excluded};
    // The centre line's resistance as the grid's line sampling gives it: its solid, its gas and two jumps.
    const double gas_c =
        resolve::film_gas_length_m(face, FilmPair{pair.lower, pair.upper, 0.0}, c.face_centre[0], c.face_centre[1]);
    const resolve::CentreLine centre =
        resolve::split_centre_line(face, pair, (c.h - gas_c) / k_s + gas_c / k_gas + jumps, k_gas);
    EXPECT_NEAR(centre.jumps_m2K_per_W / jumps, 1.0, 1e-9) << c.what;
    const double fast = resolve::film_face_conductivity_W_per_mK(face, pair, centre, k_gas);
    const double fine = brute_force(face, pair, centre, k_gas, 2000);
    EXPECT_NEAR(fast / fine, 1.0, 1e-3) << c.what << ": " << fast << " vs " << fine;
    // A uniform film (a flat gap) is the one-line value.
    EXPECT_GT(fast, 0.0) << c.what;
  }
}

TEST(FilmFace, AFlatGapIsItsOneLineValue) {
  // Two spheres so large that the gap across an h-wide face is flat: every line is the centre line.
  const double R = 1e3, k_s = 1.0, k_gas = 0.026, h = 1e-4, gap = 3e-6, jumps = 4e-6;
  FilmFace face;
  face.axis = 0;
  face.lo_m = {R - 0.5 * h, -0.5 * h, -0.5 * h};
  face.hi_m = {R + 0.5 * h, 0.5 * h, 0.5 * h};
  const FilmPair pair{sphere(0, 0, 0, R, k_s), sphere(2 * R + gap, 0, 0, R, k_s), 0.0};
  const double line = (h - gap) / k_s + gap / k_gas + jumps;
  const resolve::CentreLine centre = resolve::split_centre_line(face, pair, line, k_gas);
  EXPECT_NEAR(centre.solid_length_m / (h - gap), 1.0, 1e-6);
  EXPECT_NEAR(resolve::film_face_conductivity_W_per_mK(face, pair, centre, k_gas) / (h / line), 1.0, 1e-6);
}

TEST(FilmFace, AUniformMediumIsExactOnEveryLine) {
  // k_s = k_g without jumps: each line's resistance is its length over k, whatever its gap (a face of the
  // resolve at k_s = k_f stays the uniform medium's).
  const double r = 1e-3, k = 0.5, h = 1.25e-4;
  FilmFace face;
  face.axis = 2;
  face.lo_m = {0.1 * h, -0.4 * h, r - 0.5 * h};
  face.hi_m = {1.1 * h, 0.6 * h, r + 0.5 * h};
  const FilmPair pair{sphere(0, 0, 0, r, k), sphere(0.3e-3, -0.2e-3, 1.97e-3, 0.98e-3, k), 0.0};
  const double gas_c = resolve::film_gas_length_m(face, pair, 0.6 * h, 0.1 * h);
  const resolve::CentreLine centre = resolve::split_centre_line(face, pair, h / k, k);
  EXPECT_NEAR(centre.jumps_m2K_per_W * k / h, 0.0, 1e-12) << gas_c;
  EXPECT_NEAR(resolve::film_face_conductivity_W_per_mK(face, pair, centre, k) / k, 1.0, 1e-12);
}

TEST(FilmFace, ASolidLensIsNoFilm) {
  // Two overlapping spheres in a gas: with their lens cut to fluid (a bed's default) the faces across it take the
  // integrated film; with the lens solid (--overlap-contacts) no film runs through it, so every face keeps its
  // centre line. (Before, the films read the solid lens as gas: a steel DEM cell in air with --overlap-contacts
  // gave 0.345 W/(m K) at 16 cells per diameter against 0.451 with the centre lines.)
  resolve::Geometry g;
  g.spheres = {sphere(1e-3, 1e-3, 1e-3, 1e-3, 16.0), sphere(1e-3, 1e-3, 2.99e-3, 1e-3, 16.0)};
  g.fluid_conductivity_W_per_mK = 0.026;
  g.domain.lo = {-0.5e-3, -0.5e-3, -0.5e-3};
  g.domain.hi = {2.5e-3, 2.5e-3, 4.5e-3};
  g.axis = 2;
  g.mean_diameter_m = 2e-3;
  const resolve::Grid grid = resolve::make_grid(g, 12.0);
  auto faces_differ = [&](bool cut_lenses) {
    g.cut_overlap_lenses = cut_lenses;
    const resolve::Discretization films = resolve::discretize(g, grid, 1, true);
    const resolve::Discretization centre_lines = resolve::discretize(g, grid, 1, false);
    int differing = 0;
    for (std::size_t c = 0; c < grid.size(); ++c) differing += films.down[c] != centre_lines.down[c];
    return differing;
  };
  EXPECT_EQ(faces_differ(false), 0);
  EXPECT_GT(faces_differ(true), 0);
}

}  // namespace
}  // namespace tpdnet::test
