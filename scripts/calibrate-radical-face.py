#!/usr/bin/env python3
"""Calibration of the radical_face model's spreading factor C = C0 + C1 s + C2 s^2 (s: the face's share outside
the spheres' shadows) on tpdnet's own resolved solve, over periodic unit cells and periodic random beds.

Fitted: the periodic unit cells (sc, bcc, fcc of equal spheres apart, solid fraction c from 0.1 to two nearly
touching, gaps of 1% and 0.1% of the radius) and the three "fit" random beds of random_beds.py (loose, dense,
polydisperse; their resolved k_eff from data/calibration/random_beds.csv, made by random-bed-references.py), at
k_s/k_f = 1.5, 3, 10, 100, 1e3, 1e4, in continuum air (10 MPa, 300 K). Held out, never fitted, reported beside:
the cells sc 0.15, 0.4, 0.5, bcc 0.6, fcc 0.6 (four of them Kushch's exact values that the tests use), the
contrasts 30 and 300, and the held_out bed. For each cell and contrast `tpdnet resolve` gives the reference
(Richardson extrapolated, with its error estimate) and `tpdnet run` on a 3^3 periodic block the network, with the
factor held by [conduction] face_factor_base, face_factor_outside and face_factor_outside_squared. At each fitted
contrast (C0, C1, C2) minimise the weighted sum of squared relative errors, the cells and the beds each one group
of equal weight (the three beds count as much as the eighteen cells: they are the users' regime), with every
cell's and bed's k_eff inside its Hashin-Shtrikman bounds (no mixture of the two phases conducts outside them)
where that is possible (not at k_s/k_f = 1.5, where their band, 0.3%, is narrower than the model's spread: there
the free fit, and the cases outside are listed): Gauss-Newton, the network's k_eff linearised in (C0, C1, C2) by
differences (it is linear but for the spheres' resistance in series with the spreading tubes), each step the
constrained linear least squares, until the factors move less than 1e-5.

Writes data/calibration/radical_face.csv (per cell and contrast, fitted or held out: the resolved k with its
error, face_tubes' and radical_face's k, radical_face's error; radical_face as compiled) and
data/calibration/radical_face_fit.csv (C0, C1, C2 per contrast and the fit's worst and rms errors on the cells
and on the beds). Between the contrasts the compiled table interpolates linearly in (k_s/k_f - 1)/(k_s/k_f + 2).
When the fit differs from the compiled table the script says so: copy it into radical_face_spreading_factor
(src/physics/conduction/face_tubes.cpp; test_face_model holds the two equal), rebuild, and run this and
random-bed-references.py --reuse-resolved again. No measured bed enters.

    python3 scripts/calibrate-radical-face.py [build/tpdnet] [--reuse-resolved]

--reuse-resolved takes the resolved values from the existing rows instead of running the resolve
(minutes), for a refit after a change of the network side only; cells without a row are resolved.
"""
import csv
import itertools
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from unit_cells import K_AIR, hashin_shtrikman, scene  # noqa: E402
import random_beds  # noqa: E402
import unit_cells  # noqa: E402

ARGS = [a for a in sys.argv[1:] if not a.startswith("--")]
EXE = ARGS[0] if ARGS else "build/tpdnet"
REUSE = "--reuse-resolved" in sys.argv[1:]
OUT = "data/calibration/radical_face.csv"
FIT = "data/calibration/radical_face_fit.csv"
BEDS_CSV = "data/calibration/random_beds.csv"
# Touching solid fractions pi/6, pi sqrt(3)/8, pi sqrt(2)/6; the last two cells of each lattice are nearly
# touching, gaps of 1% and 0.1% of the radius (the beds' regime; c = c_touching / (1 + gap / 2R)^3).
TOUCHING = {"sc": math.pi / 6, "bcc": math.pi * math.sqrt(3) / 8, "fcc": math.pi * math.sqrt(2) / 6}
NEAR_GAPS = [0.01, 0.001]
FIT_CELLS = {kind: fractions + [round(TOUCHING[kind] / (1 + g / 2) ** 3, 6) for g in NEAR_GAPS]
             for kind, fractions in {"sc": [0.1, 0.3, 0.45, 0.52], "bcc": [0.1, 0.3, 0.5, 0.66],
                                     "fcc": [0.1, 0.3, 0.5, 0.7]}.items()}
# The cells of Kushch's values in data/reference/kushch2013.csv (tests/test_face_model.cpp): never fitted.
HELD_OUT_CELLS = {"sc": [0.15, 0.4, 0.5], "bcc": [0.6], "fcc": [0.6]}
ALPHAS = [1.5, 3.0, 10.0, 100.0, 1e3, 1e4]
HELD_OUT_ALPHAS = [30.0, 300.0]


