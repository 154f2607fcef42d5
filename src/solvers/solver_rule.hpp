// Private: the rule that picks the steady solver back end from the bed: CHOLMOD for small beds and large
// 2-D beds (fill stays small), incomplete-Cholesky PCG for mid-sized beds, AMG-PCG for large 3-D beds
// where Cholesky fill explodes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "tpdnet/solvers/steady.hpp"

namespace tpdnet {

// Thresholds of the rule (free nodes), set from the measurements in bench/bench_scaling. The pcg-ic
// figures below were taken with its earlier IC(0) preconditioner; its DIC one by Eisenstat's trick costs
// 30-40% less a solve on 3-D beds and as much on 2-D hex lattices (more iterations, each cheaper).
// Small beds, once CHOLMOD's (up to 1 000 free nodes), take pcg-ic too: a fresh process pays 13-18 ms to
// load CHOLMOD and OpenBLAS, more than the whole run otherwise (hyperfine, air: sc 8^3, 384 free nodes,
// 24.3 vs 7.9 ms; sc 5^3, 75 nodes, 20.3 vs 6.8 ms; hex2d 25 x 20, 450 nodes, 27.6 vs 9.7 ms), and CG to
// a relative residual of 1e-12 is as good an answer. Should CG not converge, SceneRunner solves the bed
// again by CHOLMOD.
struct SolverRule {
  // A single 3-D solve (fresh processes on sc lattices and the shipped DEM bed, issue 17's note): beyond
  // cholmod_max_3d IC(0)-PCG beat CHOLMOD from 4 913 nodes (solver stages 2.8 vs 46 ms)
  // and AMG up to 1e6 on lattices (1e4: 7.3 vs 25 ms; 1e5: 0.15 vs 0.21 s; 1e6: 3.7 vs 3.8 s). Beyond
  // 2e5 AMG is kept: its iterations stay flat (19 vs 223 at 1e6) where irregular beds are unmeasured.
  // Sweeps (several solves of one bed) follow the same thresholds: pcg-ic refactorizes each point and
  // starts CG from the earlier points' solutions (measured when it was the previous one alone), which beat
  // keeping one CHOLMOD factor as CG's preconditioner at every length measured (25 and 100 air-pressure
  // points, 1 Pa .. 1 atm, in-process: 1e4 sc lattice 0.062 / 0.27 s against 0.27 / 0.52 s; shipped DEM
  // bed 0.20 / 0.68 s against 0.55 / 2.3 s): the first 3-D factorization alone costs 130-170 ms at 1e4 nodes.
  std::size_t cholmod_max_3d = 0;
  std::size_t pcg_max_3d = 200000;
  // 2-D beds above cholmod_max_2d_small nodes: IC(0)-PCG up to these (fresh processes, the 2-D default bed of
  // 1 095 spheres: one run 9.7 vs 26.1 ms, most of CHOLMOD's the loading of its module and OpenBLAS; a
  // 25-point sweep 28 vs 74 ms; hex2d 1e4: one run 38 vs 81 ms; hex2d 1e5: 0.78 vs 0.81 s). A sweep of a
  // larger 2-D bed keeps CHOLMOD: its factor, once made, preconditions every later point, where each
  // IC(0)-PCG point needs 70+ iterations from 1e4 nodes on.
  std::size_t cholmod_max_2d_small = 0;
  std::size_t pcg_max_2d = 100000;
  std::size_t pcg_max_2d_sweep = 10000;
  std::size_t cholmod_max_2d = 2000000;  // 2-D fill stays near N log N
};

// Why `requested` is not a steady solver name ("auto" or one of sparse_spd_solver_names()), or empty when
// it is one.
std::string unknown_steady_solver(std::string_view requested);

// `requested` is "auto" or a name of sparse_spd_solver_names(); `dimension` 2 or 3; `solves` the number of
// sweep points (named in the reason).
SolverChoice choose_steady_solver(std::string_view requested, int dimension, std::size_t free_nodes, std::size_t solves,
                                  const SolverRule& rule = {});

}  // namespace tpdnet
