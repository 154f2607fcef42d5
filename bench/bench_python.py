"""Model.k_eff after a pressure change against one fresh `tpdnet run` process, as ratios in one run, on
two 3-D beds of 1e4 spheres: the 22 x 22 x 21 simple cubic steel lattice (r = 2.5 mm, 3.7 N per contact,
air) and the shipped DEM bed data/scenes/coaxial3d_ss304_10kg_air.toml (vargas2002, as the scene names, and
the 3-D default radical_face, whose Model keeps each face's quadrature points between queries). On the lattice every contact is
alike, so a pressure change scales all conductances and leaves the temperatures as they were (CG on the
kept factor needs no iteration); the DEM bed is the honest case.

    PYTHONPATH=build/python python3 bench/bench_python.py [build/tpdnet] [repeats]

Prints the medians in ms and the ratios (issue 16's target: Model.k_eff >= 20x faster than a process).
"""
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import tpdnet

exe = sys.argv[1] if len(sys.argv) > 1 else "build/tpdnet"
repo = pathlib.Path(__file__).resolve().parent.parent
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 15
toml = """name = "sc22-steel-air"
[packing]
source = "lattice"
lattice = "sc"
cells = [22, 22, 21]
radius_m = 2.5e-3
contact_force_N = 3.7
[solid]
material = "ss304"
[fluid]
gas = "air"
pressure_Pa = 101325.0
[boundary]
kind = "slab"
axis = "z"
"""


def measure(name, path):
    """Alternating a fresh process and a Model.k_eff, so that machine noise falls on both alike."""
    process_s, model_s = [], []
    scene = tpdnet.Scene.from_toml(str(path))
    t0 = time.perf_counter()
    model = tpdnet.Model(scene)
    build_s = time.perf_counter() - t0
    pressures = [1e2, 1e3, 1e4, 1e5]
    for k in range(repeats):
        t0 = time.perf_counter()
        subprocess.run([exe, "run", str(path), "-q"], check=True, stdout=subprocess.DEVNULL)
        process_s.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        model.k_eff(pressure_Pa=pressures[k % len(pressures)])
        model_s.append(time.perf_counter() - t0)
    p, m = statistics.median(process_s), statistics.median(model_s)
    print(f"{name} ({repeats} each, medians): fresh `tpdnet run` process {1e3 * p:.1f} ms; "
          f"Model.k_eff after a pressure change {1e3 * m:.2f} ms (Model built once in {1e3 * build_s:.1f} ms); "
          f"ratio {p / m:.1f}x")


shipped = repo / "data" / "scenes" / "coaxial3d_ss304_10kg_air.toml"
with tempfile.TemporaryDirectory() as d:
    path = pathlib.Path(d) / "sc22.toml"
    path.write_text(toml)
    measure("1e4 sc lattice", path)
    measure("1e4 DEM bed (coaxial3d_ss304_10kg_air)", shipped)
    # The same scene with the default model, its packing's paths made absolute for the copy.
    default = pathlib.Path(d) / "coaxial3d_auto.toml"
    text = shipped.read_text().replace('model = "vargas2002"', 'model = "auto"')
    default.write_text(text.replace('"../packings/', '"' + str(repo / "data" / "packings") + "/"))
    measure("1e4 DEM bed, default model radical_face", default)
