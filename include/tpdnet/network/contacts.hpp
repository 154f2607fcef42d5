// Contacts of a static packing: neighbour search by a cell list (O(N)), and the normal force of each
// contact (from a contact file, from the overlap by Hertz, or one force applied to every contact).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/bed/packing.hpp"
#include "tpdnet/physics/hertz.hpp"

namespace tpdnet {

struct Contact {
  int i = 0;  // i < j
  int j = 0;
  double distance_m = 0.0;  // centre distance
  double overlap_m = 0.0;   // r_i + r_j - distance (negative: a gap within the tolerance)
  double force_N = 0.0;     // normal force
};

// Pairs (i < j, sorted) whose centre distance is at most (r_i + r_j)(1 + relative_tolerance).
std::vector<Contact> find_touching_pairs(const Packing& packing, double relative_tolerance);

// Near neighbours apart: pairs (i < j, sorted) not in `contacts` whose surface gap is positive and below
// cutoff_gap_m(r_i, r_j), which must not decrease as either radius grows (its largest value is taken at
// the largest radius). They carry gas only.
std::vector<Contact> find_near_pairs(const Packing& packing, const std::vector<Contact>& contacts,
                                     const std::function<double(double, double)>& cutoff_gap_m);

// The same by testing all pairs: O(N^2), for tests of the cell list only.
std::vector<Contact> find_touching_pairs_brute_force(const Packing& packing, double relative_tolerance);

// Hertz's contact mechanics (and the seed's lens geometry) hold for small overlaps only: spheres that
// interpenetrate by more than this fraction of the smaller radius are not a bed of touching spheres.
inline constexpr double max_overlap_ratio = 0.05;

// Throws tpdnet::Error at `where` naming the first pair (by input row: input_row[i], or i when empty)
// whose overlap exceeds max_overlap_ratio of the smaller radius.
void check_overlaps(const Packing& packing, const std::vector<Contact>& contacts, const std::vector<int>& input_row,
                    const std::string& where);

// Where the normal forces come from.
struct ForceSource {
  std::optional<double> uniform_force_N;          // one force on every contact (lattices)
  std::optional<std::vector<ContactForce>> file;  // pairs and forces from a contact file
  std::string file_name = "contact file";         // names it in messages
  HertzRadius hertz_radius = HertzRadius::textbook;
  // Forces from overlaps: the modulus the overlaps were made with (a DEM run's softened one), in place
  // of each material's own. Absent: the materials' moduli.
  std::optional<double> overlap_youngs_modulus_Pa;
  std::optional<double> overlap_poisson_ratio;
};

// The contacts of a packing with their normal forces. With a contact file its pairs are the contacts
// (geometry is checked; a pair further apart than `relative_tolerance` allows is an error); otherwise the
// touching pairs are searched and the force comes from `uniform_force_N` or, failing that, from the
// overlap by Hertz (zero for pairs that only touch).
std::vector<Contact> make_contacts(const Packing& packing, const std::vector<const Solid*>& solids,
                                   const ForceSource& forces, double relative_tolerance);

}  // namespace tpdnet
