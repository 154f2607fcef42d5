"""The Python module against the CLI, against fresh runs and against exact values (run by ctest)."""

import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

import tpdnet

SOURCE = pathlib.Path(os.environ["TPDNET_SOURCE_DIR"])
EXE = os.environ["TPDNET_EXE"]

# Run-dependent entries of the result JSON (wall times) and the scene's origin, which differ between a
# CLI run and a Python run of the same scene.
VOLATILE = {"timings_s"}

LATTICE = {
    "name": "sc-steel",
    "packing": {"source": "lattice", "lattice": "sc", "cells": [4, 4, 5], "radius_m": 2.5e-3, "contact_force_N": 3.7},
    "solid": {"material": "ss304"},
    "fluid": {"gas": "air", "pressure_Pa": 101325.0},
    "boundary": {"kind": "slab", "axis": "z", "hot_K": 310.0, "cold_K": 300.0},
}


def strip(d):
    return {k: v for k, v in d.items() if k not in VOLATILE}


@pytest.mark.parametrize("scene_file", ["default.toml", "bed2d_ss304_10kg_perpendicular_air.toml",
                                        "coaxial3d_ss304_10kg_air.toml", "seed2d_ss304_helium.toml"])
def test_run_equals_the_cli_json(tmp_path, scene_file):
    path = SOURCE / "data" / "scenes" / scene_file
    out = tmp_path / "r.json"
    args = [EXE, "run", "--json", str(out), "-q"] + ([] if scene_file == "default.toml" else [str(path)])
    subprocess.run(args, check=True)
    cli = json.loads(out.read_text())
    scene = tpdnet.Scene.default() if scene_file == "default.toml" else tpdnet.Scene.from_toml(str(path))
    py = tpdnet.run(scene).to_dict()
    assert strip(py) == strip(cli)


def test_scene_keys_read_and_set_through_the_schema():
    s = tpdnet.Scene(LATTICE)
    assert s.fluid.pressure_Pa == 101325.0
    assert s.fluid.temperature_K == 305.0  # default (hot + cold) / 2, filled in
    assert s.packing.cells == [4, 4, 5]
    s.fluid.pressure_Pa = 100  # an int for a number
    assert s.get("fluid.pressure_Pa") == 100.0
    assert {k["key"] for k in tpdnet.keys()} >= {"fluid.pressure_Pa", "solve.mode", "packing.cells"}
    echo = s.to_dict()
    for k in tpdnet.keys():
        section = echo if not k["section"] else echo[k["section"]]
        assert k["name"] in section, k["key"]


def test_bad_input_raises_with_the_message():
    s = tpdnet.Scene(LATTICE)
    with pytest.raises(tpdnet.InputError, match=r"\[fluid\] pressure_Pa: must not be negative, got -5"):
        s.fluid.pressure_Pa = -5.0
    assert s.fluid.pressure_Pa == 101325.0  # left as it was
    with pytest.raises(ValueError, match=r"no such scene key \(known: fluid.gas, fluid.pressure_Pa"):
        s.fluid.presure_Pa = 1.0
    with pytest.raises(tpdnet.InputError, match=r"\[solve\] mode: mode \"fast\": unknown solve mode"):
        s.solve.mode = "fast"
    with pytest.raises(tpdnet.InputError, match=r"missing required table \[boundary\]"):
        tpdnet.Scene({"packing": LATTICE["packing"]})
    with pytest.raises(tpdnet.InputError, match=r"\[packing\] cells: expected 3 integers"):
        tpdnet.Scene({**LATTICE, "packing": {**LATTICE["packing"], "cells": [4, 4]}})
    bad = s.copy()
    bad.solid.material = "unobtainium"
    with pytest.raises(tpdnet.InputError, match=r"unknown solid \"unobtainium\""):
        tpdnet.run(bad)
    hot = s.copy()
    hot.boundary.hot_K = 290.0
    with pytest.raises(tpdnet.InputError, match=r"hot_K = 290 must exceed cold_K = 300"):
        tpdnet.run(hot)
    with pytest.raises(tpdnet.InputError, match=r"Packing radii_m"):
        tpdnet.Packing(np.zeros((3, 3)), np.ones(2))
    with pytest.raises(tpdnet.InputError, match=r"radius"):
        tpdnet.Packing(np.zeros((2, 3)) + [[0, 0, 0], [1, 0, 0]], np.array([0.5, float("nan")]))


