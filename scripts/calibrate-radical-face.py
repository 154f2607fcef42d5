#!/usr/bin/env python3
"""Calibration of the radical_face model's spreading factor C(k_s/k_f) on tpdnet's own resolved solve.

For each periodic unit cell (sc, bcc, fcc of equal spheres apart, solid fraction c) in continuum air
(10 MPa, 300 K) and each contrast alpha = k_s/k_f, runs `tpdnet resolve` (the reference, Richardson
extrapolated, with its error estimate) and `tpdnet run` with [conduction] model = "{model}" on a
3^3 periodic block. On a periodic lattice the network's k_eff is k_f plus C times the tubes' excess
(the uniform part of every face gives k_f exactly), so with face_tubes (the same tubes, C = 1) the factor
that would make the network meet the resolved value is
    C_needed = (k_resolved - k_f) / (k_face_tubes - k_f);
radical_face's own k_eff (with the fitted C) is reported beside it.
Writes data/calibration/radical_face.csv (one row per cell and contrast). The factor the model uses is
fitted to these rows by hand (the form and its numbers are in conduction_formulas.hpp and the
README); no measured bed enters.

    python3 scripts/calibrate-radical-face.py [build/tpdnet] [out.csv]
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

EXE = sys.argv[1] if len(sys.argv) > 1 else "build/tpdnet"
OUT = sys.argv[2] if len(sys.argv) > 2 else "data/calibration/radical_face.csv"
K_AIR = 0.0262  # data/fluids.toml, air at 300 K
RADIUS_M = 0.5e-3
CELLS = {"sc": [0.3, 0.45, 0.5, 0.52], "bcc": [0.3, 0.5, 0.6, 0.66], "fcc": [0.3, 0.5, 0.6, 0.7]}
ALPHAS = [1.5, 3.0, 10.0, 100.0, 1e3, 1e4]


def scene(kind, c, alpha, model):
    n = {"sc": 1, "bcc": 2, "fcc": 4}[kind]
    a = RADIUS_M * (n * 4 * math.pi / (3 * c)) ** (1 / 3)
    nn = {"sc": a, "bcc": math.sqrt(3) * a / 2, "fcc": a / math.sqrt(2)}[kind]
    return (f'[packing]\nsource = "lattice"\nlattice = "{kind}"\ncells = [3, 3, 3]\nradius_m = {RADIUS_M!r}\n'
            f'spacing_m = {nn!r}\n[solid]\nmaterial = "glass"\nconductivity_W_per_mK = {alpha * K_AIR!r}\n'
            f'[fluid]\ngas = "air"\npressure_Pa = 1e7\ntemperature_K = 300\n[conduction]\nmodel = "{model}"\n'
            f'[boundary]\nkind = "periodic"\n')


def tpdnet(args):
    out = subprocess.run([EXE] + args + ["--json", "-"], capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(" ".join(args) + ": " + out.stderr.strip())
    return json.loads(out.stdout)


def main():
    rows = []
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "cell.toml")
        for kind, fractions in CELLS.items():
            for c in fractions:
                for alpha in ALPHAS:
                    k = {}
                    for model in ("face_tubes", "radical_face"):
                        with open(path, "w") as f:
                            f.write(scene(kind, c, alpha, model))
                        k[model] = tpdnet(["run", path])["k_eff_W_per_mK"] / K_AIR
                    res = tpdnet(["resolve", path, "-q"])
                    k_res = res["k_eff_W_per_mK"] / K_AIR
                    err = res["k_eff_error_estimate_W_per_mK"] / K_AIR
                    needed = (k_res - 1.0) / (k["face_tubes"] - 1.0)
                    rows.append([kind, c, alpha, f"{k_res:.5f}", f"{err:.5f}", f"{k['face_tubes']:.5f}",
                                 f"{needed:.5f}", f"{k['radical_face']:.5f}",
                                 f"{100 * (k['radical_face'] / k_res - 1):.2f}"])
                    print(*rows[-1], flush=True)
    with open(OUT, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["lattice", "solid_fraction", "k_s_over_k_f", "k_resolved_over_k_f", "resolved_error_over_k_f",
                    "k_face_tubes_over_k_f", "C_needed", "k_radical_face_over_k_f", "radical_face_minus_resolved_percent"])
        w.writerows(rows)


if __name__ == "__main__":
    main()
