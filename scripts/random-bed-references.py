#!/usr/bin/env python3
"""The periodic resolve's k_eff on random periodic beds, beside radical_face and face_tubes, for the face
model's calibration (issue 36) as data/calibration/radical_face.csv is for the unit cells.

Four periodic3d DEM cells of 500 glass spheres (random_beds.py): loose (friction 1, radii +-20%), dense
(friction 0.05, +-20%), polydisperse (friction 0.3, +-45%) enter the calibration; held_out (friction 0.15, +-30%)
never does, and is written with its scene to data/calibration/held_out_bed.{csv,toml} for the test that checks
the fit on it. Each is solved apart by `tpdnet resolve` (24 cells per diameter, three levels) in air at 10 MPa and
300 K at k_s/k_f 1.5, 3, 10, 30, 100, 300, 1e3, 1e4 (30 and 300 are never fitted), the networks by `tpdnet run`
as compiled. Writes data/calibration/random_beds.csv. About 25 minutes on 2 cores;
--reuse-resolved takes the resolved values from the existing rows (after a change of the network side only).

    python3 scripts/random-bed-references.py [build/tpdnet] [cells per diameter] [--reuse-resolved]
"""
import csv
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from random_beds import AIR_K, BEDS, HELD_OUT_CSV, pack, scene  # noqa: E402
from unit_cells import tpdnet  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ARGS = [a for a in sys.argv[1:] if not a.startswith("--")]
EXE = ARGS[0] if ARGS else os.path.join(ROOT, "build", "tpdnet")
CPD = ARGS[1] if len(ARGS) > 1 else "24"
REUSE = "--reuse-resolved" in sys.argv[1:]
OUT = os.path.join(ROOT, "data", "calibration", "random_beds.csv")
CONTRASTS = [1.5, 3.0, 10.0, 30.0, 100.0, 300.0, 1e3, 1e4]
RESOLVED = ["solid_fraction", "k_resolved_over_k_f", "resolved_error_over_k_f", "asymptotic",
            "hashin_shtrikman_lower_over_k_f", "hashin_shtrikman_upper_over_k_f"]


def run_json(args):
    return tpdnet(EXE, args + ["-q"])


def write_held_out(apart, box):
    shutil.copyfile(apart, os.path.join(ROOT, HELD_OUT_CSV))
    with open(os.path.join(ROOT, HELD_OUT_CSV[:-4] + ".toml"), "w") as f:
        f.write("# The held-out periodic random bed of the face model's calibration (scripts/random-bed-references.py;\n"
                "# its resolved k_eff in random_beds.csv): 500 glass spheres apart, in air at 10 MPa. Give the solid's\n"
                "# conductivity_W_per_mK under [solid] for another contrast.\n"
                + scene(os.path.basename(HELD_OUT_CSV), box, 10.0).replace(
                    f"conductivity_W_per_mK = {10.0 * AIR_K!r}\n", ""))


def main():
    previous = {}
    if REUSE:
        with open(OUT) as f:
            previous = {(r["bed"], float(r["k_s_over_k_f"])): r for r in csv.DictReader(f)}
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for name, friction, spread, seed, role in BEDS:
            apart, box = pack(EXE, work, name, friction, spread, seed)
            if role == "held-out":
                write_held_out(apart, box)
            for alpha in CONTRASTS:
                path = os.path.join(work, "s.toml")
                row = {"bed": name, "role": role, "k_s_over_k_f": alpha}
                if (name, alpha) in previous:
                    row.update({key: previous[(name, alpha)][key] for key in RESOLVED})
                else:
                    with open(path, "w") as f:
                        f.write(scene(apart, box, alpha))
                    res = run_json(["resolve", path, "--cells-per-diameter", CPD])
                    row.update({
                        "solid_fraction": f"{1.0 - res['porosity']:.4f}",
                        "k_resolved_over_k_f": f"{res['k_eff_W_per_mK'] / AIR_K:.5f}",
                        "resolved_error_over_k_f": f"{res['k_eff_error_estimate_W_per_mK'] / AIR_K:.5f}",
                        "asymptotic": int(res["asymptotic"]),
                        "hashin_shtrikman_lower_over_k_f": f"{res['hashin_shtrikman_lower_W_per_mK'] / AIR_K:.5f}",
                        "hashin_shtrikman_upper_over_k_f": f"{res['hashin_shtrikman_upper_W_per_mK'] / AIR_K:.5f}"})
                for model in ["face_tubes", "radical_face"]:
                    with open(path, "w") as f:
                        f.write(scene(apart, box, alpha, model))
                    row[f"k_{model}_over_k_f"] = f"{run_json(['run', path])['k_eff_W_per_mK'] / AIR_K:.5f}"
                k_res = float(row["k_resolved_over_k_f"])
                row["radical_face_minus_resolved_percent"] = \
                    f"{100.0 * (float(row['k_radical_face_over_k_f']) / k_res - 1.0):.2f}"
                rows.append(row)
                print(",".join(str(v) for v in row.values()), flush=True)
    with open(OUT, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["bed", "role", "solid_fraction", "k_s_over_k_f"] + RESOLVED[1:] +
                           ["k_face_tubes_over_k_f", "k_radical_face_over_k_f", "radical_face_minus_resolved_percent"])
        w.writeheader()
        w.writerows(rows)
    print("wrote", OUT)


if __name__ == "__main__":
    main()