def sc_lattice(n, r):
    """The sc lattice make_lattice builds: spheres of radius r touching, spacing 2r, first at the origin."""
    idx = np.array([(i, j, k) for k in range(n[2]) for j in range(n[1]) for i in range(n[0])], dtype=float)
    return idx * 2.0 * r


def test_a_numpy_packing_round_trips_and_solves_as_the_lattice():
    r = 2.5e-3
    xyz = sc_lattice((4, 4, 5), r)
    bed = tpdnet.Packing(positions_m=xyz, radii_m=np.full(len(xyz), r))
    assert len(bed) == 80
    np.testing.assert_array_equal(bed.positions_m, xyz)
    np.testing.assert_array_equal(bed.radii_m, np.full(80, r))
    assert bed.materials is None and bed.contacts is None
    scene = tpdnet.Scene(LATTICE)
    lattice_k = tpdnet.run(scene).k_eff_W_per_mK
    given_k = tpdnet.run(scene, packing=bed).k_eff_W_per_mK
    assert given_k == pytest.approx(lattice_k, rel=1e-12)
    # The same pairs given as contacts with their force: the same network.
    res = tpdnet.run(scene, packing=bed)
    pairs = np.stack([res.contacts["i"], res.contacts["j"]], axis=1)
    with_contacts = tpdnet.Packing(xyz, np.full(80, r), materials=["ss304"] * 80,
                                   contacts=(pairs, np.full(len(pairs), 3.7)))
    np.testing.assert_array_equal(with_contacts.contacts[0], pairs)
    assert with_contacts.materials == ["ss304"] * 80
    assert tpdnet.run(scene, packing=with_contacts).k_eff_W_per_mK == pytest.approx(lattice_k, rel=1e-12)


def test_temperatures_are_in_input_rows_and_contacts_balance():
    r = tpdnet.run(tpdnet.Scene(LATTICE))
    T = r.temperatures_K
    z = sc_lattice((4, 4, 5), 2.5e-3)[:, 2]
    assert np.all(T[z == z.min()] == 310.0) and np.all(T[z == z.max()] == 300.0)
    # Heat into each free particle sums to zero (Kirchhoff), from the arrays alone.
    c = r.contacts
    H = c["H_c_W_per_K"] + c["H_g_W_per_K"] + c["H_l_W_per_K"]
    q = H * (T[c["i"]] - T[c["j"]])
    net = np.zeros(len(T))
    np.add.at(net, c["i"], -q)
    np.add.at(net, c["j"], q)
    free = (z > z.min()) & (z < z.max())
    assert np.max(np.abs(net[free])) < 1e-9 * np.max(np.abs(q))


def test_model_after_changes_equals_a_fresh_run():
    scene = tpdnet.Scene(LATTICE)
    m = tpdnet.Model(scene)
    for key, value in [("fluid.pressure_Pa", 1e3), ("packing.contact_force_N", 10.0), ("boundary.hot_K", 350.0),
                       ("fluid.pressure_Pa", 5.0)]:
        fresh = scene.copy().set(key, value)
        assert m.k_eff(**{key.split(".")[1]: value}) == pytest.approx(tpdnet.run(fresh).k_eff_W_per_mK, rel=1e-12)
    assert m.analyses == 1
    with pytest.raises(tpdnet.InputError, match="not a sweepable scene key"):
        m.k_eff(radius_m=1.0)


def test_sweep_equals_the_model():
    scene = tpdnet.Scene(LATTICE)
    values = np.logspace(0, 5, 6)
    sw = tpdnet.sweep(scene, "fluid.pressure_Pa", values)
    m = tpdnet.Model(scene)
    np.testing.assert_allclose(sw["k_eff_W_per_mK"], [m.k_eff(pressure_Pa=p) for p in values], rtol=1e-9)
    assert all(sw["ok"]) and sw["analyses"] == 1


def test_normalized_k_eff_is_k_eff_over_the_beds_uniform_medium_ratio():
    scene = tpdnet.Scene(LATTICE).set("boundary.normalize", True)
    r = tpdnet.run(scene)
    ratio = r["uniform_medium_ratio"]
    assert ratio > 1.0  # whole isothermal spheres at both ends of the slab
    assert r.k_eff_normalized_W_per_mK == pytest.approx(r.k_eff_W_per_mK / ratio, rel=1e-14)
    assert tpdnet.run(tpdnet.Scene(LATTICE)).k_eff_normalized_W_per_mK is None
    sw = tpdnet.sweep(scene, "fluid.pressure_Pa", [10.0, 1e5])
    np.testing.assert_allclose(sw["k_eff_normalized_W_per_mK"], sw["k_eff_W_per_mK"] / ratio, rtol=1e-12)


