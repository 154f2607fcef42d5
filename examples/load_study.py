"""A load study with Model: the bed and its network are built once, and k_eff is solved again for each
contact force. On a simple cubic steel bed in vacuum only the Hertz contacts conduct, H_c = 2 k_s a with
a ~ F^(1/3), so k_eff grows as F^(1/3): the printed ratio k_eff / F^(1/3) stays constant.

    PYTHONPATH=build/python python3 examples/load_study.py
"""
import numpy as np

import tpdnet

scene = tpdnet.Scene(
    {
        "name": "sc-steel-vacuum-load",
        "packing": {"source": "lattice", "lattice": "sc", "cells": [10, 10, 10], "radius_m": 2.5e-3,
                    "contact_force_N": 1.0},
        "solid": {"material": "ss304"},
        "boundary": {"kind": "slab", "axis": "z"},
    }
)
model = tpdnet.Model(scene)
print(f"{'load_N':>8} {'k_eff_W_per_mK':>15} {'k_eff/F^(1/3)':>14}")
for force_N in np.logspace(-1, 2, 7):
    k = model.k_eff(contact_force_N=force_N)
    print(f"{force_N:8.3g} {k:15.6g} {k / force_N ** (1 / 3):14.6g}")
print(f"symbolic analyses: {model.analyses}")
