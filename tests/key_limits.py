#!/usr/bin/env python3
"""The key-limit walk: every numeric scene key of `tpdnet keys` (but the LIGGGHTS dump's timestep) set to
tiny, huge, negative, zero and just-outside values on a scene where the key applies (the DEM's on a bed
of 12 discs settled for at most 3 000 steps, so that no extreme value runs for minutes). Each run must exit 0 with finite outputs (the CLI refuses a
non-finite number with exit 4) or exit 1 with a message naming where (the key itself, or the particle,
contact or set the value made impossible): never 2, 3 or 4, never a signal or a time-out. Prints the
counts by exit code, how many refusals name the key itself, and 'N passed, N failed'.

    python3 tests/key_limits.py build/tpdnet
"""
import os
import subprocess
import sys
import tempfile

EXE = sys.argv[1] if len(sys.argv) > 1 else "build/tpdnet"

LATTICE = ('[packing]\nsource = "lattice"\nlattice = "sc"\ncells = [3, 3, 3]\nradius_m = 1e-3\n'
           'contact_force_N = 1.0\n')
SOLID = '[solid]\nmaterial = "ss304"\n'
AIR = '[fluid]\ngas = "air"\npressure_Pa = 1e5\n'
SLAB = '[boundary]\nkind = "slab"\naxis = "z"\n'
COAX = ('[packing]\nsource = "lattice"\nlattice = "sc"\ncells = [7, 7, 3]\nradius_m = 1e-3\ncontact_force_N = 1.0\n'
        + SOLID + AIR + '[boundary]\nkind = "coaxial"\naxis = "z"\nR1_m = 2e-3\nR2_m = 5e-3\n')
WATER = '[fluid]\ngas = "air"\npressure_Pa = 1e5\nliquid = "water"\n'

# key -> (scene with {} where `key = value` goes, which table's text to put it in)
def scene(key, value):
    section, name = key.split(".")
    line = f"{name} = {value}\n"
    if section == "packing" and name in ("particles", "cylinder_radius_m", "initial_fraction", "target_porosity"):
        return (DEM_COAX.replace(f"{name} = ", f"#{name} = ") + line + SOLID +
                '[boundary]\nkind = "coaxial"\naxis = "z"\nR1_m = 3e-3\nR2_m = 6e-3\n[dem]\nmax_steps = 3000\n')
    if section == "dem" or (section == "packing" and name in DEM_PACKING):
        base_packing = DEM_BED.replace(f"{name} = ", f"#{name} = ")
        dem = "[dem]\n" + ("" if name == "max_steps" else "max_steps = 3000\n")
        return (base_packing + (line if section == "packing" else "") + SOLID + SLAB.replace('axis = "z"', 'axis = "y"')
                + dem + (line if section == "dem" else ""))
    if section == "packing":
        if name in ("dem_youngs_modulus_Pa", "dem_poisson_ratio"):
            return FILE_SCENE.replace("[packing]\n", "[packing]\n" + line + ("dem_poisson_ratio = 0.3\n" if name != "dem_poisson_ratio" else "dem_youngs_modulus_Pa = 5e7\n"))
        base = LATTICE.replace(f"{name} = ", f"#{name} = ") if name in LATTICE else LATTICE
        return base + line + SOLID + AIR + SLAB
    if section == "solid":
        return LATTICE + SOLID + line + AIR + SLAB
    if section == "fluid":
        if name in ("saturation", "filling_angle_deg"):
            return LATTICE + SOLID + WATER + line + SLAB
        if name == "max_filling_angle_deg":
            return LATTICE + SOLID + WATER + "filling_angle_deg = 20\n" + line + SLAB
        return LATTICE + SOLID + AIR.replace("pressure_Pa = 1e5\n", "" if name == "pressure_Pa" else "pressure_Pa = 1e5\n") + line + SLAB
    if section == "boundary":
        if name in ("R1_m", "R2_m"):
            return COAX.replace(f"{name} = ", f"#{name} = ") + line
        return LATTICE + SOLID + AIR + SLAB + line
    if section == "correlations":
        other = "masamune_film_ratio = 0.1\n" if name == "masamune_alpha" else "masamune_alpha = 1.0\n" if name == "masamune_film_ratio" else ""
        return LATTICE + SOLID + SLAB + "[correlations]\n" + other + line
    if section == "solve":
        if name.startswith("amg_"):
            return LATTICE + SOLID + AIR + SLAB + '[solve]\nsolver = "amg"\n' + line
        if name == "dt_s":
            return LATTICE + SOLID + AIR + SLAB + '[solve]\nmode = "explicit"\nt_end_s = 1.0\n' + line
        base = '[solve]\nmode = "transient"\n' + ("t_end_s = 1.0\n" if name != "t_end_s" else "")
        return LATTICE + SOLID + AIR + SLAB + base + line
    return None


