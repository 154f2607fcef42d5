#!/usr/bin/env python3
"""Calibration of the radical_face model's spreading factor C = C0 + C1 * (the face's share outside the
spheres' shadows) on tpdnet's own resolved solve.

For each periodic unit cell (sc, bcc, fcc of equal spheres apart, solid fraction c: four spacings and two
nearly touching, gaps of 1% and 0.1% of the radius) in continuum air (10 MPa, 300 K) and each contrast
alpha = k_s/k_f, runs `tpdnet resolve` (the reference, Richardson extrapolated, with its error estimate)
and `tpdnet run` on a 3^3 periodic block with the factor held by [conduction] face_factor_base and
face_factor_outside. At each contrast (C0, C1) minimise the relative errors' sum of squares over the
eighteen cells with every cell's k_eff inside its Hashin-Shtrikman bounds (no mixture of the two phases
conducts outside them) where that is possible (not at k_s/k_f = 1.5, where their band, 0.3%, is narrower
than the model's spread over the cells: there the free fit, and the cells outside are listed): Gauss-Newton, the network's k_eff linearised in (C0, C1) by differences (it is
linear but for the spheres' resistance in series with the spreading tubes), each step the constrained
linear least squares, until the factors move less than 1e-5.

Writes data/calibration/radical_face.csv (per cell and contrast: the resolved k with its error, face_tubes'
and radical_face's k, radical_face's error; radical_face as compiled) and
data/calibration/radical_face_fit.csv (C0, C1 per contrast and the fit's worst and rms errors). When the
fit differs from the compiled table the script says so: copy it into radical_face_spreading_factor
(src/physics/conduction/face_tubes.cpp; test_face_model holds the two equal), rebuild and run again.
No measured bed enters.

    python3 scripts/calibrate-radical-face.py [build/tpdnet] [--reuse-resolved]

--reuse-resolved takes the resolved values from the existing rows instead of running the resolve
(minutes), for a refit after a change of the network side only; cells without a row are resolved.
"""
import csv
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from unit_cells import K_AIR, hashin_shtrikman, scene  # noqa: E402
import unit_cells  # noqa: E402

ARGS = [a for a in sys.argv[1:] if not a.startswith("--")]
EXE = ARGS[0] if ARGS else "build/tpdnet"
REUSE = "--reuse-resolved" in sys.argv[1:]
OUT = "data/calibration/radical_face.csv"
FIT = "data/calibration/radical_face_fit.csv"
# Touching solid fractions pi/6, pi sqrt(3)/8, pi sqrt(2)/6; the last two cells of each lattice are nearly
# touching, gaps of 1% and 0.1% of the radius (the beds' regime; c = c_touching / (1 + gap / 2R)^3).
TOUCHING = {"sc": math.pi / 6, "bcc": math.pi * math.sqrt(3) / 8, "fcc": math.pi * math.sqrt(2) / 6}
NEAR_GAPS = [0.01, 0.001]
CELLS = {kind: fractions + [round(TOUCHING[kind] / (1 + g / 2) ** 3, 6) for g in NEAR_GAPS]
         for kind, fractions in {"sc": [0.3, 0.45, 0.5, 0.52], "bcc": [0.3, 0.5, 0.6, 0.66],
                                 "fcc": [0.3, 0.5, 0.6, 0.7]}.items()}
ALPHAS = [1.5, 3.0, 10.0, 100.0, 1e3, 1e4]






def compiled_factors():
    with open(FIT) as f:
        return {float(r["k_s_over_k_f"]): (float(r["C0"]), float(r["C1"])) for r in csv.DictReader(f)}




def constrained_least_squares(rows):
    """(C0, C1) minimising sum ((k0 + J0 C0 + J1 C1) / k_res - 1)^2 with every cell's k inside its
    Hashin-Shtrikman bounds: a convex problem in two unknowns, so its optimum is the free minimum, or the
    minimum on one bound's line, or a corner of two lines; each candidate is tried and the feasible best kept.
    rows: (k_res, k0, J0, J1, lower, upper), k = k0 + J0 C0 + J1 C1 (units of k_f)."""
    def cost(C):
        return sum(((k0 + C[0] * E + C[1] * F) / k_res - 1.0) ** 2 for k_res, k0, E, F, _, _ in rows)

    def feasible(C):
        return all(lo - 1e-12 <= k0 + C[0] * E + C[1] * F <= hi + 1e-12 for _, k0, E, F, lo, hi in rows)

    a11 = a12 = a22 = b1 = b2 = 0.0
    for k_res, k0, E, F, _, _ in rows:
        x1, x2, y = E / k_res, F / k_res, (k_res - k0) / k_res
        a11, a12, a22, b1, b2 = a11 + x1 * x1, a12 + x1 * x2, a22 + x2 * x2, b1 + x1 * y, b2 + x2 * y
    det = a11 * a22 - a12 * a12
    candidates = [((b1 * a22 - b2 * a12) / det, (a11 * b2 - a12 * b1) / det)]
    lines = [(E, F, bound - k0) for _, k0, E, F, lo, hi in rows for bound in (lo, hi)]  # C0 E + C1 F = rhs
    for E, F, rhs in lines:  # on the line: C = p + t q, q = (-F, E); minimise over t
        p = (rhs * E / (E * E + F * F), rhs * F / (E * E + F * F))
        q = (-F, E)
        qq = a11 * q[0] ** 2 + 2 * a12 * q[0] * q[1] + a22 * q[1] ** 2
        gp = (a11 * p[0] + a12 * p[1] - b1, a12 * p[0] + a22 * p[1] - b2)
        t = -(gp[0] * q[0] + gp[1] * q[1]) / qq if qq > 0 else 0.0
        candidates.append((p[0] + t * q[0], p[1] + t * q[1]))
    for m, (E1, F1, r1) in enumerate(lines):
        for E2, F2, r2 in lines[m + 1:]:
            d = E1 * F2 - E2 * F1
            if abs(d) > 1e-14:
                candidates.append(((r1 * F2 - r2 * F1) / d, (E1 * r2 - E2 * r1) / d))
    good = [C for C in candidates if feasible(C)]
    if not good:  # the bounds' band is narrower than the model's spread (k_s/k_f = 1.5: 0.3%): free fit
        return candidates[0], False
    return min(good, key=cost), True


