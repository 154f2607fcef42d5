"""tpdnet from Python: effective thermal conductivity of granular beds by contact-conductance networks.

    import numpy as np, tpdnet
    scene = tpdnet.Scene.default()            # or Scene.from_toml(path_or_text), Scene({...sections...})
    scene.fluid.pressure_Pa = 100.0           # checked on assignment (tpdnet.InputError)
    r = tpdnet.run(scene)                     # r.k_eff_W_per_mK, r.to_dict() (the CLI's JSON)
    m = tpdnet.Model(scene)                   # bed, network and factorization built once
    m.k_eff(pressure_Pa=1e3)                  # refill the edge weights and solve

Keys, their types, units and defaults: tpdnet.keys() (the same table as `tpdnet keys`). Nothing prints;
long work releases the GIL. Errors: InputError (a ValueError) for bad input, SolverError for a run that
fails numerically, with the CLI's messages.
"""

import json
import os

from . import _tpdnet
from ._tpdnet import InputError, SolverError

__all__ = ["Scene", "Packing", "Result", "Model", "run", "sweep", "pack", "transient", "explicit", "keys",
           "InputError", "SolverError"]

_SECTIONS = ("packing", "dem", "solid", "conduction", "fluid", "boundary", "correlations", "solve")


def keys():
    """Every scene key as a dict: key, section, name, type, unit, default, allowed, doc, sweepable."""
    return _tpdnet.keys()


class _Section:
    """One [section] of a scene: its keys as attributes, read and set through the options schema."""

    def __init__(self, scene, section):
        object.__setattr__(self, "_scene", scene)
        object.__setattr__(self, "_section", section)

    def _key(self, name):
        return f"{self._section}.{name}"

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        return self._scene._s.get(self._key(name))

    def __setattr__(self, name, value):
        self._scene._s.set(self._key(name), value)

    def __dir__(self):
        return [k["name"] for k in keys() if k["section"] == self._section]

    def __repr__(self):
        values = {n: getattr(self, n) for n in self.__dir__()}
        return f"[{self._section}] {values}"


class Scene:
    """A scene: everything one run needs. Scene() or Scene.default() is the embedded default scene;
    Scene(dict) reads sections like the TOML file's ({"packing": {...}, "boundary": {...}, ...})."""

    def __init__(self, sections=None, base_dir="."):
        if sections is None:
            self._s = _tpdnet._Scene.default()
        elif isinstance(sections, _tpdnet._Scene):
            self._s = sections
        else:
            self._s = _tpdnet._Scene.from_dict(dict(sections), os.fspath(base_dir))

    @staticmethod
    def default():
        return Scene()

    @staticmethod
    def from_toml(path_or_text):
        """A scene file's path, or TOML text (relative paths then resolve against the working folder)."""
        text = os.fspath(path_or_text)
        if "\n" not in text and os.path.exists(text):
            return Scene(_tpdnet._Scene.from_file(text))
        return Scene(_tpdnet._Scene.from_text(text, os.getcwd()))

    def __getattr__(self, name):
        if name in _SECTIONS:
            return _Section(self, name)
        raise AttributeError(f"Scene has no section or attribute {name!r} (sections: {', '.join(_SECTIONS)})")

    @property
    def name(self):
        return self._s.get("name")

    @name.setter
    def name(self, value):
        self._s.set("name", value)

    def get(self, key):
        """A key by its dotted name, "fluid.pressure_Pa"."""
        return self._s.get(key)

    def set(self, key, value):
        self._s.set(key, value)
        return self

    def update(self, values):
        """Sets several dotted keys, then checks the relations between keys once."""
        for k, v in dict(values).items():
            self._s.set(k, v)
        self._s.validate()
        return self

    def validate(self):
        """Checks the relations between keys (hot above cold, a liquid with its amount, ...)."""
        self._s.validate()

    def copy(self):
        return Scene(self._s.copy())

    def to_dict(self):
        """Every key by section, defaults filled in (the CLI's JSON scene echo)."""
        return json.loads(self._s.to_json())

    def __repr__(self):
        return f"tpdnet.Scene({self.name!r}, from {self._s.source})"


class Packing:
    """A bed in memory: positions_m (N, 3), radii_m (N), optional materials (N names; default the scene's
    [solid] material) and contacts = (pairs (M, 2) of 0-based rows, force_N (M)); without contacts the
    touching pairs are searched and their forces come from [packing] contact_force_N or the overlaps."""

    def __init__(self, positions_m=None, radii_m=None, materials=None, contacts=None, _packing=None):
        if _packing is not None:
            self._p = _packing
            return
        pairs, force_N = (None, None) if contacts is None else contacts
        self._p = _tpdnet._Packing(positions_m, radii_m, None if materials is None else list(materials), pairs,
                                   force_N)

    positions_m = property(lambda self: self._p.positions_m)
    radii_m = property(lambda self: self._p.radii_m)
    materials = property(lambda self: self._p.materials)
    contacts = property(lambda self: self._p.contacts)

    def __len__(self):
        return self._p.size

    def __repr__(self):
        c = self.contacts
        return f"tpdnet.Packing({len(self)} particles, {'searched' if c is None else len(c[1])} contacts)"


