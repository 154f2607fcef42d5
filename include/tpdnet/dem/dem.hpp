// Isothermal discrete-element settling: Hertz-Mindlin contacts with restitution damping and Coulomb
// friction, plane, cylinder and piston walls or a periodic cell strained towards a mean stress, velocity
// Verlet. Produces a packing and its contact forces.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/bed/packing.hpp"

namespace tpdnet::dem {

// A fixed plane; `normal` (unit) points into the bed.
struct PlaneWall {
  Vec3 point_m{0.0, 0.0, 0.0};
  Vec3 normal{0.0, 0.0, 1.0};
};

// The inner surface of a fixed cylinder about the line through `centre_m` along `axis`.
struct CylinderWall {
  int axis = 2;
  Vec3 centre_m{0.0, 0.0, 0.0};
  double radius_m = 0.0;
};

// A plane that moves along its normal, pushed into the bed by `load_N` and held back by the particles.
struct PistonWall {
  PlaneWall plane;  // current position; `normal` points into the bed
  double load_N = 0.0;
  double mass_kg = 0.0;
  double max_speed_m_per_s = 0.0;  // speed limit while compacting (0: none)
};

// A periodic cell [0, L) per axis without walls: every displacement by the minimum image, positions kept in
// the cell. Its edges are strained by one common factor (the shape kept), driven like a piston on every face
// towards an isotropic mean stress: the virial (1/3V) sum over contacts of f . l (compressive positive).
struct PeriodicCell {
  Vec3 length_m{0.0, 0.0, 0.0};
  double stress_Pa = 0.0;          // the target mean stress
  double mass_kg = 0.0;            // inertia of the strain, as the piston's mass
  double max_speed_m_per_s = 0.0;  // limit on the speed the strain gives neighbours a mean diameter apart (0: none)
};

// The particles' state and the walls around them.
struct DemSystem {
  std::vector<Vec3> position_m;
  std::vector<double> radius_m;
  std::vector<Vec3> velocity_m_per_s;  // initial velocities; empty: at rest
  std::vector<PlaneWall> planes;
  std::vector<CylinderWall> cylinders;
  std::optional<PistonWall> piston;
  std::optional<PeriodicCell> periodic;  // instead of walls
  bool planar = false;                   // motion restricted to the x-y plane (the seed's 2-D bed, one particle deep)
  Vec3 gravity_m_per_s2{0.0, 0.0, 0.0};  // off by default: the seed's beds are horizontal
};

// The one solid all particles and walls are made of, with the modulus used by the dynamics.
struct DemContactLaw {
  double effective_modulus_Pa = 0.0;        // E* of the softened particle-particle contact
  double effective_shear_modulus_Pa = 0.0;  // G* (Mindlin)
  double wall_effective_modulus_Pa = 0.0;   // E* against a wall of the same solid
  double friction = 0.0;                    // Coulomb coefficient between particles (walls are frictionless)
  double damping_coefficient = 0.0;         // c in F_d = c sqrt(m* k(delta)) v_rel, from the restitution
  double density_kg_per_m3 = 0.0;
};

// Builds the law from a solid, a restitution coefficient and the modulus softening factor.
DemContactLaw make_contact_law(const Solid& solid, double restitution, double modulus_scale);

// The damping coefficient c for which a Hertz contact with damping force c sqrt(m* dF/ddelta) v_n
// (attraction clipped, as in the integrator) rebounds with coefficient `restitution` in (0, 1]. Found
// by integrating the dimensionless collision, whose restitution depends on c alone.
double damping_for_restitution(double restitution);
// The restitution of the dimensionless collision for a damping coefficient c >= 0.
double restitution_for_damping(double damping_coefficient);

struct SettleCriteria {
  double kinetic_ratio = 1e-7;  // kinetic energy / (load * mean radius)
  double force_ratio = 1e-3;    // largest unbalanced particle force / mean contact force
  double load_ratio = 0.01;     // |piston force - load| / load
  long max_steps = 5'000'000;
  int check_interval = 100;  // steps between checks (and progress lines)
};

struct DemParameters {
  double time_step_s = 0.0;        // 0: chosen from the stiffest expected contact
  double reference_force_N = 0.0;  // a typical contact force (sets the automatic time step)
  double local_damping = 0.3;      // Cundall's non-viscous damping fraction while the bed compacts
  // Once the kinetic ratio first falls below relax_kinetic_ratio, the stronger relax_local_damping applies
  // (a strong damping from the start would slow the compaction itself).
  double relax_local_damping = 0.7;
  double relax_kinetic_ratio = 1e-3;
  // Viscous drag: velocities decay e-fold over this many steps (0: none); a stronger rate for particles
  // that touch nothing stops rattlers flying or spinning freely in their cages. No effect at rest.
  double viscous_decay_steps = 10000.0;
  double rattler_decay_steps = 2000.0;
  double skin_fraction = 0.15;  // neighbour-list skin as a fraction of the smallest radius
  SettleCriteria stop;
};

struct SettleProgress {
  long step = 0;
  double time_s = 0.0;
  double kinetic_ratio = 0.0;
  double force_ratio = 0.0;
  double piston_force_N = 0.0;
  double load_N = 0.0;
  double stress_Pa = 0.0;         // a periodic cell's mean stress (0: walls)
  double target_stress_Pa = 0.0;  // and its target
};
using SettleProgressFn = std::function<void(const SettleProgress&)>;

struct SettleReport {
  bool converged = false;
  long steps = 0;
  double time_step_s = 0.0;
  double simulated_time_s = 0.0;
  double kinetic_ratio = 0.0;  // at the end
  double force_ratio = 0.0;    // at the end
  double piston_force_N = 0.0;
  double load_N = 0.0;
  double stress_Pa = 0.0;  // a periodic cell's mean stress at the end, and its target
  double target_stress_Pa = 0.0;
  double max_overlap_ratio = 0.0;  // largest overlap / smaller radius (softened contacts)
  std::size_t contacts = 0;
  std::size_t rattlers = 0;  // particles with fewer than two contacts (walls included)
  double wall_s = 0.0;
  double particle_steps_per_s = 0.0;
};

struct SettledState {
  std::vector<Vec3> position_m;
  std::vector<ContactForce> contacts;   // particle pairs with their elastic normal force (softened law)
  std::vector<Vec3> tangential_N;       // per contact: the tangential force on contacts[k].i
  std::vector<int> wall_contact_count;  // per particle
  Vec3 piston_point_m{0.0, 0.0, 0.0};
  Vec3 periodic_length_m{0.0, 0.0, 0.0};  // a periodic cell's edges at the end
  SettleReport report;
};

// Runs the dynamics until the criteria hold (or max_steps pass: report.converged = false).
SettledState settle(const DemSystem& system, const DemContactLaw& law, const DemParameters& parameters,
                    const SettleProgressFn& progress = {});

// --- the contact law as pure functions (tested on their own) ---

struct PairKinematics {
  Vec3 normal{0.0, 0.0, 0.0};  // unit, from i towards j
  double overlap_m = 0.0;      // > 0 in contact
  double effective_radius_m = 0.0;
  double effective_mass_kg = 0.0;
  Vec3 relative_velocity_m_per_s{0.0, 0.0, 0.0};  // of i's contact point relative to j's
};

struct PairForce {
  Vec3 force_on_i_N{0.0, 0.0, 0.0};
  Vec3 tangential_N{0.0, 0.0, 0.0};
  double elastic_normal_N = 0.0;  // Hertz part only
  double normal_N = 0.0;          // elastic + damping, clipped at zero
  bool sliding = false;
};

// Advances the tangential spring `shear_m` (the contact's history) by dt and returns the forces.
PairForce pair_force(const PairKinematics& k, const DemContactLaw& law, double dt_s, Vec3& shear_m);

}  // namespace tpdnet::dem
