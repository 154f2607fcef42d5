#!/usr/bin/env bash
# The C++ package: installs the build tree into a temporary prefix, builds examples/cpp against it through
# find_package(tpdnet) and through pkg-config, runs both on the embedded default scene and compares their
# k_eff with the CLI's. Checks that no private header (src/) was installed.
#   tests/check_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix/usr" >/dev/null
for private in solver_rule.hpp free_system.hpp discretize.hpp struct_grid_system.hpp csv.hpp format.hpp; do
  if find "$prefix/usr/include" -name "$private" | grep -q .; then
    echo "check_install: private header $private was installed" >&2
    exit 1
  fi
done
cmake -S "$src/examples/cpp" -B "$prefix/consumer" -DCMAKE_PREFIX_PATH="$prefix/usr" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$prefix/consumer" >/dev/null
cmake_out=$("$prefix/consumer/keff_of_scene")
pc_dir=$(dirname "$(find "$prefix/usr" -name tpdnet.pc | head -1)")
export PKG_CONFIG_PATH="$pc_dir"
# shellcheck disable=SC2046
c++ -O1 -o "$prefix/keff_pc" "$src/examples/cpp/keff_of_scene.cpp" $(pkg-config --cflags --libs tpdnet)
pc_out=$("$prefix/keff_pc")
cli_out=$("$prefix/usr/bin/tpdnet" run --json - -q | python3 -c 'import json,sys; print(json.load(sys.stdin)["k_eff_W_per_mK"])')
echo "find_package consumer: $cmake_out"
echo "pkg-config consumer:   $pc_out"
echo "installed CLI k_eff:   $cli_out"
python3 - "$cmake_out" "$pc_out" "$cli_out" <<'PY'
import re, sys
a, b, c = (float(re.search(r"k_eff = ([0-9.eE+-]+)", sys.argv[1]).group(1)),
           float(re.search(r"k_eff = ([0-9.eE+-]+)", sys.argv[2]).group(1)), float(sys.argv[3]))
ok = abs(a / c - 1) < 1e-5 and abs(b / c - 1) < 1e-5
print("check_install: 1 passed, 0 failed" if ok else "check_install: 0 passed, 1 failed")
sys.exit(0 if ok else 1)
PY
