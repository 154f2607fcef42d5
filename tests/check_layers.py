#!/usr/bin/env python3
"""The include-layer test: every project include in include/ and src/ must run down (or sideways) the
layers README.md's Layout section states; an include that runs up a layer fails, naming the file, the
line and both layers. A file in no layer fails too, so that a new module is placed on purpose.

    python3 tests/check_layers.py [REPO_ROOT]
"""
import pathlib
import re
import sys

# The layers, bottom to top (README.md, Layout). A module is a path under include/tpdnet/ or src/
# without its extension; directories put every module under them on one layer.
LAYERS = [
    ("base", ["error", "spatial_index", "format", "csv", "input_file", "toml_access", "atomic_file",
              "embedded_data"]),
    ("bed data", ["materials", "material_tables", "packing", "lattice", "network"]),
    ("physics, geometry and readers", ["physics/", "boundary", "porosity", "correlations", "input/"]),
    ("the bed", ["contacts", "conductance", "bed_network", "keff", "renumber", "dem/", "tessellation/"]),
    ("solvers", ["solvers/"]),
    ("the scene", ["scene", "scene_keys", "scene_key_table", "scene_bed"]),
    ("runs", ["run", "sweep", "uniform_medium"]),
    ("the resolved solve", ["resolve/"]),
    ("writers", ["output/"]),
    ("applications", ["apps/", "cli/", "python/", "tools/"]),
]


def module_of(path, root):
    rel = path.relative_to(root).as_posix()
    for prefix in ("include/tpdnet/", "src/"):
        if rel.startswith(prefix):
            return rel[len(prefix):].rsplit(".", 1)[0]
    return None


def layer_of(module):
    for index, (_, members) in enumerate(LAYERS):
        for m in members:
            if (m.endswith("/") and module.startswith(m)) or module == m:
                return index
    return None


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    files = sorted(p for d in ("include", "src") for p in (root / d).rglob("*") if p.suffix in (".hpp", ".cpp"))
    include = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
    problems, checked = [], 0
    for f in files:
        mod = module_of(f, root)
        own = layer_of(mod)
        if own is None:
            problems.append(f"{f.relative_to(root)}: module '{mod}' is in no layer (add it to tests/check_layers.py and README's Layout)")
            continue
        for number, line in enumerate(f.read_text().splitlines(), 1):
            m = include.match(line)
            if not m:
                continue
            target = m.group(1)
            target_mod = target[len("tpdnet/"):] if target.startswith("tpdnet/") else target
            target_mod = target_mod.rsplit(".", 1)[0]
            theirs = layer_of(target_mod)
            checked += 1
            if theirs is None:
                problems.append(f"{f.relative_to(root)}:{number}: includes \"{target}\", which is in no layer")
            elif theirs > own:
                problems.append(f"{f.relative_to(root)}:{number}: includes \"{target}\" ({LAYERS[theirs][0]}) "
                                f"from {LAYERS[own][0]}: an include up a layer")
    for p in problems:
        print(p)
    print(f"check_layers: {len(files)} files, {checked} project includes, {len(problems)} problems")
    return 1 if problems or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
