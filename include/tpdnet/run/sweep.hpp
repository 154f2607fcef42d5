// Sweeps: one scene solved over a list of values of one numeric key. The bed, its contacts and the
// symbolic factorization are built once; each point refills the edge weights and refactorizes.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/scene/scene.hpp"

namespace tpdnet {

enum class SweepSpacing { log, lin, values };

struct SweepSpec {
  std::string key;  // one of sweepable_scene_keys()
  SweepSpacing spacing = SweepSpacing::values;
  std::vector<double> values;
  // Threads for the points when pcg-ic solves them: with 2 or more (0: as many as the machine has cores),
  // a second thread solves from the last point backwards while the first goes forwards, each warm-started
  // along its own run, when there are at least 2 min_points_per_thread points after the first. Never
  // under mpirun; CHOLMOD and AMG sweeps run on one thread.
  unsigned threads = 0;
};
inline constexpr std::size_t min_points_per_thread = 4;

// "a:b:n" -> n points from a to b inclusive (log: geometric, a, b > 0; lin: arithmetic);
// "a,b,c" for values. Throws tpdnet::Error naming the option.
std::vector<double> parse_sweep_range(std::string_view text, SweepSpacing spacing);

struct SweepRow {
  double value = 0.0;
  bool ok = false;
  std::string message;  // when !ok
  KeffResult keff;
  InteriorKeff interior_fit;  // the bed's own k_eff from its interior (bounded beds)
  FluidReport fluid;
  CorrelationReport correlations;
  double relative_residual = 0.0;
  double max_biot = 0.0;
  double seconds = 0.0;      // this point's wall time
  bool refactorized = true;  // false: the previous factorization preconditioned CG
  int cg_iterations = 0;
};

struct SweepResult {
  std::string key;
  SweepSpacing spacing = SweepSpacing::values;
  std::vector<SweepRow> rows;
  int analyses = 0;        // symbolic analyses done (1 when the topology never changed, per thread)
  unsigned threads = 1;    // threads that solved points
  int factorizations = 0;  // numeric factorizations (the other points re-used one through CG)
  std::string solver;      // the steady back end of the last point (cholmod re-uses its factor; pcg-ic
                           // refactorizes and starts CG from the earlier points' solutions)
  std::size_t particles = 0;
  std::size_t contacts = 0;
  std::optional<double> uniform_medium_ratio;  // [boundary] normalize: the bed's, for every point
  std::vector<std::string> warnings;           // distinct warnings of all points
  double total_s = 0.0;
};

// Runs every point. `progress(done, total)` is called after each point when given (from one thread at a
// time, though not always the caller's).
SweepResult run_sweep(const Scene& base, const MaterialLibrary& materials, const SweepSpec& spec,
                      const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace tpdnet