def compiled_factors():
    with open(FIT) as f:
        return {float(r["k_s_over_k_f"]): (float(r["C0"]), float(r["C1"]), float(r.get("C2", 0.0)))
                for r in csv.DictReader(f)}


def solve(matrix, rhs):
    """Gaussian elimination with partial pivoting; None when singular."""
    n = len(rhs)
    m = [row[:] + [r] for row, r in zip(matrix, rhs)]
    for col in range(n):
        pivot = max(range(col, n), key=lambda r: abs(m[r][col]))
        if abs(m[pivot][col]) < 1e-14:
            return None
        m[col], m[pivot] = m[pivot], m[col]
        for r in range(col + 1, n):
            f = m[r][col] / m[col][col]
            m[r] = [x - f * y for x, y in zip(m[r], m[col])]
    x = [0.0] * n
    for r in reversed(range(n)):
        x[r] = (m[r][n] - sum(m[r][c] * x[c] for c in range(r + 1, n))) / m[r][r]
    return x


def constrained_least_squares(rows):
    """P minimising sum w ((k0 + J . P) / k_res - 1)^2 with every case's k = k0 + J . P inside its
    Hashin-Shtrikman bounds: a convex quadratic problem, so its optimum is the free minimum or the minimum with
    some bounds active; every set of up to len(P) active bounds is tried (Lagrange's equations) and the feasible
    best kept. rows: (weight, k_res, k0, J, lower, upper) in units of k_f."""
    n = len(rows[0][3])
    A = [[sum(w * J[i] * J[j] / k_res ** 2 for w, k_res, _, J, _, _ in rows) for j in range(n)] for i in range(n)]
    b = [sum(w * J[i] * (k_res - k0) / k_res ** 2 for w, k_res, k0, J, _, _ in rows) for i in range(n)]

    def k_of(row, P):
        return row[2] + sum(x * y for x, y in zip(row[3], P))

    def cost(P):
        return sum(r[0] * (k_of(r, P) / r[1] - 1.0) ** 2 for r in rows)

    def feasible(P):
        return all(r[4] - 1e-12 <= k_of(r, P) <= r[5] + 1e-12 for r in rows)

    bounds = [(r[3], bound - r[2]) for r in rows for bound in (r[4], r[5])]  # J . P = rhs when active
    free = solve(A, b)
    candidates = [free]
    for active in itertools.chain.from_iterable(itertools.combinations(bounds, q) for q in range(1, n + 1)):
        q = len(active)  # [A G^T; G 0] [P; lambda] = [b; rhs]
        kkt = [A[i] + [g[0][i] for g in active] for i in range(n)] + [list(g[0]) + [0.0] * q for g in active]
        x = solve(kkt, b + [g[1] for g in active])
        if x is not None:
            candidates.append(x[:n])
    good = [P for P in candidates if P is not None and feasible(P)]
    if not good:  # the bounds' band is narrower than the model's spread (k_s/k_f = 1.5: 0.3%): free fit
        return free, False
    return min(good, key=cost), True


class Cases:
    """The network's k/k_f of a unit cell ("sc", c) or a bed ("bed", name) at a contrast and held factors."""

    def __init__(self, work, beds):
        self.path = os.path.join(work, "case.toml")
        self.beds = beds  # name: (csv path, box)

    def k(self, case, alpha, factors=None, model="radical_face"):
        kind, what = case
        with open(self.path, "w") as f:
            if kind == "bed":
                f.write(random_beds.scene(*self.beds[what], alpha, model, factors))
            else:
                f.write(scene(kind, what, alpha, model, factors))
        return run_tpdnet(["run", self.path])["k_eff_W_per_mK"] / K_AIR


def fit(cases, fitted, alpha):
    """Gauss-Newton on (C0, C1, C2) at one contrast; fitted: (case, k_res, lower, upper, weight)."""
    C, step = (1.0, 0.5, 0.0), 1e-3
    for _ in range(8):
        rows = []
        for case, k_res, lo, hi, w in fitted:
            k = cases.k(case, alpha, C)
            J = [(cases.k(case, alpha, tuple(x + (step if i == j else 0.0) for j, x in enumerate(C))) - k) / step
                 for i in range(len(C))]
            rows.append((w, k_res, k - sum(x * y for x, y in zip(J, C)), J, lo, hi))
        new, bounded = constrained_least_squares(rows)
        new = (max(new[0], 1e-3), max(new[1], 0.0), new[2])  # the keys' ranges
        moved = max(abs(x - y) for x, y in zip(new, C))
        C = new
        if moved < 1e-5:
            break
    errors = {"cells": [], "beds": []}
    outside = []
    for (kind, what), k_res, lo, hi, _ in fitted:
        k = cases.k((kind, what), alpha, C)
        errors["beds" if kind == "bed" else "cells"].append(100 * (k / k_res - 1))
        if not lo <= k <= hi:
            outside.append(f"{kind} {what} ({100 * (k / (lo if k < lo else hi) - 1):+.3f}% of the bound)")
    if not bounded:
        print(f"alpha = {alpha}: no factors keep every case inside the Hashin-Shtrikman bounds; least squares "
              f"without them; outside: {', '.join(outside)}", file=sys.stderr)
    return C, errors, outside


