#!/usr/bin/env bash
# Every conduction model against the resolved solve on the shipped 3-D DEM bed (10 000 spheres, 10 kg)
# as glass in air at 1 atm and at 10 MPa: data/figures/compare/{glass_air_1atm,glass_air_10MPa}/ with
# compare.csv, compare.png and report.md (tpdnet compare). The bed's contact necks (Hertz radii of a few
# micrometres, far below the cells) are links in the resolved solve, so both solve the same bed with its
# contacts (until issue 37's links they were omitted, --omit-necks); the report gives their share of the heat.
#   bash scripts/compare-models.sh [build/tpdnet] [cells per diameter, default 10]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/tpdnet}
cpd=${2:-10}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The packing without its material column, so that the scene's solid applies.
cut -d, -f1-4 data/packings/coaxial3d_ss304_10kg.csv > "$work/bed.csv"
cp data/packings/coaxial3d_ss304_10kg.contacts.csv "$work/bed.contacts.csv"
for case in "1atm 101325.0" "10MPa 1.0e7"; do
  set -- $case
  cat > "$work/glass_air_$1.toml" <<TOML
name = "coaxial3d-glass-10kg-air-$1"
[packing]
source = "file"
path = "bed.csv"
contacts = "bed.contacts.csv"
[solid]
material = "glass"
[fluid]
gas = "air"
pressure_Pa = $2
temperature_K = 300.0
[boundary]
kind = "coaxial"
axis = "z"
R1_m = 0.012
R2_m = 0.054
TOML
  "$exe" compare "$work/glass_air_$1.toml" -o "data/figures/compare/glass_air_$1" \
    --cells-per-diameter "$cpd" --repeats 3
done
