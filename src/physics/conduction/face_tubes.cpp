// The flux-tube integral over a radical face (conduction_formulas.hpp): Gauss-Legendre in ln(rho) on
// pieces between the integrand's kinks (the shadows' rims, the spheres' intersection circle, the edges'
// and vertices' distances from the foot), each piece at most one e-fold long and mapped flat at both ends
// (where the integrand may end in a square root: a sphere's rim, an edge's distance); the same points kept
// per pair for repeated queries (face_tube_nodes.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "tpdnet/physics/conduction_formulas.hpp"

namespace tpdnet::conduction {

namespace {

// 6-point Gauss-Legendre on [-1, 1].
constexpr std::array<double, 6> gl_x{-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                                     0.2386191860831969,  0.6612093864662645,  0.9324695142031521};
constexpr std::array<double, 6> gl_w{0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                                     0.4679139345726910, 0.3607615730481386, 0.1713244923791704};

// The kinks of the face's angle function: its edges' and vertices' distances from the foot.
void add_face_kinks(const FaceShape& face, std::vector<double>& points) {
  for (const FaceEdge& e : face.edges) {
    points.push_back(e.distance_m);
    points.push_back(e.distance_m / std::cos(e.angle_first_rad));
    points.push_back(e.distance_m / std::cos(e.angle_second_rad));
  }
}

// The pieces of [lo, hi] between the kinks (sorted), kinks closer than 1e-12 relative merged.
std::vector<double> pieces_of_sorted(double lo, double hi, const std::vector<double>& sorted_kinks) {
  std::vector<double> out{lo};
  for (double k : sorted_kinks)
    if (k > out.back() * (1.0 + 1e-12) && k < hi * (1.0 - 1e-12)) out.push_back(k);
  out.push_back(hi);
  return out;
}

std::vector<double> pieces(double lo, double hi, std::vector<double> kinks) {
  std::sort(kinks.begin(), kinks.end());
  return pieces_of_sorted(lo, hi, kinks);
}

// The kinks of the tubes' integrand over a face: the spheres' rims and intersection circle, the shadows' rim
// `top`, where the spreading length meets each column, the face's own (sorted).
std::vector<double> tube_kinks(const FaceShape& face, double Ri, double Rj, double d, double top, double spreading) {
  std::vector<double> kinks{Ri, Rj, overlap_circle_radius_m(Ri, Rj, d), top};
  if (spreading > 0.0)  // where the spreading length meets each column (equal spheres: R / sqrt(1 + c^2))
    for (double R : {Ri, Rj}) kinks.push_back(R / std::sqrt(1.0 + spreading * spreading));
  add_face_kinks(face, kinks);
  std::sort(kinks.begin(), kinks.end());
  return kinks;
}

// The tubes' points on one piece [from, to]: Gauss-Legendre in ln(rho) on e-folds, ln rho = s0 + h (m +
// phi(t)), phi = 3t^2 - 2t^3 flat at both ends, so the square-root ends of the integrand (a sphere's rim, an
// edge's distance) become smooth in t. visit(rho, weight) in order; weight holds rho^2 and the face's angle.
// How many Gauss pieces of at most an e-fold [from, to] takes.
int efold_pieces(double s0, double s1) { return std::max(1, static_cast<int>(std::ceil(s1 - s0))); }

template <class Visit>
void piece_points(const FaceShape& face, double from, double to, Visit&& visit) {
  const double s0 = std::log(from), s1 = std::log(to);
  const int n = efold_pieces(s0, s1);
  const double h = (s1 - s0) / n;
  for (int m = 0; m < n; ++m) {
    for (std::size_t q = 0; q < gl_x.size(); ++q) {
      const double t = 0.5 * (1.0 + gl_x[q]);
      const double rho = std::exp(s0 + h * (m + t * t * (3.0 - 2.0 * t)));
      visit(rho, gl_w[q] * 0.5 * h * 6.0 * t * (1.0 - t) * rho * rho * face_angle_inside_rad(face, rho));
    }
  }
}

// The spheres' half-chords normal to the face at rho from the foot (0 outside a sphere's shadow).
std::pair<double, double> half_chords_m(double Ri, double Rj, double rho) {
  return {rho < Ri ? std::sqrt(Ri * Ri - rho * rho) : 0.0, rho < Rj ? std::sqrt(Rj * Rj - rho * rho) : 0.0};
}

std::size_t piece_point_count(double from, double to) {
  return gl_x.size() * static_cast<std::size_t>(efold_pieces(std::log(from), std::log(to)));
}

// Where b's pieces are the nodes': from b's piece `from` on they are the nodes' pieces `node_piece`,
// node_piece + 1, ... (the same ends, so the same points). All of them when b starts at an end of the nodes'
// (a pair apart, or a contact's tubes without their spot: the lower end of the geometry alone); else from the
// second (a spot's or a bridge's lower end; the first piece is integrated afresh); none when b's later ends
// are not the nodes' (kinks merged differently at the query's own ends).
struct KeptRun {
  std::size_t from = 0;
  std::size_t node_piece = 0;
};
std::optional<KeptRun> kept_pieces(const FaceTubeNodes& nodes, const std::vector<double>& b) {
  const std::vector<double>& e = nodes.ends_m;
  for (std::size_t from : {std::size_t{0}, std::size_t{1}}) {
    if (b.size() < from + 2) return std::nullopt;  // nothing left to read
    const auto at = std::lower_bound(e.begin(), e.end(), b[from]);
    if (at == e.end() || *at != b[from]) continue;
    const auto i = static_cast<std::size_t>(at - e.begin());
    if (i + (b.size() - 1 - from) >= e.size()) continue;
    bool same = true;
    for (std::size_t p = from + 1; p < b.size() && same; ++p) same = e[i + p - from] == b[p];
    if (same) return KeptRun{from, i};
  }
  return std::nullopt;
}

// The tubes' lower end: below it the excess's share is under 1e-6. Near the axis a tube's resistance is at
// least its gap w0 (in fluid lengths; the solids and the gas's jump only add to it) and the gap opens as
// rho^2/(2 R_h), so the excess times rho^2 rises from 0 over rho_c >= sqrt(2 R_h w0): the end 1e-3 of that
// (and 1e-6 of the top) is below 1e-3 of the true rho_c for any gas and solid, and depends on the geometry
// (and r_lo) alone, so the kept points serve every query.
double tube_lower_end_m(double Ri, double Rj, double d, double r_lo, double top) {
  const double si0 = std::sqrt(std::max(0.0, Ri * Ri - r_lo * r_lo)),
               sj0 = std::sqrt(std::max(0.0, Rj * Rj - r_lo * r_lo));
  const double rho_c = std::sqrt(2.0 * std::abs(d - si0 - sj0) / (1.0 / Ri + 1.0 / Rj));
  return std::max({r_lo, 1e-3 * rho_c, 1e-6 * top});
}

// How far the solid's spreading length replaces its column: w = (1 - k_f/k)^2, 0 at k = k_f (no spreading in
// a uniform medium), 1 for k >> k_f (conduction_formulas.hpp).
double spreading_weight(double fluid_over_solid) {
  const double w = std::max(0.0, 1.0 - fluid_over_solid);
  return w * w;
}

// The face's area within r (exact where the circle is inside the face).
double area_within_m2(const FaceShape& face, double r) {
  if (!(r > 0.0)) return 0.0;
  if (r <= face.nearest_m) return 0.5 * face.angle_near_rad * r * r;  // pi r^2, or 0 for a foot outside
  std::vector<double> kinks;
  add_face_kinks(face, kinks);
  const std::vector<double> b = pieces(0.0, r, kinks);
  double area = 0.0;
  for (std::size_t p = 0; p + 1 < b.size(); ++p) {
    const double mid = 0.5 * (b[p] + b[p + 1]), half = 0.5 * (b[p + 1] - b[p]);
    for (std::size_t q = 0; q < gl_x.size(); ++q) {
      const double rho = mid + half * gl_x[q];
      area += gl_w[q] * half * rho * face_angle_inside_rad(face, rho);
    }
  }
  return area;
}

}  // namespace

double face_prism_solid_m3(const FaceShape& face, double Ri, double Rj, double d) {
  const double top = std::min(Ri, face.far_m);
  if (!(top > 0.0)) return 0.0;
  // In u = sqrt(R_i^2 - rho^2) (rho d rho = -u du) the shadow's rim is no longer a square-root end point.
  std::vector<double> kinks{Rj, overlap_circle_radius_m(Ri, Rj, d)};
  add_face_kinks(face, kinks);
  std::vector<double> u_kinks;
  for (double k : kinks)
    if (k > 0.0 && k < top) u_kinks.push_back(std::sqrt(Ri * Ri - k * k));
  const std::vector<double> b = pieces(std::sqrt(std::max(0.0, Ri * Ri - top * top)), Ri, u_kinks);
  double volume = 0.0;
  for (std::size_t p = 0; p + 1 < b.size(); ++p) {
    const double mid = 0.5 * (b[p] + b[p + 1]), half = 0.5 * (b[p + 1] - b[p]);
    for (std::size_t q = 0; q < gl_x.size(); ++q) {
      const double u = mid + half * gl_x[q];
      const double rho = std::sqrt(std::max(0.0, Ri * Ri - u * u));
      const double sj = rho < Rj ? std::sqrt(Rj * Rj - rho * rho) : 0.0;
      const double Li = u + sj > d ? d - sj : u;
      volume += gl_w[q] * half * u * Li * face_angle_inside_rad(face, rho);
    }
  }
  return volume;
}

FaceTubeNodes face_tube_nodes(const FaceShape& face, double Ri, double Rj, double d, double spreading) {
  FaceTubeNodes out;
  out.radius_i_m = Ri;
  out.radius_j_m = Rj;
  out.distance_m = d;
  out.spreading = spreading;
  if (!(face.far_m > 0.0)) return out;
  const double top = std::min(std::max(Ri, Rj), face.far_m);
  out.kinks_m = tube_kinks(face, Ri, Rj, d, top, spreading);
  // From the lower end of the tubes without a spot or a cap to the face's far end.
  const double lo = tube_lower_end_m(Ri, Rj, d, 0.0, top);
  if (!(face.far_m > lo)) return out;
  out.ends_m = pieces_of_sorted(lo, face.far_m, out.kinks_m);
  std::size_t points = 0;
  for (std::size_t p = 0; p + 1 < out.ends_m.size(); ++p) points += piece_point_count(out.ends_m[p], out.ends_m[p + 1]);
  out.rho_m.reserve(points);
  out.weight_m2.reserve(points);
  out.first_point.reserve(out.ends_m.size());
  for (std::size_t p = 0; p + 1 < out.ends_m.size(); ++p) {
    out.first_point.push_back(static_cast<std::uint32_t>(out.rho_m.size()));
    piece_points(face, out.ends_m[p], out.ends_m[p + 1], [&](double rho, double weight) {
      out.rho_m.push_back(rho);
      out.weight_m2.push_back(weight);
    });
  }
  out.first_point.push_back(static_cast<std::uint32_t>(out.rho_m.size()));
  return out;
}

std::size_t FaceTubeNodes::bytes() const {
  return sizeof(*this) +
         sizeof(double) * (kinks_m.capacity() + ends_m.capacity() + rho_m.capacity() + weight_m2.capacity()) +
         sizeof(std::uint32_t) * first_point.capacity();
}

FaceTubes face_tubes_W_per_K(const FaceShape& face, double Ri, double Rj, double d, double r_lo, double ki, double kj,
                             double kf, double M, double spreading, double spot_m, const FaceTubeNodes* nodes,
                             FaceTubeColumns* columns) {
  FaceTubes out;
  const double g_inf = kf / (d + M);
  const double top = std::min(std::max(Ri, Rj), face.far_m);
  // With a contact spot the shadow of its field reaches the face's edge (the excess itself ends at top).
  const double end = spot_m > 0.0 ? face.far_m : top;
  const double lo = tube_lower_end_m(Ri, Rj, d, r_lo, top);
  const bool own_nodes = nodes && !nodes->empty() && nodes->radius_i_m == Ri && nodes->radius_j_m == Rj &&
                         nodes->distance_m == d && nodes->spreading == spreading;
  // The ends' pieces and areas: kept from the last query with these ends (columns with the pair's own points),
  // else made now (and kept).
  FaceTubeColumns::Ends made;
  FaceTubeColumns::Ends* ends = &made;
  if (columns && own_nodes) {
    ends = &columns->ends[spot_m > 0.0 ? 1 : 0];
    if (ends->lower_m != lo || ends->end_m != end || ends->r_lo_m != r_lo) ends->lower_m = -1.0;
  }
  if (ends->lower_m < 0.0) {
    ends->area_within_r_lo_m2 = area_within_m2(face, r_lo);
    ends->pieces_m.clear();
    ends->kept = false;
    if (end > lo) {
      ends->area_within_lower_m2 = top < face.far_m ? area_within_m2(face, lo) : 0.0;
      ends->pieces_m =
          pieces_of_sorted(lo, end, own_nodes ? nodes->kinks_m : tube_kinks(face, Ri, Rj, d, top, spreading));
      if (own_nodes)
        if (const std::optional<KeptRun> run = kept_pieces(*nodes, ends->pieces_m)) {
          ends->kept = true;
          ends->from = run->from;
          ends->node_piece = run->node_piece;
          ends->point_from = nodes->first_point[run->node_piece];
          ends->point_to = nodes->first_point[run->node_piece + (ends->pieces_m.size() - 1 - run->from)];
        }
    }
    ends->lower_m = lo;
    ends->end_m = end;
    ends->r_lo_m = r_lo;
  }
  out.uniform_W_per_K = g_inf * std::max(0.0, face.area_m2 - ends->area_within_r_lo_m2);
  const double ki_share = kf + face.solid_share_i * (ki - kf), kj_share = kf + face.solid_share_j * (kj - kf);
  if (!(end > lo)) {
    out.outside_shadows_m2 = std::max(0.0, face.area_m2 - area_within_m2(face, std::max(Ri, Rj)));
    return out;
  }
  // Per point one division (the tube's conductance): the conductivities' reciprocals once per face.
  const double wi = spreading_weight(kf / ki_share), wj = spreading_weight(kf / kj_share);
  const double per_ki = 1.0 / ki_share, per_kj = 1.0 / kj_share, per_kf = 1.0 / kf;
  // A tube's resistance per unit area without the gas's jump, and whether the solid spreads in it.
  auto column = [&](double rho) {
    const auto [si, sj] = half_chords_m(Ri, Rj, rho);
    double Li = si, Lj = sj, Lf = d - si - sj;
    if (Lf < 0.0) Li = d - sj, Lj = d - si, Lf = -Lf;  // the lens of overlapping spheres is fluid
    // Each side's solid: its spreading length e = min(L, spreading rho) at the solid's conductivity, the rest
    // of the column at the fluid's (so that k = k_f still gives the column).
    const double ei = spreading > 0.0 ? std::min(Li, spreading * rho) : Li;
    const double ej = spreading > 0.0 ? std::min(Lj, spreading * rho) : Lj;
    const double ri = (Li - wi * (Li - ei)) * per_ki, rj = (Lj - wj * (Lj - ej)) * per_kj;
    return std::pair{ri + rj + Lf * per_kf, ei < Li || ej < Lj};
  };
  // The spot's share of the surface temperature at rho (an isothermal disc on a half-space: (2/pi) asin(a/rho)).
  auto spot_field = [&](double rho) { return rho > spot_m ? std::asin(spot_m / rho) / (0.5 * std::numbers::pi) : 1.0; };
  double sum = 0.0, near = 0.0, within = 0.0;  // the excess, its spreading part; the area between lo and top
  double shadow_uniform = 0.0, shadow_excess = 0.0;
  // One tube inside the shadows: its conductance with the jump less the uniform fluid's; f is the spot's share.
  const double jump = M * per_kf;
  // One tube given its conductance per unit area g_tube = 1 / (resistance + jump).
  auto add_tube_of = [&](double weight, double g_tube, bool spreads, double f) {
    const double g = g_tube - g_inf;
    sum += weight * g;
    if (spreads) near += weight * g;
    within += weight;
    if (spot_m > 0.0) {
      shadow_uniform += weight * g_inf * f;
      shadow_excess += weight * g * f;
    }
  };
  auto add_tube = [&](double weight, double resistance, bool spreads, double f) {
    add_tube_of(weight, 1.0 / (resistance + jump), spreads, f);
  };
  auto visit = [&](double rho, double weight) {
    if (rho > top) {  // beyond the shadows: uniform fluid, only the spot's field to count
      shadow_uniform += weight * g_inf * spot_field(rho);
      return;
    }
    const auto [resistance, spreads] = column(rho);
    add_tube(weight, resistance, spreads, spot_m > 0.0 ? spot_field(rho) : 0.0);
  };
  const std::vector<double>& b = ends->pieces_m;
  const std::optional<KeptRun> cached =
      ends->kept ? std::optional<KeptRun>(KeptRun{ends->from, ends->node_piece}) : std::nullopt;
  // The kept points' columns for these solids and this spot, made now unless the last query's were for them;
  // and, when the query's first piece is its own (from a spot or a bridge's cap), that piece's points with
  // their columns, made now unless the last query's piece had the same ends.
  FaceTubeColumns* const kept = cached ? columns : nullptr;
  const bool own_first = cached && cached->from == 1;
  // The kept points' resistances for these solids (negative where the solid spreads, infinite beyond the
  // shadows' rim, where the fluid is uniform); their weights are set when the points are.
  auto set_resistances = [&](const std::vector<double>& rho, std::vector<FaceTubeColumns::KeptPoint>& points) {
    for (std::size_t k = 0; k < rho.size(); ++k) {
      if (rho[k] > top) {
        points[k].resistance_m2K_per_W = std::numeric_limits<double>::infinity();
      } else {
        const auto [r, spreads] = column(rho[k]);
        points[k].resistance_m2K_per_W = spreads ? -r : r;
      }
    }
  };
  if (kept) {
    const std::size_t n = nodes->rho_m.size();
    const bool new_solids = kept->solid_i_W_per_mK != ki_share || kept->solid_j_W_per_mK != kj_share ||
                            kept->fluid_W_per_mK != kf || kept->points.size() != n;
    if (new_solids) {
      if (kept->points.size() != n) {
        kept->points.resize(n);
        for (std::size_t k = 0; k < n; ++k) kept->points[k].weight_m2 = nodes->weight_m2[k];
      }
      set_resistances(nodes->rho_m, kept->points);
      kept->solid_i_W_per_mK = ki_share;
      kept->solid_j_W_per_mK = kj_share;
      kept->fluid_W_per_mK = kf;
      if (!own_first) kept->first_from_m = -1.0;  // a kept first piece's columns are for the old solids
    }
    if (spot_m > 0.0 && (kept->spot_m != spot_m || kept->spot_share.size() != n)) {
      kept->spot_share.resize(n);
      for (std::size_t k = 0; k < n; ++k) kept->spot_share[k] = spot_field(nodes->rho_m[k]);
      kept->spot_m = spot_m;
    }
    if (own_first && (kept->first_from_m != b[0] || kept->first_to_m != b[1])) {
      kept->first_rho_m.clear();
      kept->first_points.clear();
      piece_points(face, b[0], b[1], [&](double rho, double weight) {
        kept->first_rho_m.push_back(rho);
        kept->first_points.push_back({weight, 0.0});
      });
      set_resistances(kept->first_rho_m, kept->first_points);
      kept->first_from_m = b[0];
      kept->first_to_m = b[1];
      kept->first_spot_m = -1.0;
    } else if (own_first && new_solids) {  // the same points, the new solids' columns
      set_resistances(kept->first_rho_m, kept->first_points);
    }
    if (own_first && spot_m > 0.0 && kept->first_spot_m != spot_m) {
      kept->first_spot_share.resize(kept->first_rho_m.size());
      for (std::size_t k = 0; k < kept->first_rho_m.size(); ++k)
        kept->first_spot_share[k] = spot_field(kept->first_rho_m[k]);
      kept->first_spot_m = spot_m;
    }
  }
  // Kept points, a block at a time: the divisions apart from the sums, so that they vectorize (the same
  // quotients, so the same sums, as one at a time). Beyond the shadows without a spot the spot's field is 0:
  // nothing to add.
  constexpr std::size_t block = 64;
  double g_block[block];
  auto add_kept_range = [&](const FaceTubeColumns::KeptPoint* points, const double* share, std::size_t n) {
    for (std::size_t start = 0; start < n; start += block) {
      const std::size_t count = std::min(block, n - start);
      const FaceTubeColumns::KeptPoint* q = points + start;
      for (std::size_t k = 0; k < count; ++k) g_block[k] = 1.0 / (std::abs(q[k].resistance_m2K_per_W) + jump);
      const double* f = share ? share + start : nullptr;
      for (std::size_t k = 0; k < count; ++k) {
        const double w = q[k].weight_m2;
        if (q[k].resistance_m2K_per_W == std::numeric_limits<double>::infinity()) {
          if (f) shadow_uniform += w * g_inf * f[k];
        } else {
          add_tube_of(w, g_block[k], q[k].resistance_m2K_per_W < 0.0, f ? f[k] : 0.0);
        }
      }
    }
  };
  for (std::size_t p = 0; p + 1 < b.size(); ++p) {
    if (kept && own_first && p == 0) {
      add_kept_range(kept->first_points.data(), spot_m > 0.0 ? kept->first_spot_share.data() : nullptr,
                     kept->first_points.size());
    } else if (cached && p >= cached->from) {
      if (!kept) {
        const std::size_t piece = cached->node_piece + p - cached->from;
        for (std::uint32_t k = nodes->first_point[piece]; k < nodes->first_point[piece + 1]; ++k)
          visit(nodes->rho_m[k], nodes->weight_m2[k]);
        continue;
      }
      // The kept pieces from here on are consecutive: their points are one range.
      add_kept_range(kept->points.data() + ends->point_from,
                     spot_m > 0.0 ? kept->spot_share.data() + ends->point_from : nullptr,
                     ends->point_to - ends->point_from);
      break;
    } else {
      piece_points(face, b[p], b[p + 1], visit);
    }
  }
  out.excess_W_per_K = sum;
  out.spreading_excess_W_per_K = near;
  out.spot_shadow_uniform_W_per_K = shadow_uniform;
  out.spot_shadow_excess_W_per_K = shadow_excess;
  // top is the shadows' rim unless the face ends inside it (then nothing lies outside).
  if (top < face.far_m) out.outside_shadows_m2 = std::max(0.0, face.area_m2 - ends->area_within_lower_m2 - within);
  return out;
}

}  // namespace tpdnet::conduction

