"""Periodic random beds of glass spheres for the face model's calibration and its held-out check
(random-bed-references.py, calibrate-radical-face.py): packed by `tpdnet pack` (periodic3d, 500 spheres,
10 kPa), then moved apart by scaling positions and box by SCALE (no contacts: the gas and solid paths alone,
the nearest gaps about 0.5% of a diameter); the scenes that solve them in air at 10 MPa and 300 K."""
import csv
import json
import os
import subprocess

from unit_cells import held_factors

AIR_K = 0.0262  # data/fluids.toml at 300 K
SCALE = 1.006
# name, friction, radius spread, seed, role: "fit" beds enter the calibration, the "held-out" one never does.
BEDS = [("loose", 1.0, 0.2, 11, "fit"), ("dense", 0.05, 0.2, 12, "fit"), ("polydisperse", 0.3, 0.45, 13, "fit"),
        ("held_out", 0.15, 0.3, 14, "held-out")]
HELD_OUT_CSV = os.path.join("data", "calibration", "held_out_bed.csv")


def pack(exe, work, name, friction, spread, seed):
    """Packs one bed and writes it apart; returns (its CSV path, its periodic box in m)."""
    dem = os.path.join(work, f"{name}.dem.toml")
    with open(dem, "w") as f:
        f.write(f'[packing]\nsource = "dem"\ngenerator = "periodic3d"\nparticles = 500\nradius_m = 1e-3\n'
                f'radius_spread = {spread}\nstress_Pa = 1e4\nseed = {seed}\n[solid]\nmaterial = "glass"\n'
                f'friction_coefficient = {friction}\n')
    subprocess.run([exe, "pack", dem, "-o", os.path.join(work, f"{name}.csv")], check=True, capture_output=True)
    with open(os.path.join(work, f"{name}.dem.json")) as f:
        box = [SCALE * x for x in json.load(f)["dem"]["periodic_box_m"]]
    apart = os.path.join(work, f"{name}_apart.csv")
    with open(os.path.join(work, f"{name}.csv")) as src, open(apart, "w") as dst:
        dst.write("x_m,y_m,z_m,radius_m\n")
        for r in csv.DictReader(src):
            dst.write(f"{SCALE * float(r['x_m'])!r},{SCALE * float(r['y_m'])!r},{SCALE * float(r['z_m'])!r},"
                      f"{r['radius_m']}\n")
    return apart, box


def scene(path, box, alpha, model=None, factors=None):
    """The bed at k_s = alpha k_air, periodic; factors: radical_face's (C0, C1, C2) held by [conduction]."""
    text = (f'[packing]\nsource = "file"\npath = "{path}"\nperiodic_box_m = [{box[0]!r}, {box[1]!r}, {box[2]!r}]\n'
            f'[solid]\nmaterial = "glass"\nconductivity_W_per_mK = {alpha * AIR_K!r}\n'
            f'[fluid]\ngas = "air"\npressure_Pa = 1e7\ntemperature_K = 300\n')
    if model:
        text += f'[conduction]\nmodel = "{model}"\n'
        if factors:
            text += held_factors(factors)
    return text + '[boundary]\nkind = "periodic"\n'
