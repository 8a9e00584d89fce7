#!/usr/bin/env bash
# `calvaria vr` in the simulated headset, with the OpenXR core validation layer and the Vulkan
# validation layer on: looking round the bundled osteotomy plan, then a planning session (markers,
# a segment carried 10 mm, the menu's Undo and Save) checked in the saved plan; CT slices grabbed; the submitted eye
# images compared with tests/xr/expected/; and the one-line refusal when no runtime is there.
#   vr_session_check.sh CALVARIA MANIFEST ASSETS [ACCEPT_DIR]
set -uo pipefail
calvaria=$1 manifest=$2 assets=$(cd "$3" && pwd) accept=${4:-}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
fail() { echo "FAIL $*"; failed=1; }
# golden PICTURE NAME: PICTURE must equal tests/xr/expected/NAME byte for byte (with ACCEPT_DIR given,
# it is copied there instead, for a person to look at and commit).
golden() {
  local actual=$1 name=$2
  [[ -f "$actual" ]] || { fail "$name: no picture"; return; }
  if [[ -n "$accept" ]]; then cp "$actual" "$accept/$name"; return; fi
  cmp -s "$actual" "$here/expected/$name" || { fail "$name differs from tests/xr/expected (kept in /tmp/$name)"; cp "$actual" "/tmp/$name"; }
}

# session NAME SCRIPT REPORT PLAN...: `calvaria vr PLAN...` in the simulated headset as SCRIPT says,
# both validation layers on, the eyes captured into $work/frames; fails on an exit other than 0 or
# any OpenXR validation message (a Vulkan one makes calvaria exit 1).
session() {
  local name=$1 script=$2 report=$3
  shift 3
  rm -rf "$work/frames" && mkdir -p "$work/frames"
  XR_RUNTIME_JSON="$manifest" CALVARIA_XR_SCRIPT="$script" CALVARIA_XR_CAPTURE_DIR="$work/frames" CALVARIA_XR_REPORT="$report" \
    XR_ENABLE_API_LAYERS=XR_APILAYER_LUNARG_core_validation XR_CORE_VALIDATION_EXPORT_TYPE=text \
    XR_CORE_VALIDATION_FILE_NAME="$work/validation_$name.txt" "$calvaria" vr "$@" --vulkan-validation >"$work/out" 2>"$work/err"
  local status=$?
  [[ $status -eq 0 ]] || { fail "$name: calvaria vr exited $status"; cat "$work/err"; }
  if [[ -s "$work/validation_$name.txt" ]]; then fail "$name: OpenXR core validation reported:"; head -20 "$work/validation_$name.txt"; fi
}

session looking "$here/scripts/look_around.txt" "$work/report.json" "$assets/plans/osteotomy.plan.json"
grep -q "29 frames on Calvaria simulated headset (stage space), eyes 320x240 with depth" "$work/out" || { fail "summary"; cat "$work/out"; }
grep -q '"frames_submitted": 29' "$work/report.json" || fail "not 29 frames submitted (30 less the first, before the session is visible)"
grep -q '"frames_with_depth": 29' "$work/report.json" || fail "depth not submitted with every frame"
grep -q '"poses_at_other_times": 0' "$work/report.json" || fail "a pose was asked for at a time other than the predicted display time"
tail -n 8 "$work/report.json" | grep -q '"exiting"' || fail "the session did not end in exiting"
for frame in 00001 00020; do
  for eye in 0 1; do golden "$work/frames/frame_${frame}_eye$eye.png" "vr_look_around_${frame}_eye$eye.png"; done
done
# The head moved and turned, the skull did not: the eyes' pictures change between the frames.
cmp -s "$work/frames/frame_00001_eye0.png" "$work/frames/frame_00020_eye0.png" && fail "the picture did not follow the head"

# Planning in the headset: the menu picks the edge marker tool, the trigger places three markers,
# the grip carries the frontal bone 10 mm, the menu's Undo takes the move back and Save writes the
# plan. Checked in the saved plan, the haptic pulses (one per 1 mm snap step), and golden eye images.
sed "s|@ASSETS@|$assets|" "$here/plan_in_vr.plan.json" >"$work/case.plan.json"
session planning "$here/scripts/plan_in_vr.txt" "$work/report.json" "$work/case.plan.json"
plan=$(tr -d ' \n' <"$work/case.plan.json")
markers=$(grep -o '"kind":"edge","side":"outside"' <<<"$plan" | wc -l)
[[ $markers -eq 3 ]] || fail "the saved plan has $markers edge markers, expected 3"
grep -q '"id":"bone-segment-3","name":"Frontalbone","osteotomy":"osteotomy","seed":\[0.0,-80.0,150.0\],"rotation":\[1.0,0.0,0.0,0.0\],"translation":\[0.0,-10.0,0.0\]' <<<"$plan" ||
  fail "the frontal bone is not back where it was after Undo"
