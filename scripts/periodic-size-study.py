#!/usr/bin/env python3
"""The size study of the periodic random beds (issue 36): radical_face's bulk k_eff on periodic3d DEM cells of
1 000, 4 000 and 16 000 glass spheres (radius 1 mm +-20%, friction 0.15, 10 kPa; three seeds each) with the DEM's
contact forces, in air at 10 MPa and 300 K at k_s/k_f = 10 and 1000: k_eff / k_f as the mean of the tensor's
diagonal (`tpdnet run --tensor`), the seeds' mean and standard deviation per size. About 10 minutes on 2 cores
(the 16 000-sphere packings). Prints a Markdown table (docs/results.md).

    python3 scripts/periodic-size-study.py [build/tpdnet]
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile

EXE = sys.argv[1] if len(sys.argv) > 1 else "build/tpdnet"
AIR_K = 0.0262  # data/fluids.toml at 300 K
SIZES = [1000, 4000, 16000]
SEEDS = [1, 2, 3]
CONTRASTS = [10.0, 1000.0]


def main():
    results = {}
    with tempfile.TemporaryDirectory() as work:
        for n in SIZES:
            for seed in SEEDS:
                dem = os.path.join(work, "cell.dem.toml")
                with open(dem, "w") as f:
                    f.write(f'[packing]\nsource = "dem"\ngenerator = "periodic3d"\nparticles = {n}\nradius_m = 1e-3\n'
                            f'radius_spread = 0.2\nstress_Pa = 1e4\nseed = {seed}\n[solid]\nmaterial = "glass"\n'
                            f'friction_coefficient = 0.15\n')
                subprocess.run([EXE, "pack", dem, "-o", os.path.join(work, "cell.csv")], check=True, capture_output=True)
                with open(os.path.join(work, "cell.dem.json")) as f:
                    summary = json.load(f)["dem"]
                for alpha in CONTRASTS:
                    scene = os.path.join(work, "run.toml")
                    with open(scene, "w") as f:
                        f.write(f'[packing]\nsource = "file"\npath = "cell.csv"\ncontacts = "cell.contacts.csv"\n'
                                f'periodic_box_m = {summary["periodic_box_m"]}\n[solid]\nmaterial = "glass"\n'
                                f'conductivity_W_per_mK = {alpha * AIR_K!r}\n[fluid]\ngas = "air"\npressure_Pa = 1e7\n'
                                f'temperature_K = 300\n[conduction]\nmodel = "radical_face"\n'
                                f'[boundary]\nkind = "periodic"\n')
                    out = subprocess.run([EXE, "run", scene, "--tensor", "--json", "-", "-q"], check=True,
                                         capture_output=True, text=True).stdout
                    k = json.loads(out)["k_eff_tensor"]["k_W_per_mK"]
                    mean = sum(k[a][a] for a in range(3)) / 3 / AIR_K
                    results.setdefault((n, alpha), []).append(mean)
                    print(f"{n} spheres, seed {seed}, solid fraction {summary['solid_fraction']:.4f}, "
                          f"k_s/k_f {alpha:g}: {mean:.4f}", file=sys.stderr, flush=True)
    print("| spheres | " + " | ".join(f"k_s/k_f = {a:g}" for a in CONTRASTS) + " |")
    print("|---|" + "---|" * len(CONTRASTS))
    for n in SIZES:
        cells = [f"{statistics.mean(results[(n, a)]):.4g} (sd {statistics.stdev(results[(n, a)]):.2g})"
                 for a in CONTRASTS]
        print(f"| {n} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
