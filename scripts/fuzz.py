#!/usr/bin/env python3
"""Mutation fuzzer for the tpdnet command line.

Mutates seed scenes, packing CSVs, contact files and LIGGGHTS dumps (numbers to extremes, keys and
lines dropped or repeated, names swapped, files truncated), runs `tpdnet run|sweep|pack` on each case
in a fresh folder, and counts the outcomes. A case is a BUG when the process dies of a signal, exits 4
(internal error), exceeds the time limit, leaves a file behind after a failure, writes a non-finite
number, or reports a steady temperature outside [cold_K, hot_K]. A DEM scene over the time limit is
counted as slow_dem, not a bug (a mutated scene may ask for a bed of 1e4+ spheres, which settles for
minutes by design). Exit status: 1 when any bug was found.

  python3 scripts/fuzz.py --tpdnet build/tpdnet --cases 200 --seed 1          # the suite's short run
  python3 scripts/fuzz.py --tpdnet build/tpdnet --cases 5000 --keep out/fuzz  # a long campaign

Each bug is saved under --keep (one folder per case with its files and command) to reproduce it.
"""
import argparse
import collections
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

HEX_SCENE = """name = "hex"
[packing]
source = "lattice"
lattice = "hex2d"
cells = [9, 12]
radius_m = 3e-3
contact_force_N = 3.0
[solid]
material = "ss304"
[fluid]
gas = "air"
pressure_Pa = 1000.0
[boundary]
kind = "slab"
axis = "y"
hot_K = 310
cold_K = 300
"""

SC_SCENE = """name = "sc"
[packing]
source = "lattice"
lattice = "sc"
cells = [5, 4, 6]
radius_m = 1e-3
contact_force_N = 2.0
[solid]
material = "glass"
[fluid]
gas = "helium"
pressure_Pa = 101325.0
[boundary]
kind = "slab"
axis = "z"
hot_K = 320
cold_K = 300
[correlations]
zbs_shape_factor = 1.25
"""

FILE_SCENE = """name = "file"
[packing]
source = "file"
path = "bed.csv"
contacts = "bed.contacts.csv"
[solid]
material = "ss304"
[fluid]
gas = "vacuum"
liquid = "water"
filling_angle_deg = 20.0
[boundary]
kind = "slab"
axis = "z"
hot_K = 310
cold_K = 300
"""

DUMP_SCENE = """name = "dump"
[packing]
source = "file"
format = "liggghts"
path = "atoms.dump"
contacts = "pairs.dump"
[solid]
material = "glass"
[boundary]
kind = "slab"
axis = "z"
hot_K = 310
cold_K = 300
"""

DEM_SCENE = """name = "dem"
[packing]
source = "dem"
generator = "bed2d"
per_row = 6
rows = 5
radius_m = 3e-3
load_kg = 1.0
seed = 3
[dem]
max_steps = 200000
[solid]
material = "ss304"
[boundary]
kind = "slab"
axis = "y"
hot_K = 310
cold_K = 300
"""

SOLVE_TABLES = [
    "",
    "[solve]\nmode = \"transient\"\nt_end_s = 200.0\noutput_times_s = [0, 100]\n",
    "[solve]\nmode = \"transient\"\nuntil_steady = true\nrtol = 1e-5\n",
    "[solve]\nmode = \"explicit\"\nt_end_s = 20.0\nexplicit_form = \"linear\"\n",
    "[solve]\nmode = \"explicit\"\nt_end_s = 20.0\nuntil_steady = true\nmax_steps = 200000\n",
    "[solve]\nsolver = \"amg\"\namg_tolerance = 1e-10\n",
    "[solve]\nsolver = \"cholmod\"\nordering = \"natural\"\n",
]

CONDUCTION_TABLES = [
    "",
    "[conduction]\nmodel = \"gap_integral\"\n",
    "[conduction]\nmodel = \"voronoi_core\"\ninterior = \"cylinder\"\n",
    "[conduction]\nmodel = \"batchelor_obrien\"\n",
    "[conduction]\nmodel = \"liggghts\"\n",
    "[conduction]\nmodel = \"lammps_radius\"\ninterior = \"none\"\n",
]

EXTREMES = ["0", "-1", "1", "0.5", "-0.0", "1e-300", "1e300", "-1e300", "1.8e308", "nan", "inf", "-inf",
            "1e19", "9223372036854775807", "-9223372036854775808", "3", "2.5e-3", "1e-9", "1e6", "1e12"]
NAMES = ["vacuum", "air", "helium", "co2", "argon", "nitrogen", "water", "glycerin", "ethanol", "ss304", "glass",
         "steady", "transient", "explicit", "sc", "bcc", "fcc", "hex2d", "x", "y", "z", "slab", "coaxial", "auto",
         "amg", "cholmod", "klu", "gmres-cholmod", "gmres-amg", "linear", "exponential", "file", "lattice", "dem", "csv",
         "liggghts", "bed2d", "coaxial3d", "parallel", "perpendicular", "", "unobtainium", "vargas2002",
         "voronoi_core", "gap_integral", "batchelor_obrien", "lammps_radius", "none", "cylinder"]
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?|nan|inf)(?![\w.])")


