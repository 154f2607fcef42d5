"""Periodic unit cells of equal spheres for the scripts that compare tpdnet's networks with its resolved
solve (calibrate-radical-face.py, models-figure.py): the scene, a tpdnet call, the Hashin-Shtrikman bounds."""
import json
import math
import subprocess

K_AIR = 0.0262  # data/fluids.toml, air at 300 K
RADIUS_M = 0.5e-3


def scene(kind, c, alpha, model, factors=None):
    """A 3^3 periodic block of `kind` (sc, bcc, fcc) at solid fraction c, spheres of k = alpha k_air, in air at
    10 MPa (continuum) and 300 K; factors: radical_face's (C0, C1, C2) held by [conduction] face_factor_*."""
    n = {"sc": 1, "bcc": 2, "fcc": 4}[kind]
    a = RADIUS_M * (n * 4 * math.pi / (3 * c)) ** (1 / 3)
    nn = {"sc": a, "bcc": math.sqrt(3) * a / 2, "fcc": a / math.sqrt(2)}[kind]
    held = held_factors(factors) if factors else ""
    return (f'[packing]\nsource = "lattice"\nlattice = "{kind}"\ncells = [3, 3, 3]\nradius_m = {RADIUS_M!r}\n'
            f'spacing_m = {nn!r}\n[solid]\nmaterial = "glass"\nconductivity_W_per_mK = {alpha * K_AIR!r}\n'
            f'[fluid]\ngas = "air"\npressure_Pa = 1e7\ntemperature_K = 300\n[conduction]\nmodel = "{model}"\n'
            f'{held}[boundary]\nkind = "periodic"\n')


def held_factors(factors):
    """[conduction] lines holding radical_face's (C0, C1, C2)."""
    return "".join(f"face_factor_{key} = {value!r}\n" for key, value in zip(("base", "outside", "outside_squared"), factors))


def tpdnet(exe, args):
    """`exe args --json -`, parsed; RuntimeError with tpdnet's message on failure."""
    out = subprocess.run([exe] + args + ["--json", "-"], capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(" ".join(args) + ": " + out.stderr.strip())
    return json.loads(out.stdout)


def hashin_shtrikman(alpha, c):
    """The Hashin-Shtrikman bounds on k/k_f of an isotropic two-phase medium (Hashin & Shtrikman, J. Appl.
    Phys. 33 (1962) 3125), solid fraction c of conductivity alpha k_f."""
    lower = 1.0 + 3.0 * c * (alpha - 1.0) / (3.0 + (1.0 - c) * (alpha - 1.0))
    upper = alpha * (1.0 + 3.0 * (1.0 - c) * (1.0 - alpha) / (3.0 * alpha + c * (1.0 - alpha)))
    return lower, upper
