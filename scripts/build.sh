#!/usr/bin/env bash
# Installs missing Debian packages, then configures and builds one preset (dev, release or asan).
#   scripts/build.sh [PRESET]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
preset=${1:-release}
scripts/install-deps.sh
# In CI, warnings are errors.
if [[ "${CI:-}" == "true" ]]; then export CALVARIA_WERROR=ON; else export CALVARIA_WERROR=OFF; fi
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
