// The seed's beds built by DEM (Vargas & McCarthy 2002, section 3): the 2-D hexagonal bed with random
// vacancies resettled under a piston load, and the 3-D random bed compacted axially in a cylinder; and a
// periodic cell of polydisperse spheres compressed isotropically without walls (the bed's bulk).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/bed/packing.hpp"
#include "tpdnet/dem/dem.hpp"

namespace tpdnet::dem {

enum class LoadDirection { parallel, perpendicular };  // to the heat flow (which runs along y in bed2d)
LoadDirection load_direction_from_string(std::string_view name);
std::string to_string(LoadDirection direction);

enum class Generator { bed2d, coaxial3d, periodic3d };
Generator generator_from_string(std::string_view name);
std::string to_string(Generator generator);

// Numerics of the settling run, shared by both generators.
struct DemSettings {
  double restitution = 0.5;
  double modulus_scale = 0.0;          // softening of E for the dynamics; 0: chosen from target_overlap_ratio
  double target_overlap_ratio = 2e-3;  // overlap / radius at the reference contact force (automatic scale)
  double local_damping = 0.3;
  double relax_local_damping = 0.7;
  double viscous_decay_steps = 10000.0;
  double rattler_decay_steps = 2000.0;
  double time_step_s = 0.0;              // 0: automatic
  Vec3 gravity_m_per_s2{0.0, 0.0, 0.0};  // off by default (the seed's beds are horizontal)
  SettleCriteria stop;
  // coaxial3d, periodic3d: reach this porosity in the bed's core (core_porosity; a periodic cell's is its
  // whole volume's) by choosing the friction coefficient of the settling in [0, 1]; none: the solid's own
  // friction.
  std::optional<double> target_porosity;
  double target_porosity_tolerance = 0.01;
};

struct BedSpec {
  Generator generator = Generator::bed2d;
  std::uint64_t seed = 1;
  double radius_m = 3.0e-3;
  double load_N = 98.0665;  // 10 kg (bed2d, coaxial3d: the piston's load)
  // bed2d
  int per_row = 32;  // spheres per row of the starting hexagonal lattice
  int rows = 36;
  double removal_fraction = 0.05;  // removed at random before settling
  LoadDirection direction = LoadDirection::parallel;
  // coaxial3d
  int particles = 10000;
  double cylinder_radius_m = 0.066;  // 11 diameters of 6 mm
  double initial_fraction = 0.32;    // solid fraction of the random starting placement (also periodic3d)
  // periodic3d (and `particles`, `initial_fraction`): radii uniform in [r (1 - spread), r (1 + spread)]; the
  // cell's edges in the ratio of box_aspect; the isotropic mean stress it is compressed to.
  double radius_spread = 0.0;
  Vec3 box_aspect{1.0, 1.0, 1.0};
  double stress_Pa = 1.0e4;
};

// What a settling run did and what it made, for the result file and the note.
struct DemSummary {
  SettleReport settle;
  double modulus_scale = 1.0;  // E used by the dynamics / E of the solid
  double reference_force_N = 0.0;
  double solid_fraction = 0.0;     // 3-D: volume fraction in the walls (or the periodic cell); 2-D: area fraction
  double mean_coordination = 0.0;  // particle-particle contacts per particle (2 C / N)
  double mean_coordination_non_rattlers = 0.0;  // the same over particles with at least two contacts
  // coaxial3d: porosity inside the core, two diameters away from the cylinder, the floor and the piston
  // (none for bed2d or a bed too small to have a core); the friction coefficient the dynamics used, and
  // the settles spent reaching a target.
  std::optional<double> core_porosity;
  Vec3 periodic_length_m{0.0, 0.0, 0.0};  // periodic3d: the cell's edges (the packing's box)
  double friction = 0.0;
  int target_settles = 0;
  std::string statement;  // how the forces were obtained
};

struct GeneratedBed {
  Packing packing;
  std::vector<ContactForce> contacts;  // elastic normal forces at rest
  std::vector<Vec3> tangential_N;      // per contact: the friction force on contacts[k].i
  DemSummary summary;
};

// Builds and settles the bed. Deterministic for a given spec (any thread count).
GeneratedBed generate_bed(const BedSpec& spec, const Solid& solid, const DemSettings& settings,
                          const SettleProgressFn& progress = {});

}  // namespace tpdnet::dem