[[ ! -e "$work/case.plan.json.autosave" ]] || fail "the autosave is still there after Save"
snaps=$(grep -c '"amplitude": 0.349' "$work/report.json")
[[ $snaps -eq 10 ]] || fail "$snaps haptic pulses on snap steps, expected 10 (10 mm in 1 mm steps)"
grep -q '"amplitude": 0.150' "$work/report.json" || fail "no haptic pulse when the ray met the bone"
for frame in 00028 00044 00064; do
  for eye in 0 1; do golden "$work/frames/frame_${frame}_eye$eye.png" "vr_plan_${frame}_eye$eye.png"; done
done

# The same session with bare hands (XR_EXT_hand_tracking, no controllers): the palms point, pinches
# select (the left one opens the menu), a fist carries the bone.
sed "s|@ASSETS@|$assets|" "$here/plan_in_vr.plan.json" >"$work/hands.plan.json"
{ echo "offer controllers no"
  sed -e 's|/user/hand/right/input/aim/pose|/user/hand/right/hand|; s|/user/hand/left/input/grip/pose|/user/hand/left/hand|' \
      -e 's|/user/hand/left/input/menu/click|/user/hand/left/pinch|; s|/user/hand/right/input/trigger/value|/user/hand/right/pinch|' \
      -e 's|/user/hand/right/input/squeeze/value|/user/hand/right/grasp|; s|^capture .*|capture 44|' "$here/scripts/plan_in_vr.txt"; } >"$work/hands.txt"
session bare_hands "$work/hands.txt" "$work/hands.json" "$work/hands.plan.json"
grep -q '"interaction_profile": ""' "$work/hands.json" || fail "bare hands: a controller profile was bound"
plan=$(tr -d ' \n' <"$work/hands.plan.json")
[[ $(grep -o '"kind":"edge","side":"outside"' <<<"$plan" | wc -l) -eq 3 ]] || fail "bare hands: not 3 edge markers in the saved plan"
grep -q '"translation":\[0.0,-10.0,0.0\]' <<<"$plan" || fail "bare hands: the frontal bone is not back after Undo"
golden "$work/frames/frame_00044_eye0.png" vr_bare_hands.png

# CT slices in the room, on a plan made by `calvaria new` from the bundled CT: the axial and sagittal
# slices shown from the start, the right grip carries the axial one 30 mm up, the menu opens and its
# CT slices rows turn the coronal slice on and pick the soft tissue window; where the slices were left
# and the window are in the summary.
"$calvaria" new "$work/ct.plan.json" --ct "$assets/ct/headsq.mhd" --bone 1250 >/dev/null || fail "new from the bundled CT"
rm -f "$work/ct.plan.json.autosave"
session ct_slices "$here/scripts/ct_slices.txt" "$work/ct.json" "$work/ct.plan.json" --slice axial --slice sagittal
grep -q "CT slices: axial S 99.0 mm, coronal P 100.8 mm, sagittal L 100.8 mm; window soft tissue (L 40, W 400)" "$work/out" ||
  { fail "the grip did not carry the axial slice 30 mm up, or the menu did not show the coronal one in the soft tissue window"; cat "$work/out"; }
for frame in 00016 00033; do golden "$work/frames/frame_${frame}_eye0.png" "vr_ct_slices_${frame}_eye0.png"; done

# World in hand: both grips on nothing spread 20 -> 30 cm and turn: the skull grows 1.5 times and turns;
# then a thumbstick turns it 10 degrees more.
rm -rf "$work/frames" && mkdir -p "$work/frames"
XR_RUNTIME_JSON="$manifest" CALVARIA_XR_SCRIPT="$here/scripts/world_in_hand.txt" CALVARIA_XR_CAPTURE_DIR="$work/frames" \
  "$calvaria" vr "$work/case.plan.json" >"$work/out" 2>"$work/err" || { fail "world in hand: exit $?"; cat "$work/err"; }
golden "$work/frames/frame_00030_eye0.png" vr_world_in_hand.png

