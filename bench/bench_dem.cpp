// DEM settling cost: particle-steps per second and wall time for the seed's beds (the 2-D bed2d and
// the 3-D coaxial3d of 10 000 spheres), on however many OpenMP threads the machine gives.
//   ./build/bench/bench_dem [PARTICLES_3D]   (default 10000); CSV on stdout
#include <omp.h>

#include <cstdio>
#include <cstdlib>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/dem/generators.hpp"

using namespace tpdnet;

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const int particles = argc > 1 ? std::atoi(argv[1]) : 10000;
  const MaterialLibrary lib = MaterialLibrary::builtin();
  std::printf(
      "bed,particles,threads,steps,wall_s,particle_steps_per_s,converged,piston_N,load_N,force_ratio,"
      "solid_fraction,coordination,coordination_non_rattlers,modulus_scale\n");
  for (int which = 0; which < 2; ++which) {
    dem::BedSpec spec;
    spec.generator = which == 0 ? dem::Generator::bed2d : dem::Generator::coaxial3d;
    spec.particles = particles;
    spec.cylinder_radius_m = 22.0 * spec.radius_m;
    const dem::GeneratedBed bed = dem::generate_bed(spec, lib.solid("ss304"), dem::DemSettings{});
    const dem::SettleReport& r = bed.summary.settle;
    std::printf("%s,%zu,%d,%ld,%.4g,%.4g,%d,%.6g,%.6g,%.3g,%.4f,%.3f,%.3f,%.3g\n",
                dem::to_string(spec.generator).c_str(), bed.packing.size(), omp_get_max_threads(), r.steps, r.wall_s,
                r.particle_steps_per_s, r.converged, r.piston_force_N, r.load_N, r.force_ratio,
                bed.summary.solid_fraction, bed.summary.mean_coordination, bed.summary.mean_coordination_non_rattlers,
                bed.summary.modulus_scale);
  }
}
