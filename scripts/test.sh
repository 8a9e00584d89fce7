#!/usr/bin/env bash
# Builds Calvaria (dev preset: Debug with assertions) and runs the whole test suite.
#   scripts/test.sh [PRESET]      (PRESET: dev by default; asan for the sanitizer build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
preset=${1:-dev}
scripts/build.sh "$preset"
ctest --preset "$preset" -j "$(nproc)"
