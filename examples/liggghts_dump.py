"""A bed from a real LIGGGHTS run to k_eff: the atom dump and the compute pair/gran/local dump of
tests/data/liggghts (59 steel spheres poured into an 8 x 8 mm box), in helium at 1 atm.

    PYTHONPATH=build/python python3 examples/liggghts_dump.py
"""
import pathlib

import tpdnet

data = pathlib.Path(__file__).resolve().parent.parent / "tests" / "data" / "liggghts"
scene = tpdnet.Scene(
    {
        "name": "liggghts-small-pour",
        "packing": {"source": "file", "format": "liggghts", "path": "atoms.dump", "contacts": "pairs.dump",
                    "type_materials": {1: "ss304", 2: "ss304"}},
        "fluid": {"gas": "helium", "pressure_Pa": 101325.0},
        "boundary": {"kind": "slab", "axis": "z", "layer_rule": "surface"},
    },
    base_dir=data,  # the dump paths are relative to it
)
r = tpdnet.run(scene)
d = r.to_dict()
print(f"{d['particles']} spheres, {d['contacts']} contacts from the pair dump (layout {d['dump']['pair_layout']})")
print(f"k_eff = {r.k_eff_W_per_mK:.4g} W/(m K); contact {d['breakdown']['contact']:.2f}, gas {d['breakdown']['gas']:.2f}")
for w in r.warnings:
    print("warning:", w)
