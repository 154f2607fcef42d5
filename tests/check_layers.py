#!/usr/bin/env python3
"""The include-layer test: every project include in include/ and src/ must run down (or sideways) the
layers docs/development.md's Layout section states; an include that runs up a layer fails, naming the file, the
line and both layers. A file in no layer fails too, so that a new module is placed on purpose.

    python3 tests/check_layers.py [REPO_ROOT]
"""
import pathlib
import re
import sys

# The layers, bottom to top (docs/development.md, Layout). A module is a path under include/tpdnet/ or
# src/ without its extension; its layer is its first folder, so a new file lands in a layer by where it
# is put. A file directly under src/ or include/tpdnet/ is in no layer (it fails) unless named below.
LAYERS = [
    ("base", ["base/"]),
    ("bed data", ["bed/"]),
    ("physics, geometry and readers", ["physics/", "geometry/", "input/"]),
    ("the bed's network", ["network/", "dem/", "tessellation/"]),
    ("solvers", ["solvers/"]),
    ("the scene", ["scene/"]),
    ("runs", ["run/"]),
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
            if module.startswith(m):
                return index
    return None


MAX_LOOSE_SOURCES = 3  # files directly under src/ that belong to no folder (none today)


def mirror_problems(root, files):
    """include/tpdnet/ mirrors src/: a public header whose module has a source file lives in that source's
    folder, and src/ keeps at most MAX_LOOSE_SOURCES files outside the layers' folders."""
    problems = []
    sources = {}
    for f in files:
        rel = f.relative_to(root).as_posix()
        if rel.startswith("src/") and f.suffix == ".cpp":
            sources.setdefault(f.stem, []).append(rel[len("src/"):].rsplit("/", 1)[0] if "/" in rel[4:] else "")
    for f in files:
        rel = f.relative_to(root).as_posix()
        if not rel.startswith("include/tpdnet/"):
            continue
        folder = rel[len("include/tpdnet/"):].rsplit("/", 1)[0] if "/" in rel[len("include/tpdnet/"):] else ""
        if f.stem in sources and folder not in sources[f.stem]:
            problems.append(f"{rel}: its source is src/{sources[f.stem][0]}/{f.stem}.cpp: a public header's "
                            "folder is its source's folder")
    loose = sorted(f.name for f in (root / "src").iterdir() if f.is_file() and f.suffix in (".hpp", ".cpp"))
    if len(loose) > MAX_LOOSE_SOURCES:
        problems.append(f"src/ holds {len(loose)} loose source files ({', '.join(loose)}); at most "
                        f"{MAX_LOOSE_SOURCES}: put each in its layer's folder")
    return problems


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    files = sorted(p for d in ("include", "src") for p in (root / d).rglob("*") if p.suffix in (".hpp", ".cpp"))
    include = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
    problems, checked = [], 0
    for f in files:
        mod = module_of(f, root)
        own = layer_of(mod)
        if own is None:
            problems.append(f"{f.relative_to(root)}: module '{mod}' is in no layer (put it in its layer's folder, or add a folder to tests/check_layers.py and docs/development.md)")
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
    problems += mirror_problems(root, files)
    for p in problems:
        print(p)
    print(f"check_layers: {len(files)} files, {checked} project includes, {len(problems)} problems")
    return 1 if problems or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
