#!/usr/bin/env bash
# Builds tpdnet with AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/ and runs the test
# suite (the fuzzing test included) against it. .ci/run calls this after README's test command.
set -euo pipefail
cd "$(dirname "$0")/.."
# -O1 -g1 (line tables only): half the compile time of -O2 -g (test_cli.cpp 54 -> 20 s), and asserts stay on.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
  -DTPDNET_SANITIZE=ON -DTPDNET_BUILD_PYTHON=OFF >/dev/null
cmake --build build-asan -j2
# Leak checking is off: MPI and hypre keep allocations until exit by design. Any other report aborts.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# DemSettle.TargetPorosityIsReachedInTheCore (several 3-D settles: 21 s in Release, 102 s here, half of this
# stage's wall time) runs in README's suite only. The coaxial settle it repeats is checked here by
# DemSettle.ThreeDimensionalBedIsPlausible (a coaxial3d bed of 1200); the friction bisection around it
# (scene_bed's target_porosity search) then goes without the sanitizers. So does FigureSet.AllFigures (the
# shipped figures regenerated: 29 s in Release, 114 s here, the largest share left): its runs are the run,
# sweep and explicit paths the other tests take here on smaller beds, and the .ci/run total stood at 15 min.
ctest --test-dir build-asan --output-on-failure -j2 --timeout 600 \
  -E '^(DemSettle\.TargetPorosityIsReachedInTheCore|FigureSet\.AllFigures)$'