# The spectator window (under a virtual display): the left eye, and the surgeon seen from behind,
# at the frame where the frontal bone is carried 10 mm.
if command -v xvfb-run >/dev/null; then
  for view in eye third; do
    sed "s|@ASSETS@|$assets|" "$here/plan_in_vr.plan.json" >"$work/spectated.plan.json"
    XR_RUNTIME_JSON="$manifest" CALVARIA_XR_SCRIPT="$here/scripts/plan_in_vr.txt" CALVARIA_XR_FRAMES=44 \
      xvfb-run -a -s "-screen 0 1280x1024x24" "$calvaria" vr "$work/spectated.plan.json" --spectator "$view" \
      --spectator-size 320x180 --screenshot "$work/spectator_$view.png" --vulkan-validation >"$work/out" 2>"$work/err" ||
      { fail "spectator $view: exit $?"; cat "$work/err"; continue; }
    golden "$work/spectator_$view.png" "vr_spectator_$view.png"
  done
else
  fail "xvfb-run is missing (scripts/install-deps.sh installs xvfb)"
fi

# The simulated controllers as each of the five profiles the bindings are suggested for: the runtime
# checks every binding path against the profile and binds the hands to it.
for profile in khr/simple_controller oculus/touch_controller valve/index_controller htc/vive_controller microsoft/motion_controller; do
  printf 'frames 3\nview_size 64 48\nprofile /interaction_profiles/%s\n' "$profile" >"$work/profile.txt"
  XR_RUNTIME_JSON="$manifest" CALVARIA_XR_SCRIPT="$work/profile.txt" CALVARIA_XR_REPORT="$work/profile.json" \
    "$calvaria" vr "$work/case.plan.json" >"$work/out" 2>"$work/err" || { fail "as $profile: exit $?"; cat "$work/err"; continue; }
  grep -q "\"interaction_profile\": \"/interaction_profiles/$profile\"" "$work/profile.json" || fail "the hands were not bound as $profile"
done

# Rebinding: the menu on the right controller's B. Pressed, B opens the menu (the picture changes);
# without the rebinding B is redo, and the picture stays as it was.
printf 'frames 8\nview_size 160 120\ncapture 6\nat 2\n/user/hand/right/input/b/click 0\nat 3\n/user/hand/right/input/b/click 1\nat 4\n/user/hand/right/input/b/click 0\n' >"$work/b.txt"
printf 'frames 8\nview_size 160 120\ncapture 6\n' >"$work/nothing.txt"
echo '{ "/interaction_profiles/oculus/touch_controller": { "menu": ["/user/hand/right/input/b/click"] } }' >"$work/bindings.json"
for run in rebound:b:--bindings=$work/bindings.json default:b: baseline:nothing:; do
  IFS=: read -r name script option <<<"$run"
  mkdir -p "$work/$name"
  XR_RUNTIME_JSON="$manifest" CALVARIA_XR_SCRIPT="$work/$script.txt" CALVARIA_XR_CAPTURE_DIR="$work/$name" \
    "$calvaria" vr "$work/case.plan.json" $option >"$work/out" 2>"$work/err" || { fail "$name: exit $?"; cat "$work/err"; }
