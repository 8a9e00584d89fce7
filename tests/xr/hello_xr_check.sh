#!/usr/bin/env bash
# Debian's hello_xr (a client we did not write) against the simulated headset: 300 frames with the
# OpenXR core validation layer on, a squeeze that makes it vibrate, then a clean exit.
#   hello_xr_check.sh HELLO_XR MANIFEST
set -uo pipefail
hello_xr=$1 manifest=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
fail() { echo "FAIL $*"; failed=1; }

mkdir -p "$work/frames"
cat >"$work/script.txt" <<'SCRIPT'
frames 300
view_size 320 240
capture 150
at 100
/user/hand/left/input/squeeze/value 0
at 101
/user/hand/left/input/squeeze/value 1
at 110
/user/hand/left/input/squeeze/value 0
SCRIPT
export XR_RUNTIME_JSON="$manifest" CALVARIA_XR_SCRIPT="$work/script.txt" CALVARIA_XR_CAPTURE_DIR="$work/frames" \
  CALVARIA_XR_REPORT="$work/report.json" XR_ENABLE_API_LAYERS=XR_APILAYER_LUNARG_core_validation \
  XR_CORE_VALIDATION_EXPORT_TYPE=text XR_CORE_VALIDATION_FILE_NAME="$work/validation.txt"
# hello_xr quits when a key is pressed: its stdin is a pipe held open, silent, until it is done.
mkfifo "$work/keys"
sleep 300 >"$work/keys" 2>/dev/null &
holder=$!
timeout 240 "$hello_xr" -g Vulkan2 <"$work/keys" >"$work/hello_xr.log" 2>&1
status=$?
kill "$holder" 2>/dev/null
[[ $status -eq 0 ]] || { fail "hello_xr exited $status"; tail -20 "$work/hello_xr.log"; }
grep -q "XR_SESSION_STATE_IDLE->XR_SESSION_STATE_EXITING" "$work/hello_xr.log" || fail "hello_xr never saw the session exit"
if [[ -s "$work/validation.txt" ]]; then fail "core validation reported:"; head -20 "$work/validation.txt"; fi
if grep -qiE "VUID|validation error" "$work/hello_xr.log"; then fail "Vulkan validation reported:"; grep -iE "VUID|validation error" "$work/hello_xr.log" | head; fi
[[ -f "$work/report.json" ]] || fail "no report written"
grep -q '"frames_submitted": 299' "$work/report.json" || fail "not 299 frames submitted: $(grep frames_submitted "$work/report.json")"
grep -q '"action": "vibrate_hand"' "$work/report.json" || fail "the squeeze did not make hello_xr vibrate"
grep -q '"interaction_profile": "/interaction_profiles/oculus/touch_controller"' "$work/report.json" || fail "not the Touch profile"
# The captured eyes are pictures with something in them: a flat 320x240 PNG is far under 2 kB.
for eye in 0 1; do
  picture="$work/frames/frame_00150_eye$eye.png"
  [[ -f "$picture" ]] || { fail "eye $eye of frame 150 not captured"; continue; }
  [[ $(stat -c %s "$picture") -gt 2000 ]] || fail "eye $eye of frame 150 is blank"
done
[[ $failed -eq 0 ]] && echo "hello_xr: 300 frames, clean exit, haptics, no validation messages"
exit $failed
