#!/usr/bin/env bash
# The headset's frame on this machine: `calvaria vr` in the simulated headset at two eyes of
# 1832x1920, replaying the planning session of tests/xr (menu, three markers, a segment carried 10 mm,
# Undo, Save) for 300 frames. Prints calvaria's summary (median frame time; the CPU part outside the
# GPU wait, split into the hands and tools and the recording) and, from the runtime's report, how
# many poses were asked for at a time other than the frame's predicted display time (should be 0).
#   bench/xr_bench.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$root/build/release}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed "s|@ASSETS@|$root/assets|" "$root/tests/xr/plan_in_vr.plan.json" >"$work/case.plan.json"
grep -v '^view_size\|^frames\|^capture' "$root/tests/xr/scripts/plan_in_vr.txt" >"$work/script.txt"
XR_RUNTIME_JSON="$build/tests/xr_runtime/calvaria_simulated_xr.json" CALVARIA_XR_SCRIPT="$work/script.txt" CALVARIA_XR_FRAMES=300 \
  CALVARIA_XR_VIEW_SIZE=1832x1920 CALVARIA_XR_REPORT="$work/report.json" "$build/app/calvaria" vr "$work/case.plan.json"
echo "poses at other times than the predicted display time: $(grep -o '"poses_at_other_times": [0-9]*' "$work/report.json" | grep -o '[0-9]*$')" \
  "(at it: $(grep -o '"poses_at_predicted_time": [0-9]*' "$work/report.json" | grep -o '[0-9]*$'))"
