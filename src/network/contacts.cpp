// Touching and near pairs of a packing (by the spatial index) and their contact forces.
#include "tpdnet/network/contacts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "base/format.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/base/spatial_index.hpp"

namespace tpdnet {

namespace {

// Centre distance, by the minimum image along the packing's periodic axes.
double distance(const PeriodicBox& box, const Vec3& a, const Vec3& b) {
  const Vec3 d = box.displacement(a, b);
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

std::string num(double x) { return detail::format_number(x, "%g"); }

// The particles' centres and radii in arrays of their own (the searches visit them in cell order, not
// row order), and the largest radius.
struct PointArrays {
  std::vector<Vec3> centres;
  std::vector<double> radii;
  double r_max = 0.0;
};
PointArrays arrays_of(const std::vector<Particle>& ps) {
  PointArrays out;
  out.centres.reserve(ps.size());
  out.radii.reserve(ps.size());
  for (const auto& p : ps) {
    out.r_max = std::max(out.r_max, p.radius_m);
    out.centres.push_back(p.position_m);
    out.radii.push_back(p.radius_m);
  }
  return out;
}

// Centres a and b within `reach` ((r_a + r_b)(1 + tolerance)); d their distance when they are.
bool touching(const PeriodicBox& box, const Vec3& a, const Vec3& b, double reach, double& d) {
  const Vec3 v = box.displacement(a, b);
  const double d2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (!(d2 <= reach * reach)) return false;  // most candidates, without a square root
  d = std::sqrt(d2);
  return d <= reach;
}

}  // namespace

std::vector<Contact> find_touching_pairs(const Packing& packing, double relative_tolerance) {
  const auto& ps = packing.particles;
  std::vector<Contact> out;
  if (ps.size() < 2) return out;
  const PointArrays at = arrays_of(ps);
  // A cell at least as wide as the largest contact distance: touching pairs lie in adjacent cells.
  const CellGrid grid(at.centres, 2.0 * at.r_max * (1.0 + relative_tolerance), packing.box);
  grid.for_each_candidate_pair([&](int i, int j) {
    const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
    const double sum = at.radii[a] + at.radii[b];
    double d = 0.0;
    if (touching(packing.box, at.centres[a], at.centres[b], sum * (1.0 + relative_tolerance), d))
      out.push_back({i, j, d, sum - d, 0.0});
  });
  sort_by_pair(
      out, ps.size(), [](const Contact& c) { return c.i; }, [](const Contact& c) { return c.j; });
  return out;
}

std::vector<Contact> find_near_pairs(const Packing& packing, const std::vector<Contact>& contacts,
                                     const std::function<double(double, double)>& cutoff_gap_m) {
  const auto& ps = packing.particles;
  const std::size_t n = ps.size();
  std::vector<Contact> out;
  if (n < 2) return out;
  const PointArrays at = arrays_of(ps);
  const std::vector<Vec3>& centres = at.centres;
  const std::vector<double>& radii = at.radii;
  const double max_cutoff_m = cutoff_gap_m(at.r_max, at.r_max);
  if (!(max_cutoff_m > 0.0)) return out;
  // The contacts' partners of each particle (compressed rows), to leave the contacts out in O(1).
  std::vector<std::uint32_t> row(n + 1, 0), partner(2 * contacts.size());
  for (const auto& c : contacts) ++row[static_cast<std::size_t>(c.i) + 1], ++row[static_cast<std::size_t>(c.j) + 1];
  for (std::size_t i = 0; i < n; ++i) row[i + 1] += row[i];
  {
    std::vector<std::uint32_t> fill(row.begin(), row.end() - 1);
    for (const auto& c : contacts) {
      partner[fill[static_cast<std::size_t>(c.i)]++] = static_cast<std::uint32_t>(c.j);
      partner[fill[static_cast<std::size_t>(c.j)]++] = static_cast<std::uint32_t>(c.i);
    }
  }
  auto is_contact = [&](int i, int j) {
    for (std::uint32_t k = row[static_cast<std::size_t>(i)]; k < row[static_cast<std::size_t>(i) + 1]; ++k)
      if (partner[k] == static_cast<std::uint32_t>(j)) return true;
    return false;
  };
  const CellGrid grid(centres, 2.0 * at.r_max + max_cutoff_m, packing.box);
  grid.for_each_candidate_pair([&](int i, int j) {
    const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
    const Vec3 dv = packing.box.displacement(centres[a], centres[b]);
    const double dx = dv[0], dy = dv[1], dz = dv[2];
    const double reach = radii[a] + radii[b] + max_cutoff_m, d2 = dx * dx + dy * dy + dz * dz;
    if (!(d2 < reach * reach)) return;  // most candidates, without a square root
    const double d = std::sqrt(d2);
    const double gap = d - radii[a] - radii[b];
    if (!(gap > 0.0) || !(gap < cutoff_gap_m(radii[a], radii[b])) || is_contact(i, j)) return;
    out.push_back({i, j, d, -gap, 0.0});
  });
  sort_by_pair(
      out, n, [](const Contact& c) { return c.i; }, [](const Contact& c) { return c.j; });
  return out;
}

std::vector<Contact> find_touching_pairs_brute_force(const Packing& packing, double relative_tolerance) {
  std::vector<Contact> out;
  const auto& ps = packing.particles;
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = i + 1; j < ps.size(); ++j) {
      const double sum = ps[i].radius_m + ps[j].radius_m;
      double d = 0.0;
      if (touching(packing.box, ps[i].position_m, ps[j].position_m, sum * (1.0 + relative_tolerance), d))
        out.push_back({static_cast<int>(i), static_cast<int>(j), d, sum - d, 0.0});
    }
  return out;
}

void check_overlaps(const Packing& packing, const std::vector<Contact>& contacts, const std::vector<int>& input_row,
                    const std::string& where) {
  for (const Contact& c : contacts) {
    const double r = std::min(packing.particles[static_cast<std::size_t>(c.i)].radius_m,
                              packing.particles[static_cast<std::size_t>(c.j)].radius_m);
    if (!(c.overlap_m > max_overlap_ratio * r)) continue;
    auto row = [&](int i) { return input_row.empty() ? i : input_row[static_cast<std::size_t>(i)]; };
    throw Error(where, "particles " + std::to_string(row(c.i)) + " and " + std::to_string(row(c.j)) +
                           " (0-based input rows) overlap by " + num(c.overlap_m / r) +
                           " of the smaller radius, more than " + num(max_overlap_ratio) +
                           ": Hertz contacts and the seed's gap geometry hold for small overlaps only");
  }
}

std::vector<Contact> make_contacts(const Packing& packing, const std::vector<const Solid*>& solids,
                                   const ForceSource& forces, double relative_tolerance) {
  std::vector<Contact> contacts;
  const auto& ps = packing.particles;
  if (forces.file) {
    contacts.reserve(forces.file->size());
    for (std::size_t k = 0; k < forces.file->size(); ++k) {
      const ContactForce& cf = (*forces.file)[k];
      const int i = std::min(cf.i, cf.j), j = std::max(cf.i, cf.j);
      const double d = distance(packing.box, ps[i].position_m, ps[j].position_m);
      const double reach = ps[i].radius_m + ps[j].radius_m;
      if (d > reach * (1.0 + std::max(relative_tolerance, 1e-3))) {
        // Far apart: a pair across a periodic boundary the packing does not declare (BOX BOUNDS pp).
        const bool far = d > 4.0 * reach && !packing.box.any();
        throw Error(
            forces.file_name + (cf.line > 0 ? ":" + std::to_string(cf.line) : ": pair " + std::to_string(k + 1)),
            "particles " + std::to_string(i) + " and " + std::to_string(j) + " (0-based rows of the packing) are " +
                num(d) + " m apart, more than r_i + r_j = " + num(reach) + " m" +
                (far ? " (a pair across a periodic boundary? the atom dump's BOX BOUNDS must say pp for a "
                       "periodic axis)"
                     : " (are the positions and the forces of the same snapshot?)"));
      }
      contacts.push_back({i, j, d, reach - d, cf.force_N});
    }
    sort_by_pair(
        contacts, ps.size(), [](const Contact& c) { return c.i; }, [](const Contact& c) { return c.j; });
    for (std::size_t k = 1; k < contacts.size(); ++k)
      if (contacts[k].i == contacts[k - 1].i && contacts[k].j == contacts[k - 1].j)
        throw Error(forces.file_name, "the pair of particles " + std::to_string(contacts[k].i) + " and " +
                                          std::to_string(contacts[k].j) + " is listed twice");
    return contacts;
  }
  contacts = find_touching_pairs(packing, relative_tolerance);
  for (Contact& c : contacts) {
    if (forces.uniform_force_N) {
      c.force_N = *forces.uniform_force_N;
    } else {
      const Solid& si = *solids[static_cast<std::size_t>(ps[c.i].material)];
      const Solid& sj = *solids[static_cast<std::size_t>(ps[c.j].material)];
      const double Ei = forces.overlap_youngs_modulus_Pa.value_or(si.youngs_modulus_Pa);
      const double Ej = forces.overlap_youngs_modulus_Pa.value_or(sj.youngs_modulus_Pa);
      const double nui = forces.overlap_poisson_ratio.value_or(si.poisson_ratio);
      const double nuj = forces.overlap_poisson_ratio.value_or(sj.poisson_ratio);
      const double E = hertz::effective_modulus_Pa(Ei, nui, Ej, nuj);
      const double R = hertz::contact_law_radius_m(forces.hertz_radius, ps[c.i].radius_m, ps[c.j].radius_m);
      c.force_N = hertz::force_from_overlap_N(c.overlap_m, R, E);
    }
  }
  return contacts;
}

}  // namespace tpdnet
