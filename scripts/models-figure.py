#!/usr/bin/env python3
"""Every conduction model with a gas path against k_s/k_f on two periodic unit cells, with the resolved
solve's points and the Hashin-Shtrikman bounds: data/figures/models_3d.png and models_3d.csv.

The cells are the simple cubic lattice at solid fraction 0.5 and the face-centred cubic at 0.6 (equal
spheres apart, radius 0.5 mm), in air at 10 MPa and 300 K (continuum: the resolve's gas), the solid's
conductivity varied. On a unit cell `tpdnet resolve` is exact to its error estimate (0.1-0.5% here), so
each network's distance from the resolved points is its own error; Kushch's multipole values (Kushch,
Micromechanics of Composites, Elsevier 2013, Tables 3.1-3.3, as in tests/test_resolve.cpp) are drawn where
the tables have these cells. The bounds: Hashin & Shtrikman, J. Appl. Phys. 33 (1962) 3125.

    python3 scripts/models-figure.py [build/tpdnet] [out folder, default data/figures]

About two minutes (the resolves). Needs python3-matplotlib (scripts/install-deps.sh installs it). Models
without pairs apart (vargas2002, the peers' contact laws) conduct nothing across cells of spheres apart
and are left out (said on stderr).
"""
import csv
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from unit_cells import K_AIR, hashin_shtrikman, scene  # noqa: E402
import unit_cells  # noqa: E402

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

EXE = sys.argv[1] if len(sys.argv) > 1 else "build/tpdnet"
OUT = sys.argv[2] if len(sys.argv) > 2 else "data/figures"
CELLS = [("sc", 0.5), ("fcc", 0.6)]
ALPHAS = [1.5, 3.0, 10.0, 30.0, 100.0, 300.0, 1e3, 3e3, 1e4]


def kushch_values():
    """Kushch's exact values for CELLS at finite contrasts, {(lattice, c): [(ratio, k/k_m)]}, from the one table
    data/reference/kushch2013.csv (its source in its header)."""
    table = {}
    with open("data/reference/kushch2013.csv") as f:
        for row in csv.DictReader(line for line in f if not line.startswith("#")):
            cell, ratio = (row["lattice"], float(row["solid_fraction"])), float(row["conductivity_ratio"])
            if cell in CELLS and ratio < 1e6:
                table.setdefault(cell, []).append((ratio, float(row["k_over_km"])))
    return table


KUSHCH = kushch_values()


def gas_models():
    """The models `tpdnet models` lists with a gas path, in its order, and the default's name."""
    text = subprocess.run([EXE, "models"], capture_output=True, text=True, check=True).stdout
    models, name, default = [], None, None
    for line in text.splitlines():
        if line and not line.startswith(" "):
            name = line.split()[0]
            if "(default)" in line:
                default = name
        elif name and line.strip().startswith("paths") and "gas" in line:
            models.append(name)
    return models, default








def main():
    models, default = gas_models()
    rows = []
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "cell.toml")
        for kind, c in CELLS:
            for alpha in ALPHAS:
                lower, upper = hashin_shtrikman(alpha, c)
                with open(path, "w") as f:
                    f.write(scene(kind, c, alpha, models[0]))
                res = run_tpdnet(["resolve", path, "-q"])
                k_res = res["k_eff_W_per_mK"] / K_AIR
                rows.append([kind, c, alpha, "resolved", k_res, res["k_eff_error_estimate_W_per_mK"] / K_AIR])
                rows.append([kind, c, alpha, "hashin_shtrikman_lower", lower, ""])
                rows.append([kind, c, alpha, "hashin_shtrikman_upper", upper, ""])
                for model in models:
                    with open(path, "w") as f:
                        f.write(scene(kind, c, alpha, model))
                    try:
                        k = run_tpdnet(["run", path])["k_eff_W_per_mK"] / K_AIR
                    except RuntimeError as e:  # a model without pairs apart cannot conduct across these cells
                        if alpha == ALPHAS[0]:
                            print(f"{model} on {kind} {c}: {e}", file=sys.stderr)
                        continue
                    rows.append([kind, c, alpha, model, k, ""])
                print(kind, c, alpha, f"resolved {k_res:.4f}", flush=True)
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "models_3d.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["lattice", "solid_fraction", "k_s_over_k_f", "series", "k_eff_over_k_f", "error_over_k_f"])
        w.writerows([[r[0], r[1], r[2], r[3], f"{r[4]:.6g}", f"{r[5]:.3g}" if r[5] != "" else ""] for r in rows])

    fig, axes = plt.subplots(1, 2, figsize=(12, 5.2))
    for ax, (kind, c) in zip(axes, CELLS):
        def series(name):
            return [(r[2], r[4]) for r in rows if r[0] == kind and r[1] == c and r[3] == name]

        lo, hi = series("hashin_shtrikman_lower"), series("hashin_shtrikman_upper")
        ax.fill_between([x for x, _ in lo], [y for _, y in lo], [y for _, y in hi], color="0.9",
                        label="Hashin-Shtrikman bounds")
        ax.plot([x for x, _ in lo], [y for _, y in lo], color="0.5", lw=1)
        ax.plot([x for x, _ in hi], [y for _, y in hi], color="0.5", lw=1)
        for model in models:
            s = series(model)
            if not s:
                continue
            ax.plot([x for x, _ in s], [y for _, y in s], marker="o", ms=3, lw=1.5,
                    label=model + (" (default)" if model == default else ""))
        s = series("resolved")
        ax.plot([x for x, _ in s], [y for _, y in s], "ks", ms=7, mfc="none", mew=1.5, label="tpdnet resolve")
        if (kind, c) in KUSHCH:
            ax.plot(*zip(*KUSHCH[(kind, c)]), "k*", ms=11, label="Kushch 2013 (multipole)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(1.0, 1.3 * max(y for _, y in series("resolved")) * 4)
        ax.set_xlabel("k_s / k_f")
        ax.set_ylabel("k_eff / k_f")
        ax.set_title(f"{kind} unit cell, solid fraction {c}, air at 10 MPa")
        ax.grid(True, which="both", color="0.92")
    axes[0].legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "models_3d.png"), dpi=110)


def run_tpdnet(args):
    return unit_cells.tpdnet(EXE, args)


if __name__ == "__main__":
    main()