namespace tpdnet::conduction {

// Least squares (relative k_eff error) at each contrast over the eighteen unit cells of
// scripts/calibrate-radical-face.py (sc c = 0.1, 0.3, 0.45, 0.52; bcc 0.1, 0.3, 0.5, 0.66; fcc 0.1, 0.3, 0.5,
// 0.7; each lattice also at gaps of 1% and 0.1% of the radius) and its three periodic random beds (loose, dense,
// polydisperse; weighted as much as the cells together) against tpdnet resolve, inside the Hashin-Shtrikman
// bounds from k_s/k_f = 3: data/calibration/radical_face_fit.csv (test_face_model checks that this table is that
// file). Between the nodes linear in the Clausius-Mossotti factor beta = (alpha - 1)/(alpha + 2), the variable in
// which a dilute array's k_eff is linear (Maxwell), so the factor saturates with k_eff at high contrast (linear in
// ln alpha instead left dilute sc cells up to 0.53% under the Hashin-Shtrikman lower bound at the never-fitted
// k_s/k_f = 30); (1, 0, 0) at alpha <= 1, the last node beyond 1e4.
SpreadingFactor radical_face_spreading_factor(double alpha) {
  struct Node {
    double alpha, base, per_outside_share, per_outside_share_squared;
  };
  constexpr std::array<Node, 7> nodes{{{1.0, 1.0, 0.0, 0.0},
                                       {1.5, 1.0109, 0.1969, -0.2200},
                                       {3.0, 1.0247, 0.3791, -0.0464},
                                       {10.0, 1.0293, 0.4639, 0.3939},
                                       {100.0, 1.0080, 0.2012, 1.2041},
                                       {1e3, 1.0155, 0.0741, 1.4956},
                                       {1e4, 1.0174, 0.0661, 1.5093}}};
  auto factor = [](const Node& n) { return SpreadingFactor{n.base, n.per_outside_share, n.per_outside_share_squared}; };
  if (!(alpha > nodes.front().alpha)) return factor(nodes.front());
  for (std::size_t k = 1; k < nodes.size(); ++k)
    if (alpha <= nodes[k].alpha) {
      const Node &a = nodes[k - 1], &b = nodes[k];
      auto beta = [](double x) { return (x - 1.0) / (x + 2.0); };
      const double t = (beta(alpha) - beta(a.alpha)) / (beta(b.alpha) - beta(a.alpha));
      return {a.base + t * (b.base - a.base), a.per_outside_share + t * (b.per_outside_share - a.per_outside_share),
              a.per_outside_share_squared + t * (b.per_outside_share_squared - a.per_outside_share_squared)};
    }
  return factor(nodes.back());
}

double contact_with_spheres_W_per_K(double spot_W_per_K, double Ri, double Rj, double ki, double kj) {
  if (!(spot_W_per_K > 0.0)) return 0.0;
  return 1.0 / (1.0 / spot_W_per_K + 0.5 / (ki * Ri) + 0.5 / (kj * Rj));
}

}  // namespace tpdnet::conduction