def chain_csv(rng):
    n = rng.randint(4, 12)
    rows = ["x_m,y_m,z_m,radius_m"]
    for i in range(n):
        rows.append(f"{rng.uniform(-1e-5, 1e-5):.9g},{rng.uniform(-1e-5, 1e-5):.9g},{i * 2e-3:.9g},1e-3")
    contacts = ["i,j,force_N"] + [f"{i},{i + 1},{rng.uniform(0.1, 5):.6g}" for i in range(n - 1)]
    return "\n".join(rows) + "\n", "\n".join(contacts) + "\n"


def dumps(rng):
    n = rng.randint(4, 10)
    atoms = ["ITEM: TIMESTEP", "1000", "ITEM: NUMBER OF ATOMS", str(n), "ITEM: BOX BOUNDS ff ff ff",
             "-0.01 0.01", "-0.01 0.01", "0 0.05", "ITEM: ATOMS id type x y z radius"]
    for i in range(n):
        atoms.append(f"{i + 1} 1 0 0 {i * 2e-3 - i * 1e-6:.9g} 1e-3")
    pairs = ["ITEM: TIMESTEP", "1000", "ITEM: NUMBER OF ENTRIES", str(n - 1), "ITEM: BOX BOUNDS ff ff ff",
             "-0.01 0.01", "-0.01 0.01", "0 0.05", "ITEM: ENTRIES c_p[1] c_p[2] c_p[3] c_p[4] c_p[5] c_p[6] "
             "c_p[7] c_p[8] c_p[9] c_p[10] c_p[11] c_p[12]"]
    for i in range(n - 1):
        pairs.append(f"0 0 {i * 2e-3:.6g} 0 0 {(i + 1) * 2e-3:.6g} {i + 1} {i + 2} 0 0 0 {rng.uniform(0.1, 3):.6g}")
    return "\n".join(atoms) + "\n", "\n".join(pairs) + "\n"


def mutate_text(text, rng, toml):
    lines = text.split("\n")
    for _ in range(rng.randint(1, 3)):
        op = rng.random()
        if not lines:
            break
        k = rng.randrange(len(lines))
        if op < 0.45:  # a number to an extreme or a nearby value
            nums = list(NUMBER.finditer(lines[k]))
            if nums:
                m = rng.choice(nums)
                new = rng.choice(EXTREMES) if rng.random() < 0.7 else repr(float(m.group()) * rng.choice([-1, 0.5, 2, 1e3, 1e-3])) if m.group() not in ("nan", "inf") else "1"
                lines[k] = lines[k][:m.start()] + new + lines[k][m.end():]
        elif op < 0.6 and toml:  # a string to another name
            if '"' in lines[k]:
                lines[k] = re.sub(r'"[^"]*"', '"' + rng.choice(NAMES) + '"', lines[k], count=1)
        elif op < 0.7:
            del lines[k]
        elif op < 0.78:
            lines.insert(k, lines[k])
        elif op < 0.84:
            lines[k] = ""
        elif op < 0.9:
            lines = lines[: rng.randrange(len(lines) + 1)]
        elif op < 0.95:
            j = rng.randrange(len(lines))
            lines[k], lines[j] = lines[j], lines[k]
        else:
            lines.insert(k, rng.choice(["garbage = 1", "[extra]", "x = ", ",,,,", "ITEM: TIMESTEP", "# comment", "\t"]))
    return "\n".join(lines)


def make_case(rng):
    """Returns (files, args, outputs): the case's files, the command's arguments and the outputs it asks for."""
    kind = rng.choice(["hex", "hex", "sc", "file", "dump", "dem"])
    files = {}
    scene = {"hex": HEX_SCENE, "sc": SC_SCENE, "file": FILE_SCENE, "dump": DUMP_SCENE, "dem": DEM_SCENE}[kind]
    if kind != "dem":
        scene += rng.choice(SOLVE_TABLES)
    scene += rng.choice(CONDUCTION_TABLES)
    if kind == "file":
        files["bed.csv"], files["bed.contacts.csv"] = chain_csv(rng)
    if kind == "dump":
        files["atoms.dump"], files["pairs.dump"] = dumps(rng)
    targets = ["scene.toml"] + [f for f in files]
    for _ in range(rng.choice([1, 1, 2])):
        t = rng.choice(targets)
        text = scene if t == "scene.toml" else files[t]
        text = mutate_text(text, rng, t.endswith(".toml"))
        if t == "scene.toml":
            scene = text
        else:
            files[t] = text
    files["scene.toml"] = scene
    command = rng.random()
    if kind == "dem" and command < 0.5:
        return files, ["pack", "scene.toml", "-o", "packed.csv"], ["packed.csv", "packed.contacts.csv", "packed.dem.json"]
    if command < 0.15 and kind in ("hex", "sc"):
        key = rng.choice(["fluid.pressure_Pa", "fluid.temperature_K", "packing.contact_force_N", "boundary.hot_K",
                          "fluid.accommodation"])
        a, b = rng.choice(["1", "1e-300", "0", "-5", "100", "1e300"]), rng.choice(["1e5", "1e300", "2", "nan", "10"])
        spacing = rng.choice(["--log", "--lin"])
        return files, ["sweep", "scene.toml", "--param", key, spacing, f"{a}:{b}:{rng.choice(['3', '2', '1', '0.5'])}",
                       "--no-plot", "--out", "sw"], ["sw.csv"]
    args = ["run", "scene.toml", "-q", "--json", "result.json", "--temperatures", "t.csv", "--contacts", "c.csv"]
    outputs = ["result.json", "t.csv", "c.csv"]
    if "transient" in scene or "explicit" in scene:
        args += ["--out", "od"]
        outputs.append("od")
    return files, args, outputs


