#!/usr/bin/env bash
# Builds Calvaria (release) and runs the demo plan on the bundled skull data.
#   scripts/demo.sh [--out DIR]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/build.sh release
build/release/app/calvaria demo "$@"
