#!/usr/bin/env bash
# Installs the Debian 12 packages that tpdnet needs to build, test and benchmark.
# Idempotent: packages already present are left alone. Run as root (or with sudo).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libsuitesparse-dev   # CHOLMOD (steady solve), KLU (transient)
  libopenblas-dev      # CHOLMOD is about 4x slower on the reference BLAS
  libsundials-dev      # CVODE (transient)
  libhypre-dev         # BoomerAMG-PCG for large 3-D beds (steady), PFMG-CG for the resolved solve
  voro++-dev           # the bed's radical (Laguerre) tessellation
  libopenmpi-dev openmpi-bin  # hypre's MPI; mpirun for distributed solves
  libeigen3-dev
  libgtest-dev
  libbenchmark-dev
  libcli11-dev         # command-line parsing
  libtoml11-dev        # scene files
  nlohmann-json3-dev   # result JSON
  gnuplot-nox          # PNG plots of sweeps
  python3              # scripts/fuzz.py (the fuzzing test), tests/check_layers.py
  clang-format         # scripts/check-format.sh (clang-format 14 on Debian 12)
  zlib1g-dev           # gzip-compressed LIGGGHTS/LAMMPS dumps
  liggghts             # tests: a real LIGGGHTS pour read back (tests/test_liggghts.cpp)
  pybind11-dev python3-dev python3-numpy   # the Python module (import tpdnet)
  python3-pytest       # its tests (tests/python/, run by ctest)
  python3-matplotlib   # examples/: the pressure sweep's plot
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
