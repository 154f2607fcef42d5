#!/usr/bin/env bash
# Fails when a C++ file of the repository differs from what the committed .clang-format makes of it
# (clang-format 14, Debian 12's, which scripts/install-deps.sh installs). .ci/run calls it; to fix:
#   clang-format -i $(git ls-files '*.cpp' '*.hpp')
set -euo pipefail
cd "$(dirname "$0")/.."
version=$(clang-format --version | grep -oE '[0-9]+\.[0-9]+' | head -1)
case "$version" in
  14.*) ;;
  *) echo "check-format: clang-format $version, not 14: its output differs between versions; skipped" >&2; exit 0 ;;
esac
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
bad=0
for f in "${files[@]}"; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
    echo "check-format: $f is not formatted (clang-format -i $f)" >&2
    bad=$((bad + 1))
  fi
done
echo "check-format: ${#files[@]} files, $bad not formatted"
[ "$bad" -eq 0 ]
