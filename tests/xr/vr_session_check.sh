#!/usr/bin/env bash
# `calvaria vr` in the simulated headset: a scripted session on the bundled osteotomy plan with the
# OpenXR core validation layer and the Vulkan validation layer on, its submitted eye images compared
# with tests/xr/expected/, its report checked; and the one-line refusal when no runtime is there.
#   vr_session_check.sh CALVARIA MANIFEST ASSETS [ACCEPT_DIR]
set -uo pipefail
calvaria=$1 manifest=$2 assets=$3 accept=${4:-}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
fail() { echo "FAIL $*"; failed=1; }

mkdir -p "$work/frames"
XR_RUNTIME_JSON="$manifest" CALVARIA_XR_SCRIPT="$here/scripts/look_around.txt" CALVARIA_XR_CAPTURE_DIR="$work/frames" \
  CALVARIA_XR_REPORT="$work/report.json" XR_ENABLE_API_LAYERS=XR_APILAYER_LUNARG_core_validation \
  XR_CORE_VALIDATION_EXPORT_TYPE=text XR_CORE_VALIDATION_FILE_NAME="$work/validation.txt" \
  "$calvaria" vr "$assets/plans/osteotomy.plan.json" --vulkan-validation >"$work/out" 2>"$work/err"
status=$?
[[ $status -eq 0 ]] || { fail "calvaria vr exited $status"; cat "$work/err"; }
grep -q "29 frames on Calvaria simulated headset (stage space), eyes 320x240 with depth" "$work/out" || { fail "summary"; cat "$work/out"; }
if [[ -s "$work/validation.txt" ]]; then fail "OpenXR core validation reported:"; head -20 "$work/validation.txt"; fi
grep -q '"frames_submitted": 29' "$work/report.json" || fail "not 29 frames submitted (30 less the first, before the session is visible)"
grep -q '"frames_with_depth": 29' "$work/report.json" || fail "depth not submitted with every frame"
grep -q '"poses_at_other_times": 0' "$work/report.json" || fail "a pose was asked for at a time other than the predicted display time"
tail -n 8 "$work/report.json" | grep -q '"exiting"' || fail "the session did not end in exiting"
for frame in 00001 00020; do
  for eye in 0 1; do
    name="vr_look_around_${frame}_eye$eye.png"
    actual="$work/frames/frame_${frame}_eye$eye.png"
    [[ -f "$actual" ]] || { fail "frame $frame eye $eye not submitted"; continue; }
    if [[ -n "$accept" ]]; then cp "$actual" "$accept/$name"; continue; fi
    cmp -s "$actual" "$here/expected/$name" || { fail "$name differs from tests/xr/expected (kept in /tmp/$name)"; cp "$actual" "/tmp/$name"; }
  done
done
# The head moved and turned, the skull did not: the eyes' pictures change between the frames.
cmp -s "$work/frames/frame_00001_eye0.png" "$work/frames/frame_00020_eye0.png" && fail "the picture did not follow the head"

# No runtime: one line naming the way out, exit 2.
XR_RUNTIME_JSON="$work/no_such_runtime.json" "$calvaria" vr >"$work/out" 2>"$work/err"
status=$?
[[ $status -eq 2 ]] || fail "without a runtime: exit $status, expected 2"
[[ $(wc -l <"$work/err") -eq 1 ]] || { fail "without a runtime: not one line on stderr"; cat "$work/err"; }
grep -q "no OpenXR runtime found — install Monado or SteamVR, or use \`calvaria view\`" "$work/err" || { fail "no-runtime message"; cat "$work/err"; }

[[ $failed -eq 0 ]] && echo "calvaria vr: 30 scripted frames (29 shown) in the simulated headset, 4 golden eye images, no validation messages; no runtime: exit 2"
exit $failed