def network_k(path, kind, c, alpha, factors):
    with open(path, "w") as f:
        f.write(scene(kind, c, alpha, "radical_face", factors))
    return run_tpdnet(["run", path])["k_eff_W_per_mK"] / K_AIR


def fit(path, cells, alpha):
    """Gauss-Newton on (C0, C1) at one contrast; cells: (kind, c, k_res)."""
    C, step = (1.0, 0.5), 1e-3
    for _ in range(8):
        rows = []
        for kind, c, k_res in cells:
            k = network_k(path, kind, c, alpha, C)
            k0 = network_k(path, kind, c, alpha, (C[0] + step, C[1]))
            k1 = network_k(path, kind, c, alpha, (C[0], C[1] + step))
            J0, J1 = (k0 - k) / step, (k1 - k) / step
            rows.append((k_res, k - J0 * C[0] - J1 * C[1], J0, J1, *hashin_shtrikman(alpha, c)))
        new, bounded = constrained_least_squares(rows)
        new = (max(new[0], 1e-3), max(new[1], 0.0))  # the keys' ranges
        moved = max(abs(new[0] - C[0]), abs(new[1] - C[1]))
        C = new
        if moved < 1e-5:
            break
    errors, outside = [], []
    for kind, c, k_res in cells:
        k = network_k(path, kind, c, alpha, C)
        errors.append(100 * (k / k_res - 1))
        lo, hi = hashin_shtrikman(alpha, c)
        if not lo <= k <= hi:
            outside.append(f"{kind} {c} ({100 * (k / (lo if k < lo else hi) - 1):+.3f}% of the bound)")
    if not bounded:
        print(f"alpha = {alpha}: no factors keep every cell inside the Hashin-Shtrikman bounds; least squares "
              f"without them; outside: {', '.join(outside)}", file=sys.stderr)
    return C, errors, outside


def main():
    compiled = compiled_factors()
    previous = {}
    if REUSE:
        with open(OUT) as f:
            for r in csv.DictReader(f):
                key = (r["lattice"], float(r["solid_fraction"]), float(r["k_s_over_k_f"]))
                previous[key] = (float(r["k_resolved_over_k_f"]), float(r["resolved_error_over_k_f"]))
    rows, fits = [], []
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "cell.toml")
        resolved = {}
        for kind, fractions in CELLS.items():
            for c in fractions:
                for alpha in ALPHAS:
                    k = {}
                    for model in ("face_tubes", "radical_face"):
                        with open(path, "w") as f:
                            f.write(scene(kind, c, alpha, model))
                        k[model] = run_tpdnet(["run", path])["k_eff_W_per_mK"] / K_AIR
                    if (kind, c, alpha) in previous:
                        k_res, err = previous[(kind, c, alpha)]
                    else:
                        res = run_tpdnet(["resolve", path, "-q"])
                        k_res = res["k_eff_W_per_mK"] / K_AIR
                        err = res["k_eff_error_estimate_W_per_mK"] / K_AIR
                    resolved[(kind, c, alpha)] = k_res
                    rows.append({"lattice": kind, "solid_fraction": c, "k_s_over_k_f": alpha,
                                 "k_resolved_over_k_f": f"{k_res:.5f}", "resolved_error_over_k_f": f"{err:.5f}",
                                 "k_face_tubes_over_k_f": f"{k['face_tubes']:.5f}",
                                 "k_radical_face_over_k_f": f"{k['radical_face']:.5f}",
                                 "radical_face_minus_resolved_percent": f"{100 * (k['radical_face'] / k_res - 1):.2f}"})
                    print(*rows[-1].values(), flush=True)
        for alpha in ALPHAS:
            cells = [(kind, c, resolved[(kind, c, alpha)]) for kind, fractions in CELLS.items() for c in fractions]
            (C0, C1), errors, outside = fit(path, cells, alpha)
            fits.append({"k_s_over_k_f": alpha, "C0": f"{C0:.4f}", "C1": f"{C1:.4f}",
                         "min_error_percent": f"{min(errors):.2f}", "max_error_percent": f"{max(errors):.2f}",
                         "rms_error_percent": f"{math.sqrt(sum(e * e for e in errors) / len(errors)):.2f}",
                         "outside_hashin_shtrikman": "; ".join(outside)})
            print(*fits[-1].values(), flush=True)
            if abs(C0 - compiled[alpha][0]) > 1.5e-4 or abs(C1 - compiled[alpha][1]) > 1.5e-4:  # 4 decimals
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