class Result:
    """A finished run. to_dict() is the CLI's result JSON; arrays are numpy, particles in input row order."""

    def __init__(self, result):
        self._r = result
        self._dict = None

    def to_dict(self):
        if self._dict is None:
            self._dict = json.loads(self._r.to_json())
        return self._dict

    @property
    def k_eff_W_per_mK(self):
        """k_eff, or None for a transient run whose final state is not steady."""
        return self._r.k_eff_W_per_mK

    @property
    def k_eff_interior_W_per_mK(self):
        """The bed's own k_eff: the heat flow over the mean gradient fitted to the free particles 2 diameters or
        more from the sets and walls (docs/results.md: Interior k_eff); None for a periodic cell or a bed too thin."""
        return self._r.k_eff_interior_W_per_mK

    @property
    def k_eff_normalized_W_per_mK(self):
        """k_eff / uniform_medium_ratio with [boundary] normalize = true (docs/results.md: Normalized k_eff), else None."""
        return self._r.k_eff_normalized_W_per_mK

    @property
    def temperatures_K(self):
        """Final temperature per input row (NaN for particles left out of the network)."""
        return self._r.temperatures_K

    @property
    def particles(self):
        """The particles of the network: particle (input row), position_m, radius_m, role, temperature_K."""
        return self._r.particles

    @property
    def contacts(self):
        """Every pair: i, j (input rows), force_N, contact_radius_m, H_c_W_per_K, H_g_W_per_K, H_l_W_per_K, gap_m."""
        return self._r.contacts

    @property
    def series(self):
        """Transient and explicit runs: t_s, hot_W, cold_W, snapshot_times_s, snapshots_K; else None."""
        return self._r.series

    @property
    def warnings(self):
        return self._r.warnings

    def __getitem__(self, key):
        return self.to_dict()[key]

    def __repr__(self):
        k = self.k_eff_W_per_mK
        return f"tpdnet.Result(k_eff = {k:.6g} W/(m K))" if k is not None else "tpdnet.Result(no k_eff)"


def _packing(packing):
    return None if packing is None else packing._p


def run(scene, packing=None):
    """Runs a scene (its solve mode), on its own packing or on a given Packing."""
    return Result(_tpdnet.run(scene._s, _packing(packing)))


def transient(scene, packing=None, **solve):
    """Runs the scene with [solve] mode = "transient"; `solve` sets [solve] keys (t_end_s=..., ...)."""
    s = scene.copy().update({"solve.mode": "transient", **{f"solve.{k}": v for k, v in solve.items()}})
    return run(s, packing)


def explicit(scene, packing=None, **solve):
    """Runs the scene with the seed's explicit update ([solve] mode = "explicit")."""
    s = scene.copy().update({"solve.mode": "explicit", **{f"solve.{k}": v for k, v in solve.items()}})
    return run(s, packing)


class Model:
    """A scene's bed, network and symbolic factorization, built once. k_eff(**changes) and run(**changes)
    vary sweepable keys (fluid.pressure_Pa, or pressure_Pa alone when the name is unique) on that bed."""

    def __init__(self, scene, packing=None):
        self._m = _tpdnet._Model(scene._s, _packing(packing))

    def k_eff(self, **changes):
        return self._m.k_eff(**changes)

    def run(self, **changes):
        return Result(self._m.run(**changes))

    @property
    def analyses(self):
        """Symbolic analyses so far (1 while the topology stays the same)."""
        return self._m.analyses


def keff_tensor(scene):
    """A periodic cell's k_eff tensor (`tpdnet run --tensor`): a dict with k_W_per_mK (rows: flux along x, y, z;
    columns: the mean gradient along x, y, z), eigenvalues_W_per_mK, anisotropy and asymmetry."""
    return _tpdnet.keff_tensor(scene._s)


def sweep(scene, key, values):
    """k_eff over values of one sweepable key, on one bed: a dict of numpy arrays (values, k_eff_W_per_mK,
    k_eff_interior_W_per_mK (NaN without an interior), k_eff_normalized_W_per_mK with [boundary] normalize,
    contact/gas/liquid fractions) with ok and message
    per point."""
    return _tpdnet.sweep(scene._s, key, [float(v) for v in values])


def pack(scene, progress=None):
    """Settles a DEM scene (source = "dem") and returns its Packing with the contact forces at rest.
    progress(dict) is called while settling (step, kinetic_ratio, force_ratio, ...); Ctrl-C stops."""
    return Packing(_packing=_tpdnet.pack(scene._s, progress))


def resolve(scene, **options):
    """The resolved solve of the scene (tpdnet resolve): the conduction field on a grid over the bed's own
    geometry, at several resolutions with Richardson extrapolation. Options as the CLI's, by name
    (cells_per_diameter=..., levels=..., omit_necks=True, temperature_jump=False, ...). Returns the result
    JSON as a dict: k_eff_W_per_mK, k_eff_error_estimate_W_per_mK, levels, network, ..."""
    return json.loads(_tpdnet.resolve(scene._s, options))