def test_interior_k_eff_matches_the_json_the_sweep_and_the_seeds_chain():
    # vargas2002 on a touching sc slab in vacuum: one chain per column, the interior fit is the set-based k_eff.
    chain = dict(LATTICE, packing=dict(LATTICE["packing"], cells=[7, 7, 12]), fluid={"gas": "vacuum"},
                 conduction={"model": "vargas2002"})
    r = tpdnet.run(tpdnet.Scene(chain))
    assert r.k_eff_interior_W_per_mK == pytest.approx(r.k_eff_W_per_mK, rel=1e-9)
    assert r["k_eff_interior_W_per_mK"] == r.k_eff_interior_W_per_mK
    air = tpdnet.Scene(dict(chain, fluid={"gas": "air", "pressure_Pa": 1e5}))
    sw = tpdnet.sweep(air, "fluid.pressure_Pa", [10.0, 1e5])
    np.testing.assert_allclose(sw["k_eff_interior_W_per_mK"][1], tpdnet.run(air).k_eff_interior_W_per_mK, rtol=1e-9)
    assert tpdnet.run(tpdnet.Scene(LATTICE)).k_eff_interior_W_per_mK is None  # 4 x 4 x 5: no interior


def test_keff_tensor_matches_the_cli_on_a_periodic_lattice(tmp_path):
    cell = {"packing": {"source": "lattice", "lattice": "bcc", "cells": [3, 3, 3], "radius_m": 1e-3,
                        "contact_force_N": 1.0},
            "solid": {"material": "glass"}, "fluid": {"gas": "air", "pressure_Pa": 101325.0},
            "conduction": {"model": "radical_face"}, "boundary": {"kind": "periodic", "axis": "z"}}
    t = tpdnet.keff_tensor(tpdnet.Scene(cell))
    k = tpdnet.run(tpdnet.Scene(cell)).k_eff_W_per_mK
    np.testing.assert_allclose(np.diag(t["k_W_per_mK"]), [k, k, k], rtol=1e-10)
    assert t["anisotropy"] == pytest.approx(1.0, abs=1e-10)


def test_transient_and_explicit_reach_the_steady_state():
    scene = tpdnet.Scene(LATTICE)
    steady = tpdnet.run(scene).k_eff_W_per_mK
    tr = tpdnet.transient(scene, t_end_s=1e5, until_steady=True, steady_tol=1e-6, output_times_s=[1.0, 10.0])
    assert tr.k_eff_W_per_mK == pytest.approx(steady, rel=1e-4)
    s = tr.series
    assert len(s["t_s"]) == len(s["hot_W"]) > 10 and np.all(np.diff(s["t_s"]) > 0)
    assert [len(x) for x in s["snapshots_K"]] == [80, 80]
    ex = tpdnet.explicit(scene, t_end_s=1e5, until_steady=True, steady_tol=1e-6, explicit_form="linear")
    assert ex.k_eff_W_per_mK == pytest.approx(steady, rel=1e-4)
    assert ex.series["method"].startswith("explicit")


def test_pack_settles_and_reports_progress():
    scene = tpdnet.Scene.from_toml(str(SOURCE / "tests" / "data" / "scenes" / "small_bed2d.toml"))
    seen = []
    bed = tpdnet.pack(scene, progress=seen.append)
    assert len(bed) > 40 and len(bed.contacts[1]) > len(bed) and seen and "kinetic_ratio" in seen[-1]
    assert np.all(bed.contacts[1] > 0)

    def stop(progress):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        tpdnet.pack(scene, progress=stop)


def test_schema_echo_survives_json_and_back():
    s = tpdnet.Scene(LATTICE)
    echo = s.to_dict()
    again = tpdnet.Scene({sec: {k: v for k, v in echo[sec].items() if v is not None}
                          for sec in ("packing", "solid", "fluid", "boundary")} | {"name": echo["name"]})
    assert math.isclose(tpdnet.run(again).k_eff_W_per_mK, tpdnet.run(s).k_eff_W_per_mK, rel_tol=1e-12)


EXPLICIT_LONG = ("tpdnet.explicit(tpdnet.Scene({'packing': {'source': 'lattice', 'lattice': 'sc', 'cells': [20, 20, 20], "
                 "'radius_m': 1e-3, 'contact_force_N': 1.0}, 'boundary': {'kind': 'slab'}}), t_end_s=1e7)")


