#!/usr/bin/env python3
"""The periodic resolve's k_eff on random periodic beds, beside radical_face and face_tubes, for the face
model's calibration (issue 36) as data/calibration/radical_face.csv is for the unit cells.

Three periodic3d DEM cells of 500 glass spheres (10 kPa): loose (friction 1, radii +-20%), dense (friction 0.05,
+-20%) and polydisperse (friction 0.3, radii +-45%). Each is moved apart by scaling the positions and the box by
1.006 (no contacts: the gas and solid paths alone, the nearest gaps about 0.5% of a diameter), then solved by
`tpdnet resolve` (24 cells per diameter, three levels) in air at 10 MPa and 300 K at k_s/k_f 1.5, 3, 10, 30,
100, 300, 1e4, the networks by `tpdnet run`. Writes data/calibration/random_beds.csv. About 15 minutes on 2 cores.

    python3 scripts/random-bed-references.py [build/tpdnet] [cells per diameter]
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXE = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "tpdnet")
CPD = sys.argv[2] if len(sys.argv) > 2 else "24"
AIR_K = 0.0262  # data/fluids.toml at 300 K
SCALE = 1.006
BEDS = [("loose", 1.0, 0.2, 11), ("dense", 0.05, 0.2, 12), ("polydisperse", 0.3, 0.45, 13)]
CONTRASTS = [1.5, 3.0, 10.0, 30.0, 100.0, 300.0, 1e4]


def run(args):
    return subprocess.run([EXE] + args, check=True, capture_output=True, text=True).stdout


def scene(path, box, k_solid, model=None):
    text = (f'[packing]\nsource = "file"\npath = "{path}"\nperiodic_box_m = [{box[0]!r}, {box[1]!r}, {box[2]!r}]\n'
            f'[solid]\nmaterial = "glass"\nconductivity_W_per_mK = {k_solid!r}\n'
            f'[fluid]\ngas = "air"\npressure_Pa = 1e7\ntemperature_K = 300\n')
    if model:
        text += f'[conduction]\nmodel = "{model}"\n'
    return text + '[boundary]\nkind = "periodic"\n'


def main():
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for name, friction, spread, seed in BEDS:
            dem = os.path.join(work, f"{name}.dem.toml")
            with open(dem, "w") as f:
                f.write(f'[packing]\nsource = "dem"\ngenerator = "periodic3d"\nparticles = 500\nradius_m = 1e-3\n'
                        f'radius_spread = {spread}\nstress_Pa = 1e4\nseed = {seed}\n[solid]\nmaterial = "glass"\n'
                        f'friction_coefficient = {friction}\n')
            run(["pack", dem, "-o", os.path.join(work, f"{name}.csv")])
            summary = json.load(open(os.path.join(work, f"{name}.dem.json")))["dem"]
            box = [SCALE * x for x in summary["periodic_box_m"]]
            apart = os.path.join(work, f"{name}_apart.csv")
            with open(os.path.join(work, f"{name}.csv")) as src, open(apart, "w") as dst:
                dst.write("x_m,y_m,z_m,radius_m\n")
                for r in csv.DictReader(src):
                    dst.write(f"{SCALE * float(r['x_m'])!r},{SCALE * float(r['y_m'])!r},{SCALE * float(r['z_m'])!r},"
                              f"{r['radius_m']}\n")
            for alpha in CONTRASTS:
                k_solid = alpha * AIR_K
                path = os.path.join(work, "s.toml")
                with open(path, "w") as f:
                    f.write(scene(apart, box, k_solid))
                res = json.loads(run(["resolve", path, "--cells-per-diameter", CPD, "--json", "-", "-q"]))
                nets = {}
                for model in ["radical_face", "face_tubes"]:
                    with open(path, "w") as f:
                        f.write(scene(apart, box, k_solid, model))
                    nets[model] = json.loads(run(["run", path, "--json", "-", "-q"]))["k_eff_W_per_mK"]
                k = res["k_eff_W_per_mK"]
                rows.append({
                    "bed": name,
                    "solid_fraction": f"{1.0 - res['porosity']:.4f}",
                    "k_s_over_k_f": alpha,
                    "k_resolved_over_k_f": f"{k / AIR_K:.5f}",
                    "resolved_error_over_k_f": f"{res['k_eff_error_estimate_W_per_mK'] / AIR_K:.5f}",
                    "asymptotic": int(res["asymptotic"]),
                    "hashin_shtrikman_lower_over_k_f": f"{res['hashin_shtrikman_lower_W_per_mK'] / AIR_K:.5f}",
                    "hashin_shtrikman_upper_over_k_f": f"{res['hashin_shtrikman_upper_W_per_mK'] / AIR_K:.5f}",
                    "k_face_tubes_over_k_f": f"{nets['face_tubes'] / AIR_K:.5f}",
                    "k_radical_face_over_k_f": f"{nets['radical_face'] / AIR_K:.5f}",
                    "radical_face_minus_resolved_percent": f"{100.0 * (nets['radical_face'] / k - 1.0):.2f}",
                })
                print(",".join(str(v) for v in rows[-1].values()), flush=True)
    out = os.path.join(ROOT, "data", "calibration", "random_beds.csv")
    with open(out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    print("wrote", out)


if __name__ == "__main__":
    main()
