#!/usr/bin/env bash
# Accepts the pictures the render tests wrote as the new golden images — after a person has looked at
# them (each test names its picture; a *_diff.png beside it shows the changed pixels in magenta).
#   scripts/accept-goldens.sh [BUILD_DIR] [NAME...]   (BUILD_DIR: build/dev by default; NAME: all)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build/dev}
shift || true
actual="$build/tests/render_actual"
expected=tests/render/expected
[[ -d "$actual" ]] || { echo "accept-goldens: no pictures in $actual; run the render tests first" >&2; exit 2; }
names=("$@")
if [[ ${#names[@]} -eq 0 ]]; then
  for file in "$actual"/*.png; do
    [[ "$file" == *_diff.png ]] && continue
    names+=("$(basename "$file" .png)")
  done
fi
for name in "${names[@]}"; do
  [[ -f "$actual/$name.png" ]] || { echo "accept-goldens: $actual/$name.png does not exist" >&2; exit 2; }
  cp "$actual/$name.png" "$expected/$name.png"
  rm -f "$actual/$name.png" "$actual/${name}_diff.png"
  echo "accepted $expected/$name.png"
done
cp "$actual/driver.txt" "$expected/driver.txt"