NON_FINITE = re.compile(r"(?<![\w])(nan|-nan|inf|-inf|NaN|Infinity)(?![\w])")


def check(case_dir, files, outputs, rc, scene_text):
    """Returns the bug's name, or None."""
    present = set(os.listdir(case_dir)) - set(files) - {"stderr.txt"}
    if rc in (1, 2, 3):
        return "leftover" if present else None
    if rc != 0:
        return "signal" if rc < 0 else f"exit{rc}"
    for name in outputs:
        path = os.path.join(case_dir, name)
        if not os.path.exists(path):
            continue
        paths = [os.path.join(path, f) for f in os.listdir(path)] if os.path.isdir(path) else [path]
        for p in paths:
            with open(p, errors="replace") as f:
                if NON_FINITE.search(f.read()):
                    return "nonfinite"
    result = os.path.join(case_dir, "result.json")
    temps = os.path.join(case_dir, "t.csv")
    if os.path.exists(result) and os.path.exists(temps):
        r = json.load(open(result))
        if r.get("mode") == "steady":
            hot, cold = r["scene"]["boundary"]["hot_K"], r["scene"]["boundary"]["cold_K"]
            slack = 1e-9 * abs(hot - cold) + 1e-12 * abs(hot)
            with open(temps) as f:
                header = f.readline().strip().split(",")
                col = header.index("temperature_K")
                for line in f:
                    t = float(line.split(",")[col])
                    if not (cold - slack <= t <= hot + slack):
                        return "out_of_range"
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--tpdnet", default="build/tpdnet")
    ap.add_argument("--cases", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=20.0, help="seconds per case")
    ap.add_argument("--keep", help="folder to save the files of every bug into")
    args = ap.parse_args()
    exe = os.path.abspath(args.tpdnet)
    rng = random.Random(args.seed)
    outcomes = collections.Counter()
    bugs = []
    terminal = sys.stderr.isatty()
    start = time.time()
    root = tempfile.mkdtemp(prefix="tpdnet-fuzz-")
    env = dict(os.environ, OMP_NUM_THREADS="1")
    try:
        for case in range(args.cases):
            files, cli, outputs = make_case(rng)
            case_dir = os.path.join(root, f"case{case}")
            os.makedirs(case_dir)
            for name, text in files.items():
                with open(os.path.join(case_dir, name), "w") as f:
                    f.write(text)
            try:
                with open(os.path.join(case_dir, "stderr.txt"), "w") as err:
                    p = subprocess.run([exe] + cli, cwd=case_dir, stdout=subprocess.DEVNULL, stderr=err,
                                       timeout=args.timeout, env=env)
                rc = p.returncode
                bug = check(case_dir, list(files), outputs, rc, files["scene.toml"])
            except subprocess.TimeoutExpired:
                # A mutated DEM scene may ask for a large bed (rows = 5000: 30 000 spheres), which takes
                # minutes by design; any other time-out is a hang.
                dem = 'source = "dem"' in files["scene.toml"]
                rc, bug = ("slow_dem", None) if dem else ("timeout", "timeout")
            label = {0: "ok", 1: "input_error", 2: "usage_error", 3: "solver_failed"}.get(rc, str(rc))
            outcomes[bug or label] += 1
            if bug:
                with open(os.path.join(case_dir, "stderr.txt"), errors="replace") as f:
                    message = f.read().strip().splitlines()[-1:] or [""]
                bugs.append((case, bug, " ".join(cli), message[0]))
                if args.keep:
                    dest = os.path.join(args.keep, f"case{case}_{bug}")
                    shutil.rmtree(dest, ignore_errors=True)
                    shutil.copytree(case_dir, dest)
                    with open(os.path.join(dest, "command.txt"), "w") as f:
                        f.write("tpdnet " + " ".join(cli) + "\n")
            shutil.rmtree(case_dir, ignore_errors=True)
            if terminal:
                print(f"\rfuzz: {case + 1}/{args.cases} cases, {len(bugs)} bugs", end="", file=sys.stderr, flush=True)
    finally:
        shutil.rmtree(root, ignore_errors=True)
    if terminal:
        print(file=sys.stderr)
    summary = ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items()))
    print(f"fuzz: {args.cases} cases (seed {args.seed}) in {time.time() - start:.1f} s: {summary}")
    for case, bug, cli, message in bugs[:50]:
        print(f"BUG case {case}: {bug}: tpdnet {cli}: {message}")
    return 1 if bugs else 0


if __name__ == "__main__":
    sys.exit(main())