done
cmp -s "$work/rebound/frame_00006_eye0.png" "$work/baseline/frame_00006_eye0.png" && fail "B did not open the menu it was rebound to"
cmp -s "$work/default/frame_00006_eye0.png" "$work/baseline/frame_00006_eye0.png" || fail "B opened something without the rebinding"
echo '{ "/interaction_profiles/oculus/touch_controller": { "teleport": ["/user/hand/right/input/b/click"] } }' >"$work/unknown.json"
echo '{ "/interaction_profiles/oculus/touch_controller": ' >"$work/broken.json"
echo '{ "/interaction_profiles/oculus/touch_controller": { "menu": ["/user/hand/left/input/a/click"] } }' >"$work/wrong_path.json"
for bad in "unknown.json:unknown action 'teleport'" "broken.json:not a JSON file" "wrong_path.json:refused the bindings for /interaction_profiles/oculus/touch_controller"; do
  file=${bad%%:*} phrase=${bad#*:}
  XR_RUNTIME_JSON="$manifest" "$calvaria" vr "$work/case.plan.json" --bindings "$work/$file" >"$work/out" 2>"$work/err"
  status=$?
  [[ $status -eq 2 && $(wc -l <"$work/err") -eq 1 ]] || { fail "bindings $file: exit $status, $(wc -l <"$work/err") lines"; cat "$work/err"; }
  grep -qF "$phrase" "$work/err" || { fail "bindings $file: '$phrase' not said"; cat "$work/err"; }
done

# A headset without STAGE space (LOCAL then) and without depth submission; a session lost mid-way
# (the headset unplugged): one line, exit 2, the change made before it autosaved.
printf 'frames 5\nview_size 64 48\noffer stage no\noffer depth no\n' >"$work/plain.txt"
XR_RUNTIME_JSON="$manifest" CALVARIA_XR_SCRIPT="$work/plain.txt" CALVARIA_XR_REPORT="$work/plain.json" \
  "$calvaria" vr >"$work/out" 2>"$work/err" || { fail "without stage and depth: exit $?"; cat "$work/err"; }
grep -q "4 frames on Calvaria simulated headset (local space), eyes 64x48, drawn" "$work/out" || { fail "without stage and depth"; cat "$work/out"; }
grep -q '"frames_with_depth": 0' "$work/plain.json" || fail "depth submitted to a runtime without the extension"
sed "s|@ASSETS@|$assets|" "$here/plan_in_vr.plan.json" >"$work/lost.plan.json"
{ echo "lose_session 20"; grep -v '^capture' "$here/scripts/plan_in_vr.txt"; } >"$work/lost.txt"
XR_RUNTIME_JSON="$manifest" CALVARIA_XR_SCRIPT="$work/lost.txt" "$calvaria" vr "$work/lost.plan.json" >"$work/out" 2>"$work/err"
status=$?
[[ $status -eq 2 && $(wc -l <"$work/err") -eq 1 ]] || { fail "lost session: exit $status, $(wc -l <"$work/err") lines"; cat "$work/err"; }
grep -q "the OpenXR runtime lost the session after 20 frames (the headset was unplugged or the runtime stopped); the changes not saved are autosaved" "$work/err" ||
  { fail "lost session message"; cat "$work/err"; }
[[ $(grep -o '"kind": *"edge"' "$work/lost.plan.json.autosave" | wc -l) -eq 1 ]] || fail "the marker placed before the loss is not in the autosave"

# Ctrl+C ends a session that has no end of its own (the headset paced at 90 Hz of wall time) cleanly.
XR_RUNTIME_JSON="$manifest" CALVARIA_XR_VIEW_SIZE=160x120 CALVARIA_XR_REAL_TIME=1 CALVARIA_XR_REPORT="$work/interrupted.json" \
  "$calvaria" vr >"$work/out" 2>"$work/err" &
session=$!
for _ in $(seq 100); do grep -q '"focused"' "$work/interrupted.json" 2>/dev/null && break; sleep 0.1; done
sleep 1
kill -INT "$session"
wait "$session"
status=$?
[[ $status -eq 0 ]] || { fail "after Ctrl+C: exit $status"; cat "$work/err"; }
tail -n 8 "$work/interrupted.json" | grep -q '"exiting"' || fail "after Ctrl+C the session did not end in exiting"

# Bad input before any headset: a plan that is not there, a screenshot without a spectator.
XR_RUNTIME_JSON="$manifest" "$calvaria" vr "$work/no_such.plan.json" >"$work/out" 2>"$work/err"
status=$?
[[ $status -eq 2 && $(wc -l <"$work/err") -eq 1 ]] && grep -q "no_such.plan.json" "$work/err" || { fail "missing plan: exit $status"; cat "$work/err"; }
XR_RUNTIME_JSON="$manifest" "$calvaria" vr --screenshot "$work/s.png" >"$work/out" 2>"$work/err"
status=$?
[[ $status -eq 2 ]] && grep -q "give --spectator too" "$work/err" || { fail "screenshot without spectator: exit $status"; cat "$work/err"; }

# No runtime: one line naming the way out, exit 2.
XR_RUNTIME_JSON="$work/no_such_runtime.json" "$calvaria" vr >"$work/out" 2>"$work/err"
status=$?
[[ $status -eq 2 ]] || fail "without a runtime: exit $status, expected 2"
[[ $(wc -l <"$work/err") -eq 1 ]] || { fail "without a runtime: not one line on stderr"; cat "$work/err"; }
grep -q "no OpenXR runtime found — install Monado or SteamVR, or use \`calvaria view\`" "$work/err" || { fail "no-runtime message"; cat "$work/err"; }

[[ $failed -eq 0 ]] && echo "calvaria vr: looking round (29 frames) and planning (3 markers, a 10 mm carry, Undo, Save; with controllers and with bare hands) in the simulated headset, 12 golden eye images (bare hands and world in hand too), two spectator views, no validation messages; five profiles, rebinding, Ctrl+C; no runtime: exit 2"
exit $failed