@pytest.mark.parametrize("work", ["dem", "explicit"])
def test_ctrl_c_stops_long_work(work):
    """SIGINT reaches a run that is settling a DEM bed or stepping the explicit update (the GIL is
    released; both check signals as they go)."""
    import signal
    import sys
    import time

    dem_scene = str(SOURCE / "data" / "scenes" / "bed2d_ss304_10kg_parallel.dem.toml")
    call = f"tpdnet.run(tpdnet.Scene.from_toml({dem_scene!r}))" if work == "dem" else EXPLICIT_LONG
    script = f"import tpdnet; print('started', flush=True); {call}"
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=os.environ)
    assert p.stdout.readline().strip() == "started"
    time.sleep(0.5)
    p.send_signal(signal.SIGINT)
    t0 = time.perf_counter()
    _, err = p.communicate(timeout=60)
    assert p.returncode != 0 and "KeyboardInterrupt" in err, err
    assert time.perf_counter() - t0 < 2.0  # stopped at the next check, not at the end of the work


def test_resolve_matches_the_cli_and_a_uniform_cell_gives_k_f(tmp_path):
    # k_s = k_f in a periodic sc cell of the continuum gas: the resolved k_eff is the fluid's to the solver's
    # tolerance. With the gas's temperature jump at the sphere surfaces (the default) it is lower.
    cell = {
        "name": "sc-cell-uniform",
        "packing": {"source": "lattice", "lattice": "sc", "cells": [3, 3, 3], "radius_m": 0.5e-3,
                    "spacing_m": 1.1e-3},
        "solid": {"material": "glass", "conductivity_W_per_mK": 0.0262},
        "fluid": {"gas": "air", "pressure_Pa": 1.0e7, "temperature_K": 300.0},
        "boundary": {"kind": "periodic"},
    }
    r = tpdnet.resolve(tpdnet.Scene(cell), cells_per_diameter=16, levels=2, temperature_jump=False)
    assert r["k_eff_W_per_mK"] == pytest.approx(0.0262, rel=1e-8)
    assert r["wall_jump_m"] == 0.0 and r["options"]["temperature_jump"] is False
    assert r["options"]["face_films"] is True and r["options"]["film_core_links"] is True
    centre_lines = tpdnet.resolve(tpdnet.Scene(cell), cells_per_diameter=16, levels=2, temperature_jump=False,
                                  face_films=False)
    assert centre_lines["options"]["face_films"] is False
    no_core_links = tpdnet.resolve(tpdnet.Scene(cell), cells_per_diameter=16, levels=2, temperature_jump=False,
                                   film_core_links=False)
    assert no_core_links["options"]["film_core_links"] is False
    assert no_core_links["k_eff_W_per_mK"] == pytest.approx(0.0262, rel=1e-8)
    assert centre_lines["k_eff_W_per_mK"] == pytest.approx(0.0262, rel=1e-8)
    jump = tpdnet.resolve(tpdnet.Scene(cell), cells_per_diameter=16, levels=2)
    assert jump["wall_jump_m"] > 0.0 and jump["k_eff_W_per_mK"] < r["k_eff_W_per_mK"]
    assert len(r["levels"]) == 2
    path = tmp_path / "cell.toml"
    path.write_text(
        '[packing]\nsource = "lattice"\nlattice = "sc"\ncells = [3, 3, 3]\nradius_m = 0.5e-3\nspacing_m = 1.1e-3\n'
        '[solid]\nmaterial = "glass"\nconductivity_W_per_mK = 0.1\n[fluid]\ngas = "air"\npressure_Pa = 1.0e7\n'
        'temperature_K = 300.0\n[boundary]\nkind = "periodic"\n')
    cli = json.loads(subprocess.run([EXE, "resolve", str(path), "--cells-per-diameter", "16", "--json", "-", "-q"],
                                    check=True, capture_output=True, text=True).stdout)
    py = tpdnet.resolve(tpdnet.Scene.from_toml(str(path)), cells_per_diameter=16)
    assert py["k_eff_W_per_mK"] == pytest.approx(cli["k_eff_W_per_mK"], rel=1e-12)
    with pytest.raises(tpdnet.InputError, match=r"resolve: cell_size: unknown option"):
        tpdnet.resolve(tpdnet.Scene(cell), cell_size=3)