def rms(values):
    return math.sqrt(sum(e * e for e in values) / len(values))


def main():
    compiled = compiled_factors()
    previous = {}
    if REUSE:
        with open(OUT) as f:
            for r in csv.DictReader(f):
                key = (r["lattice"], float(r["solid_fraction"]), float(r["k_s_over_k_f"]))
                previous[key] = (float(r["k_resolved_over_k_f"]), float(r["resolved_error_over_k_f"]))
    with open(BEDS_CSV) as f:
        bed_rows = [r for r in csv.DictReader(f) if r["role"] == "fit"]
    rows, fits = [], []
    with tempfile.TemporaryDirectory() as work:
        beds = {name: random_beds.pack(EXE, work, name, friction, spread, seed)
                for name, friction, spread, seed, role in random_beds.BEDS if role == "fit"}
        cases = Cases(work, beds)
        resolved = {}
        for role, cells in (("fit", FIT_CELLS), ("held-out", HELD_OUT_CELLS)):
            for kind, fractions in cells.items():
                for c in fractions:
                    for alpha in sorted(ALPHAS + HELD_OUT_ALPHAS):
                        k = {model: cases.k((kind, c), alpha, model=model) for model in ("face_tubes", "radical_face")}
                        if (kind, c, alpha) in previous:
                            k_res, err = previous[(kind, c, alpha)]
                        else:
                            with open(cases.path, "w") as f:
                                f.write(scene(kind, c, alpha, "radical_face"))
                            res = run_tpdnet(["resolve", cases.path, "-q"])
                            k_res = res["k_eff_W_per_mK"] / K_AIR
                            err = res["k_eff_error_estimate_W_per_mK"] / K_AIR
                        resolved[(kind, c, alpha)] = k_res
                        rows.append({"lattice": kind, "solid_fraction": c, "k_s_over_k_f": alpha,
                                     "role": role if alpha in ALPHAS else "held-out",
                                     "k_resolved_over_k_f": f"{k_res:.5f}", "resolved_error_over_k_f": f"{err:.5f}",
                                     "k_face_tubes_over_k_f": f"{k['face_tubes']:.5f}",
                                     "k_radical_face_over_k_f": f"{k['radical_face']:.5f}",
                                     "radical_face_minus_resolved_percent":
                                         f"{100 * (k['radical_face'] / k_res - 1):.2f}"})
                        print(*rows[-1].values(), flush=True)
        n_cells = sum(len(f) for f in FIT_CELLS.values())
        for alpha in ALPHAS:
            fitted = [((kind, c), resolved[(kind, c, alpha)], *hashin_shtrikman(alpha, c), 1.0 / n_cells)
                      for kind, fractions in FIT_CELLS.items() for c in fractions]
            at = [r for r in bed_rows if float(r["k_s_over_k_f"]) == alpha]
            fitted += [(("bed", r["bed"]), float(r["k_resolved_over_k_f"]), float(r["hashin_shtrikman_lower_over_k_f"]),
                        float(r["hashin_shtrikman_upper_over_k_f"]), 1.0 / len(at)) for r in at]
            (C0, C1, C2), errors, outside = fit(cases, fitted, alpha)
            fits.append({"k_s_over_k_f": alpha, "C0": f"{C0:.4f}", "C1": f"{C1:.4f}", "C2": f"{C2:.4f}",
                         "cells_min_error_percent": f"{min(errors['cells']):.2f}",
                         "cells_max_error_percent": f"{max(errors['cells']):.2f}",
                         "cells_rms_error_percent": f"{rms(errors['cells']):.2f}",
                         "beds_min_error_percent": f"{min(errors['beds']):.2f}",
                         "beds_max_error_percent": f"{max(errors['beds']):.2f}",
                         "outside_hashin_shtrikman": "; ".join(outside)})
            print(*fits[-1].values(), flush=True)
            if max(abs(x - y) for x, y in zip((C0, C1, C2), compiled[alpha])) > 1.5e-4:  # 4 decimals
                print(f"alpha = {alpha}: the fit differs from the compiled table; update it and run again",
                      file=sys.stderr)
    for out, table in ((OUT, rows), (FIT, fits)):
        with open(out, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
            w.writeheader()
            w.writerows(table)


def run_tpdnet(args):
    return unit_cells.tpdnet(EXE, args)


if __name__ == "__main__":
    main()
