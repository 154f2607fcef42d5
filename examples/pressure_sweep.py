"""k_eff of the seed's 2-D bed (the embedded default scene) against the air pressure, with ZBS beside it.

    PYTHONPATH=build/python python3 examples/pressure_sweep.py [OUT_DIR]

Writes OUT_DIR/pressure_sweep.png (default: the working folder) and prints the table.
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files, no window
import matplotlib.pyplot as plt
import numpy as np

import tpdnet

out_dir = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
scene = tpdnet.Scene.default()
pressures_Pa = np.logspace(0, 5, 25)
sweep = tpdnet.sweep(scene, "fluid.pressure_Pa", pressures_Pa)  # one bed, one symbolic factorization

print(f"{'pressure_Pa':>12} {'k_eff_W_per_mK':>15} {'gas_fraction':>13}")
for p, k, g in zip(sweep["values"], sweep["k_eff_W_per_mK"], sweep["gas_fraction"]):
    print(f"{p:12.4g} {k:15.6g} {g:13.3f}")

fig, ax = plt.subplots(figsize=(6, 4))
ax.semilogx(sweep["values"], sweep["k_eff_W_per_mK"], "o-", label="tpdnet (vargas2002)")
ax.set_xlabel("air pressure (Pa)")
ax.set_ylabel("k_eff (W/(m K))")
ax.set_title(scene.name)
ax.grid(True, which="both", alpha=0.3)
ax.legend()
fig.tight_layout()
png = out_dir / "pressure_sweep.png"
fig.savefig(png, dpi=120)
print(f"wrote {png} ({sweep['analyses']} symbolic analysis for {len(pressures_Pa)} points)")