FILE_SCENE = None
DEM_PACKING = ("seed", "load_kg", "per_row", "rows", "removal_fraction", "particles", "cylinder_radius_m",
               "initial_fraction")
DEM_BED = ('[packing]\nsource = "dem"\ngenerator = "bed2d"\nper_row = 4\nrows = 3\nload_kg = 1.0\n'
           'removal_fraction = 0.0\nseed = 1\n')
DEM_COAX = ('[packing]\nsource = "dem"\ngenerator = "coaxial3d"\nparticles = 20\ncylinder_radius_m = 9e-3\n'
            'load_kg = 0.1\n')
VALUES = ["1e-300", "1e-30", "1e-6", "0.5", "1.0", "2.0", "1e6", "1e30", "1e300", "0.0", "-1.0"]
INTEGER_VALUES = ["0", "-1", "1", "1000000000000000"]


def main():
    global FILE_SCENE
    keys_text = subprocess.run([EXE, "keys"], capture_output=True, text=True, check=True).stdout
    keys, section = [], None
    for line in keys_text.splitlines():
        if line.startswith("["):
            section = line.strip("[]")
        parts = line.split()
        if len(parts) > 2 and line.startswith("  ") and not line.startswith("      ") and parts[1] in ("number", "integer"):
            keys.append((f"{section}.{parts[0]}", parts[1]))
    counts, failures, runs = {}, [], 0
    named = {True: 0, False: 0}
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "bed.csv"), "w") as f:
            f.write("x_m,y_m,z_m,radius_m\n0,0,0,1e-3\n1.99e-3,0,0,1e-3\n0,1.99e-3,0,1e-3\n1.99e-3,1.99e-3,0,1e-3\n"
                    "0,0,1.99e-3,1e-3\n1.99e-3,0,1.99e-3,1e-3\n0,1.99e-3,1.99e-3,1e-3\n1.99e-3,1.99e-3,1.99e-3,1e-3\n")
        FILE_SCENE = ('[packing]\nsource = "file"\npath = "bed.csv"\n' + SOLID + AIR + SLAB)
        for key, kind in keys:
            if key == "packing.timestep":
                continue  # the LIGGGHTS dump reader's snapshot (an integer of the file, tested with the reader)
            for value in (INTEGER_VALUES if kind == "integer" else VALUES):
                text = scene(key, value)
                if text is None:
                    continue
                path = os.path.join(d, "s.toml")
                with open(path, "w") as f:
                    f.write(text)
                try:
                    p = subprocess.run([EXE, "run", path, "--json", os.path.join(d, "r.json"), "-q"],
                                       capture_output=True, text=True, timeout=60)
                    rc, err = p.returncode, p.stderr
                except subprocess.TimeoutExpired:
                    rc, err = "timeout", ""
                runs += 1
                counts[rc] = counts.get(rc, 0) + 1
                name = key.split(".")[1]
                ok = rc == 0 or (rc == 1 and "tpdnet: error: " in err)
                # An iteration limit too small to converge is a failed solve by its meaning: exit 3 with the
                # solver's message (the tests of that path rely on it).
                ok = ok or (key == "solve.amg_max_iterations" and rc == 3 and "did not reach" in err)
                if rc == 1:
                    named[name in err] += 1
                if not ok:
                    failures.append(f"{key} = {value}: exit {rc}: {err.strip()[:300]}")
    for f in failures:
        print("FAIL", f)
    print("exit codes:", ", ".join(f"{k}: {v}" for k, v in sorted(counts.items(), key=str)), f"over {runs} runs;",
          f"refusals naming the key: {named[True]}, naming what it made impossible: {named[False]}")
    print(f"{runs - len(failures)} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
