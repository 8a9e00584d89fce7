#!/usr/bin/env bash
# The calvaria command line as a user meets it: exit codes, one-line errors, the bundled data.
#   cli_test.sh CALVARIA TEST_DATA ASSETS WRITE_DICOM_SERIES
set -uo pipefail
calvaria=$1 data=$2 assets=$3 write_dicom=$4
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
scripts="$here/scripts" expected="$here/expected"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0

check() {  # check NAME EXPECTED_STATUS COMMAND... ; output in $work/out, $work/err
  local name=$1 expected=$2
  shift 2
  "$@" >"$work/out" 2>"$work/err"
  local status=$?
  if [[ $status -ne $expected ]]; then
    echo "FAIL $name: exit $status, expected $expected"; sed 's/^/  | /' "$work/err" | head -5
    failed=$((failed + 1)); return 1
  fi
  passed=$((passed + 1))
}
contains() {  # contains NAME FILE PHRASE
  if ! grep -qF -- "$3" "$2"; then
    echo "FAIL $1: '$3' not in $(basename "$2")"; sed 's/^/  | /' "$2" | head -5
    failed=$((failed + 1)); return 1
  fi
  passed=$((passed + 1))
}

# With CALVARIA_GOLDEN_ACTUAL=DIR a picture that differs is also copied to DIR/NAME, so that a person
# can look at it and copy it over the golden.
golden() {  # golden ACTUAL NAME: the picture must equal tests/cli/expected/NAME byte for byte
  if cmp -s "$1" "$expected/$2"; then passed=$((passed + 1)); else
    echo "FAIL $(basename "$1") differs from tests/cli/expected/$2 (see $1)"; failed=$((failed + 1))
    if [[ -n "${CALVARIA_GOLDEN_ACTUAL:-}" ]]; then mkdir -p "$CALVARIA_GOLDEN_ACTUAL" && cp "$1" "$CALVARIA_GOLDEN_ACTUAL/$2"; fi
    return 1
  fi
}

# Every bad file: exit 2, exactly one line on stderr, naming the file and the problem, no stack trace.
while IFS=$'\t' read -r file phrase; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  case "$file" in
    *.json) check "$file" 2 "$calvaria" run "$data/bad/$file" --out "$work/never" ;;
    *) check "$file" 2 "$calvaria" info "$data/bad/$file" ;;
  esac || continue
  lines=$(wc -l <"$work/err")
  if [[ $lines -ne 1 ]]; then echo "FAIL $file: $lines lines on stderr"; failed=$((failed + 1)); continue; fi
  contains "$file" "$work/err" "$phrase"
done <"$data/bad/EXPECTED.tsv"
[[ ! -e "$work/never" ]] || { echo "FAIL a rejected plan created its output folder"; failed=$((failed + 1)); }

# Usage errors are bad input too.
check "no subcommand" 2 "$calvaria"
check "unknown option" 2 "$calvaria" info --frobnicate x.stl
check "help" 0 "$calvaria" --help && contains "help" "$work/out" "mesh-from-volume"
check "run help" 0 "$calvaria" run --help && contains "run help" "$work/out" "SHA-256"

# info and convert on the bundled skull.
check "info skull" 0 "$calvaria" info "$assets/meshes/skull.obj" &&
  contains "info skull" "$work/out" "triangles        100002" &&
  contains "info skull watertight" "$work/out" "watertight       yes"
check "info volume" 0 "$calvaria" info "$assets/volumes/Skull.nrrd" && contains "info volume" "$work/out" "160 x 232 x 160"
for format in stl ply obj; do
  check "convert to $format" 0 "$calvaria" convert "$assets/meshes/skull_low_resolution.obj" "$work/skull.$format" &&
    check "info $format" 0 "$calvaria" info "$work/skull.$format" &&
    contains "convert $format keeps the mesh" "$work/out" "triangles        10312"
done
check "convert ascii stl" 0 "$calvaria" convert "$work/skull.stl" "$work/skull_ascii.stl" --ascii &&
  contains "ascii stl is text" "$work/skull_ascii.stl" "facet normal"
check "convert scale" 0 "$calvaria" convert "$data/good/cube_ascii.stl" "$work/cube2.stl" --scale 2 --axes y,x,-z &&
  contains "scale and mirror keep volume positive" "$work/out" "8000.00 mm³"
check "convert simplify" 0 "$calvaria" convert "$assets/meshes/skull_low_resolution.obj" "$work/skull_2k.ply" --triangles 2000 &&
  contains "simplified watertight" "$work/out" "watertight       yes" &&
  { count=$(awk '/triangles/ {print $2; exit}' "$work/out")
    if [[ $count -le 2000 && $count -ge 1900 ]]; then passed=$((passed + 1)); else
      echo "FAIL simplified to $count triangles, expected 1900..2000"; failed=$((failed + 1)); fi; }
check "convert bad axes" 2 "$calvaria" convert "$data/good/cube_ascii.stl" "$work/x.stl" --axes x,x,z
check "convert bad extension" 2 "$calvaria" convert "$data/good/cube_ascii.stl" "$work/x.3ds"
[[ ! -e "$work/x.3ds" && ! -e "$work/x.stl" ]] || { echo "FAIL a failed convert wrote output"; failed=$((failed + 1)); }

# mesh-from-volume on the small corpus mask and the bundled head CT.
check "mesh-from-volume" 0 "$calvaria" mesh-from-volume "$data/good/mask_gzip.nrrd" --iso 11.5 --out "$work/mask.stl" &&
  contains "mesh-from-volume watertight" "$work/out" "watertight       yes"
check "mesh-from-volume ct" 0 "$calvaria" mesh-from-volume "$assets/ct/headsq.mhd" --iso 1150 \
  --min-component-volume 1000 --out "$work/ct.ply" && contains "ct watertight" "$work/out" "watertight       yes"

# outer-surface: the outer table alone from the bundled mask's contours, as quads; from a mesh resliced.
check "outer-surface" 0 "$calvaria" outer-surface "$assets/volumes/Skull.nrrd" --out "$work/outer.obj" --report "$work/outer.json" &&
  contains "outer-surface slices" "$work/out" "(the regular run: the vault)" &&
  contains "outer-surface report" "$work/outer.json" '"obtained_accuracy_mm"' &&
  contains "outer-surface report loops" "$work/outer.json" '"variant_1"' &&
  contains "outer-surface quads" "$work/outer.obj" "quads, 98 triangles" &&
  check "outer-surface obj read back" 0 "$calvaria" info "$work/outer.obj"
check "outer-surface stl" 0 "$calvaria" outer-surface "$assets/volumes/Skull.nrrd" --accuracy 0.5 --points 150 --from 460 \
  --out "$work/outer.stl" && contains "outer-surface range" "$work/out" "from 460.2" && contains "outer-surface 150" "$work/out" "148 top triangles" &&
  contains "outer-surface accuracy" "$work/out" "imposed accuracy 0.50"
check "outer-surface mesh" 0 "$calvaria" outer-surface "$assets/meshes/skull_low_resolution.obj" --slice-spacing 2 --out "$work/o2.stl"
check "outer-surface no bone" 2 "$calvaria" outer-surface "$assets/volumes/Skull.nrrd" --threshold 5 --out "$work/o3.stl" &&
  contains "outer-surface no bone" "$work/err" "Skull.nrrd: no bone above the threshold 5"
check "outer-surface accuracy 0" 2 "$calvaria" outer-surface "$assets/volumes/Skull.nrrd" --accuracy 0 --out "$work/o4.stl" &&
  contains "outer-surface accuracy 0" "$work/err" "must be a number above 0, not 0"
check "outer-surface range empty" 2 "$calvaria" outer-surface "$assets/volumes/Skull.nrrd" --from 900 --out "$work/o5.stl" &&
  contains "outer-surface range empty" "$work/err" "(check the slice range)"
check "outer-surface loop search" 0 "$calvaria" outer-surface "$assets/volumes/Skull.nrrd" --loop-search 330,-20,500,30 --out "$work/o7.stl"
check "outer-surface bad loop search" 2 "$calvaria" outer-surface "$assets/volumes/Skull.nrrd" --loop-search 1,2,3 --out "$work/o8.stl" &&
  contains "outer-surface bad loop search" "$work/err" "--loop-search: expected X,Y,Z,R in mm"
check "outer-surface threshold on a mesh" 2 "$calvaria" outer-surface "$assets/meshes/skull_low_resolution.obj" --threshold 1 --out "$work/o6.stl"
[[ ! -e "$work/o3.stl" && ! -e "$work/o4.stl" && ! -e "$work/o5.stl" && ! -e "$work/o6.stl" && ! -e "$work/o8.stl" ]] ||
  { echo "FAIL a refused outer surface wrote output"; failed=$((failed + 1)); }

# defect: a cylindrical craniectomy in the left parietal region of the bundled skull.
check "defect" 0 "$calvaria" defect "$assets/meshes/skull_low_resolution.obj" --center 60,10,150 --radius 25 \
  --out "$work/defective.stl" --piece "$work/piece.stl" && contains "defect watertight" "$work/out" "watertight" &&
  check "defect piece" 0 "$calvaria" info "$work/piece.stl" && contains "piece watertight" "$work/out" "watertight       yes"
check "defect off the bone" 2 "$calvaria" defect "$assets/meshes/skull_low_resolution.obj" --center 400,0,0 \
  --radius 10 --out "$work/d2.stl" --piece "$work/p2.stl" && contains "defect off the bone" "$work/err" "does not cut the skull"
[[ ! -e "$work/d2.stl" && ! -e "$work/p2.stl" ]] || { echo "FAIL a failed defect wrote output"; failed=$((failed + 1)); }
# cut: two planes through the bundled skull give four watertight segments and a report; a mesh that
# is not closed, a bad plane and a second cut into the same folder with fewer segments.
check "cut" 0 "$calvaria" cut "$assets/meshes/skull_low_resolution.obj" --plane 0,-60,120,0,0.4,1 --plane 0,-60,120,1,0,0 \
  --out "$work/cut" && contains "cut segments" "$work/out" "segment_4.stl" &&
  contains "cut report" "$work/cut/report.json" '"watertight": true' &&
  check "cut segment" 0 "$calvaria" info "$work/cut/segment_4.stl" && contains "cut segment watertight" "$work/out" "watertight       yes"
check "cut again, one plane" 0 "$calvaria" cut "$assets/meshes/skull_low_resolution.obj" --plane 0,-60,120,0,0.4,1 --kerf 0 \
  --out "$work/cut" && [[ -e "$work/cut/segment_2.stl" && ! -e "$work/cut/segment_3.stl" ]] ||
  { echo "FAIL a second cut left the first cut's extra segments"; failed=$((failed + 1)); }
printf 'v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nf 1 3 2\nf 1 2 4\nf 2 3 4\n' >"$work/open.obj"  # a tetrahedron without one face
check "cut open mesh" 2 "$calvaria" cut "$work/open.obj" --plane 0,0,0,1,0,0 --out "$work/cut_open" &&
  contains "cut open mesh" "$work/err" "not watertight"
check "cut bad plane" 2 "$calvaria" cut "$assets/meshes/skull_low_resolution.obj" --plane 0,0,0,0,0 --out "$work/cut_bad" &&
  contains "cut bad plane" "$work/err" "X,Y,Z,NX,NY,NZ"
check "cut plane without normal" 2 "$calvaria" cut "$assets/meshes/skull_low_resolution.obj" --plane 0,0,0,0,0,0 --out "$work/cut_bad" &&
  contains "cut plane without normal" "$work/err" "no length"
# cut along a closed path on the CT skull: a bone flap comes out; a path file that is not JSON,
# one with a point off the bone and one that names no path are refused with the file named.
check "cut path" 0 "$calvaria" cut "$data/ct_skull_40k.stl" --path "$data/flap_path.json" --out "$work/cut_path" &&
  contains "cut path report" "$work/cut_path/report.json" '"closed": true' &&
  check "cut path flap" 0 "$calvaria" info "$work/cut_path/segment_2.stl" && contains "cut path flap watertight" "$work/out" "watertight       yes"
echo '{"points": [[0, 0' > "$work/broken_path.json"
check "cut path not JSON" 2 "$calvaria" cut "$data/ct_skull_40k.stl" --path "$work/broken_path.json" --out "$work/cut_bad" &&
  contains "cut path not JSON" "$work/err" "broken_path.json: not a JSON file"
echo '{"points": [[300, -40, 600], [290, -30, 533]]}' > "$work/far_path.json"
check "cut path off the bone" 2 "$calvaria" cut "$data/ct_skull_40k.stl" --path "$work/far_path.json" --out "$work/cut_bad" &&
  contains "cut path off the bone" "$work/err" "point 1 (300.0, -40.0, 600.0) lies"
check "cut nothing" 2 "$calvaria" cut "$data/ct_skull_40k.stl" --out "$work/cut_bad" &&
  contains "cut nothing" "$work/err" "at least one --plane or --path"
[[ ! -e "$work/cut_open" && ! -e "$work/cut_bad" ]] || { echo "FAIL a refused cut created its output folder"; failed=$((failed + 1)); }
# implant: an intact skull has no defect to design for; the error says how to give one, nothing is written.
check "implant without a defect" 2 "$calvaria" implant "$assets/meshes/skull_low_resolution.obj" --out "$work/implant.stl" &&
  contains "implant without a defect" "$work/err" "--defect-center"
[[ ! -e "$work/implant.stl" ]] || { echo "FAIL a failed implant wrote output"; failed=$((failed + 1)); }
check "implant bad smoothing" 2 "$calvaria" implant "$work/defective.stl" --defect-center 60,10,150 --smoothing-radius 0 \
  --out "$work/implant.stl" && contains "implant bad smoothing" "$work/err" "radius x"
check "defect bad centre" 2 "$calvaria" defect "$assets/meshes/skull_low_resolution.obj" --center 1,2 --radius 10 \
  --out "$work/d3.stl" --piece "$work/p3.stl"

# run: a plan in a folder of its own, twice, byte-identical.
mkdir -p "$work/plan"
cp "$data/good/cube_ascii.stl" "$work/plan/cube.stl"
sha=$(sha256sum "$work/plan/cube.stl" | cut -d' ' -f1)
cat >"$work/plan/plan.json" <<JSON
{"calvaria_plan": 1, "id": "cli", "date": "2026-12-13",
 "inputs": [{"id": "cube", "kind": "mesh", "path": "cube.stl", "sha256": "$sha"}],
 "products": [{"type": "clean_mesh", "id": "cube-clean", "input": "cube", "file": "cube.obj"}]}
JSON
check "run" 0 "$calvaria" run "$work/plan/plan.json" --out "$work/run1" &&
  check "run again" 0 "$calvaria" run "$work/plan/plan.json" --out "$work/run2" &&
  { if diff -r "$work/run1" "$work/run2" >/dev/null; then passed=$((passed + 1)); else
      echo "FAIL run is not deterministic"; failed=$((failed + 1)); fi; }
echo "solid changed" >>"$work/plan/cube.stl"
check "run changed input" 2 "$calvaria" run "$work/plan/plan.json" --out "$work/run3" &&
  contains "changed input" "$work/err" "changed since the plan recorded it"
[[ ! -e "$work/run3" ]] || { echo "FAIL a changed input still wrote products"; failed=$((failed + 1)); }

# demo: the bundled plan, deterministic across runs.
check "demo" 0 "$calvaria" demo --out "$work/demo1" && contains "demo" "$work/out" "demo products are in" &&
  check "demo again" 0 "$calvaria" demo --out "$work/demo2" &&
  { if diff -r "$work/demo1" "$work/demo2" >/dev/null; then passed=$((passed + 1)); else
      echo "FAIL demo is not deterministic"; failed=$((failed + 1)); fi; }
contains "demo skull from ct is watertight" "$work/demo1/report.json" '"watertight": true'
contains "demo implant is measured" "$work/demo1/report.json" '"dice_voxel_0_5_mm"'
check "demo plate section picture" 0 test -s "$work/demo1/pictures/plate_coronal.png"
check "demo plate outline" 0 test -s "$work/demo1/plate_outline.dxf"
# The demo's implant against the bone its 30 mm craniectomy removed from the real CT skull: outer
# surface within 1.0 mm on average and 2.0 mm at the 95th percentile, Dice at least 0.85.
figure() {  # figure KEY: the number after "KEY": in the demo implant's accuracy block
  sed -n '/"accuracy"/,$p' "$work/demo1/report.json" | grep -m1 "\"$1\"" | sed 's/.*: *\([0-9.]*\).*/\1/'
}
within() {  # within NAME VALUE OP LIMIT
  if awk -v v="$2" -v l="$4" "BEGIN { exit !(v $3 l) }"; then passed=$((passed + 1)); else
    echo "FAIL $1: $2 is not $3 $4"; failed=$((failed + 1)); fi
}
within "demo implant mean deviation" "$(figure mean)" "<=" 1.0
within "demo implant HD95" "$(figure hd95)" "<=" 2.0
# The demo's strip templates: A4 pages in points, one sheet each, drawn on their segments where the
# cut left them (golden image); a main point 20 mm off the forehead stops the run by name, no PDF.
check "template pdf" 0 pdfinfo "$work/demo1/templates/template_frontal_bone.pdf" &&
  contains "template pdf is A4" "$work/out" "595.276 x 841.89 pts (A4)" && contains "template pdf has one page" "$work/out" "Pages:           1"
contains "demo templates are reported" "$work/demo1/templates/report.json" '"type": "strip_template"'
check "render templates as cut" 0 "$calvaria" render "$assets/plans/templates.plan.json" --products "$work/demo1/templates" --as-cut \
  --view anterior --size 320x240 --out "$work/templates.png" &&
  golden "$work/templates.png" render_templates_as_cut.png
mkdir -p "$work/tpl/plans" "$work/tpl/meshes"
cp "$assets/meshes/skull.obj" "$work/tpl/meshes/"
sed 's/\[-36.0, -70.2, 159.5\]/[-36.0, -90.2, 159.5]/' "$assets/plans/templates.plan.json" >"$work/tpl/plans/bad.plan.json"
check "template point off the segment" 2 "$calvaria" run "$work/tpl/plans/bad.plan.json" --out "$work/tpl/out" &&
  contains "template point off the segment" "$work/err" "strip template 'strip-template-9' on segment 'bone-segment-4': main point 1"
[[ ! -e "$work/tpl/out/template_frontal_bone.pdf" ]] || { echo "FAIL a refused template still printed"; failed=$((failed + 1)); }
within "demo implant Dice" "$(figure dice_voxel_0_5_mm)" ">=" 0.85
# A 20 mm craniectomy on the midline of the occiput, close to the foramen magnum: mirroring has
# nothing to copy and the defect is found as an opening of the vault, not taken for the skull base;
# the implant is designed at it, without a centre, and measured against the removed bone: mean
# within 1.0 mm, HD95 within 2.0 mm, Dice at least 0.85.
mkdir -p "$work/occiput"
cp "$work/demo1/skull_from_ct.stl" "$work/occiput/"
cat >"$work/occiput/plan.json" <<JSON
{"calvaria_plan": 1, "id": "occiput", "date": "2026-12-14",
 "inputs": [{"id": "ct-skull", "kind": "mesh", "path": "skull_from_ct.stl"}],
 "entities": [{"type": "implant_design", "id": "implant-design-1", "skull": "occipital-defect", "template": "auto"}],
 "products": [{"type": "defect", "id": "occipital-defect", "input": "ct-skull", "file": "defective.stl", "piece_file": "piece.stl",
               "center": [311.0, 58.0, 485.0], "radius_mm": 20, "shape": "cylinder", "depth_mm": 30},
              {"type": "implant", "id": "implant", "design": "implant-design-1", "file": "implant.stl", "compare_with": "occipital-defect"},
              {"type": "plate", "id": "plate", "design": "implant-design-1", "file": "plate.stl"},
              {"type": "die", "id": "die", "plate": "plate", "file": "die.stl", "blank_diameter_mm": 220}]}
JSON
check "occipital midline implant found" 0 "$calvaria" run "$work/occiput/plan.json" --out "$work/occiput/out" &&
  contains "occipital defect found as an opening" "$work/occiput/out/report.json" '"found_by": "opening"'
occiput() { sed -n '/"accuracy"/,$p' "$work/occiput/out/report.json" | grep -m1 "\"$1\"" | sed 's/.*: *\([0-9.]*\).*/\1/'; }
within "occipital implant mean deviation" "$(occiput mean)" "<=" 1.0
within "occipital implant HD95" "$(occiput hd95)" "<=" 2.0
within "occipital implant Dice" "$(occiput dice_voxel_0_5_mm)" ">=" 0.85
# The plan's plate over the same defect and its die, as `calvaria run` makes them: both closed, the
# die millable, the plate's cutting outline beside it; a die that names no plate before it is refused.
contains "plan plate reported" "$work/occiput/out/report.json" '"type": "plate"' &&
  contains "plan plate outline reported" "$work/occiput/out/report.json" '"plate_outline.dxf"' &&
  check "plan plate outline written" 0 test -s "$work/occiput/out/plate_outline.svg" &&
  contains "plan die reported" "$work/occiput/out/report.json" '"millable": true' &&
  check "plan die solid" 0 "$calvaria" info "$work/occiput/out/die.stl" && contains "plan die watertight" "$work/out" "watertight       yes"
sed 's/"plate": "plate", "file": "die.stl"/"plate": "implant", "file": "die.stl"/' "$work/occiput/plan.json" >"$work/occiput/bad_die.plan.json"
check "plan die without a plate" 2 "$calvaria" run "$work/occiput/bad_die.plan.json" --out "$work/occiput/bad" &&
  contains "plan die without a plate" "$work/err" 'names no plate product listed before this one'
# The whole CT skull has no defect: its thin temporal bone, lost by the segmentation on both sides,
# and its ears are openings off the midline, and are not taken for one.
check "implant on the intact ct skull" 2 "$calvaria" implant "$work/occiput/skull_from_ct.stl" --out "$work/occiput/none.stl" &&
  contains "implant on the intact ct skull" "$work/err" "no defect found"
[[ ! -e "$work/occiput/none.stl" ]] || { echo "FAIL an implant was written for the intact skull"; failed=$((failed + 1)); }
# Given a centre on intact bone, the implant is refused, not made as a crumb of 2 mm³.
check "implant centred on intact bone" 2 "$calvaria" implant "$work/occiput/skull_from_ct.stl" --defect-center 350.1,-3.7,525.8 \
  --out "$work/occiput/none.stl" &&
  contains "implant centred on intact bone" "$work/err" "the bone is intact at the defect centre (350.1, -3.7, 525.7)"
[[ ! -e "$work/occiput/none.stl" ]] || { echo "FAIL an implant was written on intact bone"; failed=$((failed + 1)); }

# render: the demo's skull with its defect and its implant, as a PNG of the size asked for, the same
# bytes every time; a bad size, a missing product or another format is bad input.
check "render" 0 "$calvaria" render "$assets/plans/demo.plan.json" --products "$work/demo1" --view left --size 320x240 \
  --out "$work/left.png" && contains "render" "$work/out" "320x240, left view, 3 meshes"
contains "render png size" <(od -An -tx1 -j12 -N12 "$work/left.png" | tr -d ' \n'; echo) "4948445200000140000000f0"
check "render again" 0 "$calvaria" render "$assets/plans/demo.plan.json" --products "$work/demo1" --view left --size 320x240 \
  --out "$work/left2.png" && { if cmp -s "$work/left.png" "$work/left2.png"; then passed=$((passed + 1)); else
    echo "FAIL render is not deterministic"; failed=$((failed + 1)); fi; }
check "render mesh" 0 "$calvaria" render "$assets/meshes/skull_low_resolution.obj" --view superior --orthographic --size 64x48 \
  --out "$work/top.png" && contains "render mesh" "$work/out" "64x48, superior view, 1 mesh,"
check "render bad size" 2 "$calvaria" render "$assets/meshes/skull_low_resolution.obj" --size 320by240 --out "$work/x.png" &&
  contains "render bad size" "$work/err" "--size: expected WIDTHxHEIGHT"
check "render not made" 2 "$calvaria" render "$assets/plans/demo.plan.json" --products "$work/nowhere" --out "$work/x.png" &&
  contains "render not made" "$work/err" "not made yet"
check "render not png" 2 "$calvaria" render "$assets/meshes/skull_low_resolution.obj" --out "$work/x.jpg"
[[ ! -e "$work/x.png" && ! -e "$work/x.jpg" ]] || { echo "FAIL a rejected render wrote a picture"; failed=$((failed + 1)); }

# view: the desktop window under a virtual display shows exactly what render draws, before and after
# the window is resized (the swapchain is made again), with the validation layer watching.
if command -v xvfb-run >/dev/null; then
  viewer=(env CALVARIA_VULKAN_VALIDATION=1 xvfb-run -a -s "-screen 0 1280x1024x24" "$calvaria" view)
  check "view" 0 "${viewer[@]}" "$assets/meshes/skull_low_resolution.obj" --size 320x240 --view left --frames 3 --hide-panel \
    --screenshot "$work/window.png" && contains "view" "$work/out" "320x240, frame 3, 1 swapchain made" &&
    check "render as the window" 0 "$calvaria" render "$assets/meshes/skull_low_resolution.obj" --size 320x240 --view left \
      --out "$work/offscreen.png" &&
    { if cmp -s "$work/window.png" "$work/offscreen.png"; then passed=$((passed + 1)); else
        echo "FAIL the window shows another picture than render"; failed=$((failed + 1)); fi; }
  check "view resized" 0 "${viewer[@]}" "$assets/meshes/skull_low_resolution.obj" --size 320x240 --resize-to 400x300 \
    --hide-panel --view left --frames 6 --screenshot "$work/resized.png" && contains "view resized" "$work/out" "400x300, frame 6, 2 swapchains made" &&
    check "render as the resized window" 0 "$calvaria" render "$assets/meshes/skull_low_resolution.obj" --size 400x300 \
      --view left --out "$work/offscreen2.png" &&
    { if cmp -s "$work/resized.png" "$work/offscreen2.png"; then passed=$((passed + 1)); else
        echo "FAIL the resized window shows another picture than render"; failed=$((failed + 1)); fi; }
  # Minimised after frame 2 (under a window manager: on X11 minimising is the manager's work, and
  # the window keeps its size), the viewer draws nothing until the window is restored, then goes
  # on to show the same picture; without a manager the check says that it found none.
  check "view minimised" 0 env CALVARIA_VULKAN_VALIDATION=1 xvfb-run -a -s "-screen 0 1280x1024x24" "$here/with_window_manager.sh" \
    "$calvaria" view "$assets/meshes/skull_low_resolution.obj" --size 320x240 --view left --frames 6 --hide-panel \
    --minimise-after 2 --screenshot "$work/minimised.png" &&
    contains "view minimised" "$work/out" "minimised after frame 2: 5 waits without drawing, then restored" &&
    contains "view minimised and restored" "$work/out" "320x240, frame 6, 1 swapchain made" &&
    { if cmp -s "$work/minimised.png" "$work/offscreen.png"; then passed=$((passed + 1)); else
        echo "FAIL the restored window shows another picture than render"; failed=$((failed + 1)); fi; }
  check "view minimised without a window manager" 2 "${viewer[@]}" "$assets/meshes/skull_low_resolution.obj" --size 320x240 \
    --hide-panel --frames 6 --minimise-after 2 && contains "view minimised without a window manager" "$work/err" "is a window manager running?"
  # With its panel the window shows more than the scene: the panel's pixels differ from render's.
  check "view with panel" 0 "${viewer[@]}" "$assets/meshes/skull_low_resolution.obj" --size 320x240 --view left --frames 3 \
    --screenshot "$work/panel.png" &&
    { if cmp -s "$work/panel.png" "$work/offscreen.png"; then echo "FAIL the window's panel is not drawn"; failed=$((failed + 1));
      else passed=$((passed + 1)); fi; }
  # The panel works: a scripted click on its "Superior" button, then h hides it, shows exactly what
  # render draws from above.
  check "view panel button" 0 "${viewer[@]}" "$assets/meshes/skull_low_resolution.obj" --size 640x480 --view left \
    --script "$scripts/panel_superior.json" --screenshot "$work/clicked.png" &&
    check "render from above" 0 "$calvaria" render "$assets/meshes/skull_low_resolution.obj" --size 640x480 --view superior \
      --out "$work/superior.png" &&
    { if cmp -s "$work/clicked.png" "$work/superior.png"; then passed=$((passed + 1)); else
        echo "FAIL the panel's Superior button does not give the superior view"; failed=$((failed + 1)); fi; }
  # Editing a plan in the window, end to end: a scripted drag of the frontal bone 2 cm up with the
  # move tool (keys m, z), saved with the plan; the screenshot is compared with its golden image, the
  # plan read for the move (1 mm snaps: exactly 19 mm), the autosave gone after the save. A drag that
  # is undone before the save leaves the plan's pose as it was.
  mkdir -p "$work/edit/plans" "$work/edit/meshes" && cp "$assets/meshes/skull.obj" "$work/edit/meshes/" &&
    cp "$assets/plans/osteotomy.plan.json" "$work/edit/plans/"
  check "view edits" 0 "${viewer[@]}" "$work/edit/plans/osteotomy.plan.json" --size 320x240 --view left --hide-panel \
    --script "$scripts/drag_frontal_bone.json" --screenshot "$work/edited.png" &&
    golden "$work/edited.png" view_drag_frontal_bone.png &&
    { if tr -d ' \n' <"$work/edit/plans/osteotomy.plan.json" | grep -qF '"name":"Frontalbone","osteotomy":"osteotomy","seed":[0.0,-80.0,150.0],"rotation":[1.0,0.0,0.0,0.0],"translation":[0.0,-10.0,19.0]'
      then passed=$((passed + 1)); else echo "FAIL the saved plan does not hold the 19 mm move"; failed=$((failed + 1)); fi; }
  [[ ! -e "$work/edit/plans/osteotomy.plan.json.autosave" ]] || { echo "FAIL the save left the autosave"; failed=$((failed + 1)); }
  sed 's/"command": "save"/"command": "undo"}, {"frame": 9, "command": "save"/' "$scripts/drag_frontal_bone.json" >"$work/undo.json"
  check "view undoes" 0 "${viewer[@]}" "$work/edit/plans/osteotomy.plan.json" --size 320x240 --view left --hide-panel \
    --script "$work/undo.json" &&
    { if tr -d ' \n' <"$work/edit/plans/osteotomy.plan.json" | grep -qF '"translation":[0.0,-10.0,19.0]'
      then passed=$((passed + 1)); else echo "FAIL an undone drag changed the saved plan"; failed=$((failed + 1)); fi; }
  # Draw a closed cut path on the CT skull seen from above (l, six clicks, a click back on the
  # first), cut along it (k) and save: the plan holds the closed path and an osteotomy along it,
  # and the window shows the flap, tinted, inside the orange path.
  mkdir -p "$work/flap" && cp "$data/ct_skull_40k.stl" "$work/flap/" &&
    printf '{"calvaria_plan": 1, "id": "flap", "title": "Flap", "date": "2026-12-13", "inputs": [{"id": "skull", "kind": "mesh", "path": "ct_skull_40k.stl"}], "products": []}\n' >"$work/flap/flap.plan.json"
  check "view draws a cut path" 0 "${viewer[@]}" "$work/flap/flap.plan.json" --size 640x480 --view superior --hide-panel \
    --script "$scripts/draw_flap_path.json" --screenshot "$work/flap.png" &&
    golden "$work/flap.png" view_draw_flap_path.png &&
    contains "view saved the closed path" "$work/flap/flap.plan.json" '"closed": true' &&
    contains "view saved the osteotomy along it" "$work/flap/flap.plan.json" '"paths": ['
  # Markers of an implant design on the CT skull: e and three clicks (edge, outside), s and two
  # (surface, outside), i and one (surface, inside), then the first edge marker dragged along the
  # bone; the saved plan holds the six with their kinds, the dragged one moved.
  printf '{"calvaria_plan": 1, "id": "markers", "title": "Markers", "date": "2026-12-13", "inputs": [{"id": "skull", "kind": "mesh", "path": "ct_skull_40k.stl"}], "entities": [{"type": "implant_design", "id": "implant-design-1", "skull": "skull"}], "products": []}\n' >"$work/flap/markers.plan.json"
  check "view places markers" 0 "${viewer[@]}" "$work/flap/markers.plan.json" --size 640x480 --view superior \
    --script "$scripts/place_markers.json" &&
    { counts=$(tr -d ' \n' <"$work/flap/markers.plan.json" | grep -o '"kind":"[a-z]*","side":"[a-z]*"' | sort | uniq -c | tr -s ' ' | tr '\n' ';')
      if [[ "$counts" == ' 3 "kind":"edge","side":"outside"; 1 "kind":"surface","side":"inside"; 2 "kind":"surface","side":"outside";' ]]
      then passed=$((passed + 1)); else echo "FAIL the placed markers are not 3 edge/outside, 2 surface/outside, 1 surface/inside: $counts"; failed=$((failed + 1)); fi; }
  # Measuring: d and two clicks, a and three, g and one (to the plan's reference point): the saved
  # plan holds the three measurements.
  printf '{"calvaria_plan": 1, "id": "measure", "title": "Measure", "date": "2026-12-13", "next_entity_number": 21, "inputs": [{"id": "skull", "kind": "mesh", "path": "ct_skull_40k.stl"}], "entities": [{"type": "reference_point", "id": "reference-point-20", "name": "Bregma", "position": [310, -20, 537]}], "products": []}\n' >"$work/flap/measure.plan.json"
  check "view measures" 0 "${viewer[@]}" "$work/flap/measure.plan.json" --size 640x480 --view superior --hide-panel \
    --script "$scripts/measure.json" &&
    { kinds=$(tr -d ' \n' <"$work/flap/measure.plan.json" | grep -o '"type":"measurement","id":"[a-z0-9-]*","kind":"[a-z_]*"' | grep -o '"kind":"[a-z_]*"' | tr '\n' ' ')
      if [[ "$kinds" == '"kind":"distance" "kind":"angle" "kind":"to_reference" ' ]]; then passed=$((passed + 1))
      else echo "FAIL the saved measurements are not a distance, an angle and one to the reference point: $kinds"; failed=$((failed + 1)); fi; }
  # A cutting plane raised with its gizmo (t, a drag up its normal's arrow): the window shows its new
  # curve on the bone (golden image), the saved plan the plane 12 mm higher (1 mm snaps), unturned.
  printf '{"calvaria_plan": 1, "id": "plane", "title": "Plane", "date": "2026-12-14", "next_entity_number": 2, "inputs": [{"id": "skull", "kind": "mesh", "path": "ct_skull_40k.stl"}], "entities": [{"type": "cutting_plane", "id": "cutting-plane-1", "name": "Vertex", "point": [310, -30, 500], "normal": [0, 0, 1]}], "products": []}\n' >"$work/flap/plane.plan.json"
  check "view raises a plane" 0 "${viewer[@]}" "$work/flap/plane.plan.json" --size 640x480 --view left --hide-panel \
    --script "$scripts/raise_plane.json" --screenshot "$work/plane.png" &&
    golden "$work/plane.png" view_raise_plane.png &&
    { if tr -d ' \n' <"$work/flap/plane.plan.json" | grep -qF '"point":[310.0,-30.0,512.0],"normal":[0.0,0.0,1.0]'
      then passed=$((passed + 1)); else echo "FAIL the saved plan does not hold the plane raised 12 mm"; failed=$((failed + 1)); fi; }
  # A strip template laid out with the template tool (w) on the frontal bone the plan moves: four
  # clicks along the forehead, Enter, three on its main curve, Enter, save. The window shows the
  # strips (golden image); the saved plan holds the points and prints the template.
  printf '{"calvaria_plan": 1, "id": "frontal", "title": "Frontal advancement", "date": "2026-12-14", "next_entity_number": 6, "inputs": [{"id": "skull-mesh", "kind": "mesh", "path": "../meshes/skull.obj"}], "entities": [{"type": "cutting_plane", "id": "cutting-plane-1", "name": "Above the orbits", "point": [0, -80, 125], "normal": [0, 0.3, 1]}, {"type": "cutting_plane", "id": "cutting-plane-2", "name": "Behind the forehead", "point": [0, -40, 150], "normal": [0, 1, 0]}, {"type": "bone_segment", "id": "bone-segment-3", "name": "Frontal bone", "osteotomy": "osteotomy", "seed": [0, -80, 150], "rotation": [0.999391, -0.034899, 0, 0], "translation": [0, -8, 2]}], "products": [{"type": "osteotomy", "id": "osteotomy", "input": "skull-mesh", "file": "skull_segment.stl", "planes": ["cutting-plane-1", "cutting-plane-2"], "kerf_mm": 1}]}\n' >"$work/tpl/plans/frontal.plan.json"
  check "view lays out a template" 0 "${viewer[@]}" "$work/tpl/plans/frontal.plan.json" --size 640x480 --view anterior --hide-panel \
    --script "$scripts/strip_template.json" --screenshot "$work/strips.png" &&
    golden "$work/strips.png" view_strip_template.png &&
    { counts=$(tr -d ' \n' <"$work/tpl/plans/frontal.plan.json" | grep -o '"main_points":\[\[[^]]*\],\[[^]]*\],\[[^]]*\],\[[^]]*\]\],"cross_points":\[\[[^]]*\],\[[^]]*\],\[[^]]*\]\]' | wc -l)
      if [[ "$counts" == 1 ]]; then passed=$((passed + 1)); else echo "FAIL the saved plan does not hold a template of 4 main and 3 cross points"; failed=$((failed + 1)); fi; } &&
    check "print the laid out template" 0 "$calvaria" run "$work/tpl/plans/frontal.plan.json" --out "$work/tpl/printed" &&
    check "the laid out template's pdf" 0 pdfinfo "$work/tpl/printed/template_frontal_bone.pdf"
  # The implant preview: a 30 mm craniectomy in the CT skull, a plan with an implant design and no
  # markers; the window waits for the design made in the background, u takes its proposed markers
  # into the plan, and the design made again from them is shown (golden image) and saved.
  check "defect for the preview" 0 "$calvaria" defect "$data/ct_skull_40k.stl" --center 350.1,-3.7,525.8 --radius 30 \
    --out "$work/flap/skull_with_defect.stl" --piece "$work/flap/removed_bone.stl"
  printf '{"calvaria_plan": 1, "id": "preview", "title": "Preview", "date": "2026-12-14", "next_entity_number": 2, "inputs": [{"id": "skull", "kind": "mesh", "path": "skull_with_defect.stl"}], "entities": [{"type": "implant_design", "id": "implant-design-1", "skull": "skull", "defect_center": [350.1, -3.7, 525.8]}], "products": []}\n' >"$work/flap/preview.plan.json"
  check "view previews the implant" 0 "${viewer[@]}" "$work/flap/preview.plan.json" --size 640x480 --view superior --hide-panel \
    --script "$scripts/implant_preview.json" --screenshot "$work/preview.png" &&
    golden "$work/preview.png" view_implant_preview.png &&
    { markers=$(tr -d ' \n' <"$work/flap/preview.plan.json" | grep -o '"kind":"[a-z]*","side":"[a-z]*"' | wc -l)
      if ((markers > 100)); then passed=$((passed + 1)); else echo "FAIL the proposed markers were not taken into the plan ($markers)"; failed=$((failed + 1)); fi; }
  # The plate's outline proposed in the window (the script's command, as the design panel's button
  # and the headset's menu give it): a closed cut path on the bone, the plan's plate made from it.
  printf '{"calvaria_plan": 1, "id": "outline", "title": "Outline", "date": "2026-12-18", "next_entity_number": 2, "inputs": [{"id": "skull", "kind": "mesh", "path": "skull_with_defect.stl"}], "entities": [{"type": "implant_design", "id": "implant-design-1", "skull": "skull", "defect_center": [350.1, -3.7, 525.8]}], "products": [{"type": "plate", "id": "plate", "design": "implant-design-1", "file": "plate.stl"}]}\n' >"$work/flap/outline.plan.json"
  echo '{"events": [{"frame": 2, "command": "wait_for_implant"}, {"frame": 3, "command": "propose_plate_outline"}, {"frame": 4, "command": "save"}]}' >"$work/outline_script.json"
  check "view proposes the plate outline" 0 "${viewer[@]}" "$work/flap/outline.plan.json" --size 640x480 --hide-panel \
    --script "$work/outline_script.json" --screenshot "$work/outline.png" &&
    contains "the plate's outline in the plan" "$work/flap/outline.plan.json" '"outline": "cut-path-2"' &&
    check "plate from the drawn outline" 0 "$calvaria" run "$work/flap/outline.plan.json" --out "$work/flap/outlined" &&
    contains "plate made from the outline" "$work/flap/outlined/report.json" '"outline_from": "cut-path-2"'
  # The plate's parameters changed in the window (as the panel's sliders and the headset's buttons
  # change them): the plate made again in the background with them, its proposed screw holes taken
  # into the plan one by one, and the plan saved with them.
  printf '{"calvaria_plan": 1, "id": "parameters", "title": "Parameters", "date": "2026-12-21", "next_entity_number": 2, "inputs": [{"id": "skull", "kind": "mesh", "path": "skull_with_defect.stl"}], "entities": [{"type": "implant_design", "id": "implant-design-1", "skull": "skull", "defect_center": [350.1, -3.7, 525.8]}], "products": [{"type": "plate", "id": "plate", "design": "implant-design-1", "file": "plate.stl"}]}\n' >"$work/flap/parameters.plan.json"
  echo '{"events": [{"frame": 2, "command": "wait_for_implant"}, {"frame": 3, "plate": {"overlap": 12, "thickness": 0.7, "screw_spacing": 15}}, {"frame": 4, "command": "wait_for_plate"}, {"frame": 5, "command": "take_proposed_screws"}, {"frame": 6, "command": "wait_for_plate"}, {"frame": 7, "command": "save"}]}' >"$work/parameters_script.json"
  check "view changes the plate's parameters" 0 "${viewer[@]}" "$work/flap/parameters.plan.json" --size 900x700 --view superior \
    --script "$work/parameters_script.json" --screenshot "$work/plate_parameters.png" &&
    contains "the plate's overlap saved" "$work/flap/parameters.plan.json" '"overlap_mm": 12.0' &&
    contains "the plate's thickness saved" "$work/flap/parameters.plan.json" '"thickness_mm": 0.7' &&
    contains "the screw holes picked one by one" "$work/flap/parameters.plan.json" '"screw_positions": [' &&
    check "plate with the picked screw holes" 0 "$calvaria" run "$work/flap/parameters.plan.json" --out "$work/flap/parameters" &&
    contains "the picked screw holes drilled" "$work/flap/parameters/report.json" '"diameter_mm": 1.6'
else
  echo "FAIL xvfb-run is missing (scripts/install-deps.sh installs xvfb)"; failed=$((failed + 1))
fi
check "view without display" 2 env -u DISPLAY -u WAYLAND_DISPLAY "$calvaria" view "$assets/meshes/skull_low_resolution.obj" --frames 1 &&
  contains "view without display" "$work/err" "no display"

# implant on the demo's craniectomy: from the command line, then from a plan that records its markers,
# which then give the same implant again.
defective="$work/demo1/skull_with_defect.stl"
check "implant" 0 "$calvaria" implant "$defective" --defect-center 350.1,-3.7,525.8 --out "$work/implant.stl" \
  --report "$work/implant.json" && contains "implant report" "$work/implant.json" '"outside_edge"' &&
  check "implant solid" 0 "$calvaria" info "$work/implant.stl" && contains "implant watertight" "$work/out" "watertight       yes"
# A cranioplasty plate over the same defect: closed, on the bone in the overlap; bad sizes refused.
check "plate" 0 "$calvaria" plate "$defective" --defect-center 350.1,-3.7,525.8 --out "$work/plate.stl" --report "$work/plate.json" &&
  contains "plate spline by cross-validation" "$work/out" "(generalised cross-validation)" &&
  contains "plate report" "$work/plate.json" '"overlap_gap_mm"' &&
  check "plate solid" 0 "$calvaria" info "$work/plate.stl" && contains "plate watertight" "$work/out" "watertight       yes"
check "plate overlap 0" 2 "$calvaria" plate "$defective" --overlap 0 --out "$work/refused_plate.stl" &&
  contains "plate overlap 0" "$work/err" "the overlap must be more than 0 mm"
check "plate too thick" 2 "$calvaria" plate "$defective" --thickness 5 --out "$work/refused_plate.stl" &&
  contains "plate too thick" "$work/err" "a thickness of 5 mm is outside 0.1-3 mm"
check "plate smoothing" 2 "$calvaria" plate "$defective" --smoothing lots --out "$work/refused_plate.stl" &&
  contains "plate smoothing" "$work/err" "--smoothing: expected gcv or a number"
# With screw holes every 12 mm round the overlap and perforations every 5 mm over the defect: still
# closed once written as STL's floats, the holes counted and reported. Its cutting outline as DXF,
# read by ezdxf (another program): no errors in its audit, one closed outline on CUT, one closed
# loop on HOLES per hole in the report; as SVG with one path per loop.
check "plate with holes" 0 "$calvaria" plate "$defective" --defect-center 350.1,-3.7,525.8 --screw-holes 12 --perforations 5 \
  --out "$work/drilled_plate.stl" --report "$work/drilled_plate.json" --outline "$work/outline.dxf" --outline "$work/outline.svg" &&
  contains "plate holes printed" "$work/out" "screw holes of 1.6 mm" &&
  contains "plate holes reported" "$work/drilled_plate.json" '"diameter_mm": 1.5' &&
  check "drilled plate solid" 0 "$calvaria" info "$work/drilled_plate.stl" && contains "drilled plate watertight" "$work/out" "watertight       yes" &&
  check "outline dxf read by ezdxf" 0 /usr/bin/python3 -c '
import json, sys, ezdxf
doc = ezdxf.readfile(sys.argv[1])
report = json.load(open(sys.argv[2]))
holes = len(report["screw_holes"]) + len(report["perforations"])
loops = {layer: [e for e in doc.modelspace().query("POLYLINE") if e.dxf.layer == layer] for layer in ("CUT", "HOLES")}
assert len(doc.audit().errors) == 0, "audit errors"
assert len(loops["CUT"]) == 1 and len(loops["HOLES"]) == holes > 0, (len(loops["CUT"]), len(loops["HOLES"]), holes)
assert all(e.is_closed for e in loops["CUT"] + loops["HOLES"]), "an open loop"
print(holes, "holes")' "$work/outline.dxf" "$work/drilled_plate.json" &&
  { paths=$(grep -c '<path id="' "$work/outline.svg"); loops=$(($(grep -o '"diameter_mm"' "$work/drilled_plate.json" | wc -l) + 1))
    if [[ "$paths" == "$loops" ]]; then passed=$((passed + 1)); else echo "FAIL the outline svg has $paths paths for $loops loops"; failed=$((failed + 1)); fi; }
check "plate overlap side" 2 "$calvaria" plate "$defective" --overlap-side lower=4 --out "$work/refused_plate.stl" &&
  contains "plate overlap side" "$work/err" "--overlap-side: expected SIDE=MM with SIDE left, right"
check "plate outline format" 2 "$calvaria" plate "$defective" --outline "$work/outline.pdf" --out "$work/refused_plate.stl" &&
  contains "plate outline format" "$work/err" "the cutting outline is written as .svg or .dxf"
check "plate screw holes too close" 2 "$calvaria" plate "$defective" --screw-holes 3 --out "$work/refused_plate.stl" &&
  contains "plate screw holes too close" "$work/err" "screw holes must be at least 5 mm apart"
[[ ! -e "$work/refused_plate.stl" ]] && passed=$((passed + 1)) || { echo "FAIL a refused plate left a file"; failed=$((failed + 1)); }
# Its hydroforming die: the 150 mm blank does not cover this plate with its extension and collar (the
# refusal names the diameter needed); with a larger blank the die is a closed block, millable with the
# 3 mm ball; a trench deeper than half its width and a mesh that is no plate are refused.
check "die blank too small" 2 "$calvaria" die "$work/plate.stl" --out "$work/die.stl" &&
  contains "die blank too small" "$work/err" "the blank must be at least"
check "die" 0 "$calvaria" die "$work/plate.stl" --blank 220 --out "$work/die.stl" --report "$work/die.json" &&
  contains "die millable" "$work/out" "millable with a 3.0 mm ball end" && contains "die report" "$work/die.json" '"smallest_hollow_radius_mm"' &&
  check "die solid" 0 "$calvaria" info "$work/die.stl" && contains "die watertight" "$work/out" "watertight       yes"
check "die trench overhangs" 2 "$calvaria" die "$work/plate.stl" --blank 220 --trench 2,3 --out "$work/refused_die.stl" &&
  contains "die trench overhangs" "$work/err" "deeper than half its width is an undercut"
check "die from no plate" 2 "$calvaria" die "$work/implant.stl" --blank 220 --out "$work/refused_die.stl" &&
  contains "die from no plate" "$work/err" "implant.stl: die: the mesh is no plate"
[[ ! -e "$work/refused_die.stl" ]] && passed=$((passed + 1)) || { echo "FAIL a refused die left a file"; failed=$((failed + 1)); }
# The sphere template on the same defect: bent onto the bone next to it (the report and the output say
# by how much at the centre), or with --plain-sphere the fitted sphere alone, another implant;
# --plain-sphere with the mirror template is refused.
check "implant sphere" 0 "$calvaria" implant "$defective" --defect-center 350.1,-3.7,525.8 --template sphere \
  --out "$work/bent.stl" --report "$work/bent.json" &&
  contains "implant sphere bend printed" "$work/out" "template bend" &&
  contains "implant sphere bend reported" "$work/bent.json" '"bend_at_centre_mm"'
check "implant plain sphere" 0 "$calvaria" implant "$defective" --defect-center 350.1,-3.7,525.8 --template sphere --plain-sphere \
  --out "$work/plain.stl" --report "$work/plain.json" &&
  { if grep -q bend_at_centre_mm "$work/plain.json" || cmp -s "$work/bent.stl" "$work/plain.stl"; then
      echo "FAIL the plain sphere was bent"; failed=$((failed + 1)); else passed=$((passed + 1)); fi; }
check "implant plain sphere with the mirror" 2 "$calvaria" implant "$defective" --defect-center 350.1,-3.7,525.8 --template mirror \
  --plain-sphere --out "$work/x.stl" && contains "implant plain sphere with the mirror" "$work/err" "--plain-sphere is for the sphere"
[[ ! -e "$work/x.stl" ]] || { echo "FAIL a refused implant wrote output"; failed=$((failed + 1)); }
mkdir -p "$work/case"
cat >"$work/case/plan.json" <<JSON
{"calvaria_plan": 1, "id": "case", "date": "2026-12-13", "next_entity_number": 2,
 "inputs": [{"id": "skull", "kind": "mesh", "path": "$defective"}],
 "entities": [{"type": "implant_design", "id": "implant-design-1", "skull": "skull", "defect_center": [350.1, -3.7, 525.8]}],
 "products": [{"type": "implant", "id": "implant", "design": "implant-design-1"}]}
JSON
check "implant record" 0 "$calvaria" implant "$defective" --plan "$work/case/plan.json" --record --out "$work/recorded.stl" &&
  contains "implant recorded" "$work/case/plan.json" '"kind": "edge"' &&
  check "implant from recorded markers" 0 "$calvaria" implant "$defective" --plan "$work/case/plan.json" --out "$work/again.stl" &&
  { if cmp -s "$work/recorded.stl" "$work/again.stl"; then passed=$((passed + 1)); else
      echo "FAIL recorded markers gave another implant"; failed=$((failed + 1)); fi; }
check "implant record without plan" 2 "$calvaria" implant "$defective" --record --out "$work/x.stl" &&
  contains "implant record without plan" "$work/err" "--record needs --plan"

# A patient's CT as a hospital's archive gives it: DICOM series written with GDCM from the bundled CT
# (stored as HU + 1024), two series in one folder, file names in no order; then a plan from it.
"$write_dicom" "$assets/ct/headsq.mhd" "$work/dicom/thin" --hu-offset 1024 --shuffle --uid 1.2.826.0.1.3680043.2.1125.7.1 \
  --description "Head 1.5 mm" >/dev/null
"$write_dicom" "$assets/ct/headsq.mhd" "$work/dicom/jpeg" --hu-offset 1024 --top-first --jpeg --uid 1.2.826.0.1.3680043.2.1125.7.2 \
  --description "Head JPEG" --size 32 32 40 --prefix J >/dev/null
check "info dicom" 0 "$calvaria" info "$work/dicom" &&
  contains "info dicom lists series" "$work/out" "DICOM series     2" &&
  contains "info dicom marks the default" "$work/out" "* 1.2.826.0.1.3680043.2.1125.7.1  CT    93 slices of 64 x 64  \"Head 1.5 mm\"" &&
  contains "info dicom HU" "$work/out" "-1024 .. 2902 HU" &&
  contains "info dicom threshold" "$work/out" "bone threshold   300"
check "info dicom series" 0 "$calvaria" info "$work/dicom" --series 1.2.826.0.1.3680043.2.1125.7.2 &&
  contains "info dicom other series" "$work/out" "voxels           32 x 32 x 40 (int16)"
check "convert-volume dicom" 0 "$calvaria" convert-volume "$work/dicom" "$work/ct.nii.gz" &&
  check "convert-volume back" 0 "$calvaria" info "$work/ct.nii.gz" &&
  contains "convert-volume keeps HU" "$work/out" "-1024 .. 2902 HU"
check "convert-volume unknown" 2 "$calvaria" convert-volume "$work/dicom" "$work/ct.vti" &&
  contains "convert-volume unknown" "$work/err" "unknown volume format '.vti' to write"
check "mesh-from-volume dicom" 0 "$calvaria" mesh-from-volume "$work/dicom" --bone --largest-component --out "$work/ct_bone.stl" &&
  contains "mesh-from-volume dicom threshold" "$work/out" "threshold        300 HU" &&
  contains "mesh-from-volume dicom watertight" "$work/out" "watertight       yes"
check "mesh-from-volume bone on a mask" 2 "$calvaria" mesh-from-volume "$assets/volumes/Skull.nrrd" --bone --out "$work/x.stl" &&
  contains "mesh-from-volume bone on a mask" "$work/err" "--bone thresholds a CT in Hounsfield units"
mkdir -p "$work/patient"
check "new" 0 "$calvaria" new "$work/patient/case.plan.json" --ct "$work/dicom" &&
  contains "new records the series" "$work/patient/case.plan.json" '"series": "1.2.826.0.1.3680043.2.1125.7.1"' &&
  contains "new path is relative" "$work/patient/case.plan.json" '"path": "../dicom"' &&
  check "new then run" 0 "$calvaria" run "$work/patient/case.plan.json" --out "$work/patient/out" &&
  contains "new then run verified" "$work/patient/out/report.json" '"status": "verified"' &&
  check "new skull" 0 "$calvaria" info "$work/patient/out/skull.stl" &&
  contains "new skull watertight" "$work/out" "watertight       yes"
# The skull's section curve on the CT slices, as the papers check their products (golden pictures).
check "render slice coronal" 0 "$calvaria" render "$work/patient/case.plan.json" --products "$work/patient/out" \
  --slice coronal:100 --size 400x300 --out "$work/slice_coronal.png" &&
  contains "render slice coronal" "$work/out" "window bone (L 500, W 2000)" && golden "$work/slice_coronal.png" slice_coronal.png
# The viewer shows the plan's CT slices in the 3D scene (the panel, which moves them, hidden: it shows the frame time).
if command -v xvfb-run >/dev/null; then
  check "view ct slices" 0 env CALVARIA_VULKAN_VALIDATION=1 xvfb-run -a -s "-screen 0 1280x1024x24" "$calvaria" view \
    "$work/patient/case.plan.json" --products "$work/patient/out" --slice axial:60 --slice sagittal --view left --hide-panel \
    --size 640x480 --frames 3 --screenshot "$work/view_ct_slices.png" && golden "$work/view_ct_slices.png" view_ct_slices.png
  # The three 2D views: a click on the bone in 3D puts the crosshair there (the coronal and sagittal
  # views through it), then the wheel over the axial view scrolls it six slices up.
  cat >"$work/views_script.json" <<'JSON'
{"events": [{"frame": 2, "cursor": [520, 200]}, {"frame": 3, "left": true}, {"frame": 4, "left": false},
            {"frame": 5, "cursor": [138, 558]}, {"frame": 6, "scroll": 6}, {"frame": 7}]}
JSON
  check "view slice views" 0 env CALVARIA_VULKAN_VALIDATION=1 xvfb-run -a -s "-screen 0 1280x1024x24" "$calvaria" view \
    "$work/patient/case.plan.json" --products "$work/patient/out" --slice-views --hide-panel --size 960x720 \
    --script "$work/views_script.json" --screenshot "$work/view_slice_views.png" && golden "$work/view_slice_views.png" view_slice_views.png
  check "view slice views without ct" 2 xvfb-run -a "$calvaria" view "$assets/meshes/skull.obj" --slice-views --frames 1 &&
    contains "view slice views without ct" "$work/err" "--slice-views: no CT to show"
  # Dropped on the window: a DICOM folder alone shows its bone and the 2D views (golden); a file of no
  # kind the viewer opens is refused in the panel and on stderr, the view kept; a plan opens for editing.
  printf '{"events": [{"frame": 2, "drop": ["%s"]}, {"frame": 4}]}' "$work/dicom/thin" >"$work/drop_scan.json"
  check "view drop scan" 0 env CALVARIA_VULKAN_VALIDATION=1 xvfb-run -a -s "-screen 0 1280x1024x24" "$calvaria" view \
    "$assets/meshes/skull_low_resolution.obj" --hide-panel --size 960x720 --script "$work/drop_scan.json" \
    --screenshot "$work/view_dropped_scan.png" && golden "$work/view_dropped_scan.png" view_dropped_scan.png
  echo "notes" >"$work/notes.txt"
  printf '{"events": [{"frame": 2, "drop": ["%s"]}, {"frame": 3, "drop": ["%s"]}, {"frame": 5}]}' "$work/notes.txt" \
    "$work/patient/case.plan.json" >"$work/drop_plan.json"
  check "view drop refused then plan" 0 xvfb-run -a "$calvaria" view "$assets/meshes/skull_low_resolution.obj" --size 320x240 \
    --script "$work/drop_plan.json" &&
    contains "view drop refused" "$work/err" "could not open: $work/notes.txt: not a plan (.json), a mesh (.stl, .obj, .ply) or a scan" &&
    contains "view drop plan meshes its scan" "$work/out" "case.plan.json: meshing the scan 'ct' for the surface 'skull'"
fi
check "render slice threshold" 0 "$calvaria" render "$work/patient/case.plan.json" --slice axial:60 --threshold 300 --size 200x200 \
  --out "$work/threshold.png" && [[ -s "$work/threshold.png" ]] && passed=$((passed + 1))
check "render threshold without slice" 2 "$calvaria" render "$work/patient/case.plan.json" --threshold 300 --out "$work/x.png" &&
  contains "render threshold without slice" "$work/err" "--threshold go with --slice"
check "render slice out of range" 2 "$calvaria" render "$work/patient/case.plan.json" --slice axial:900 --out "$work/x.png" &&
  contains "render slice out of range" "$work/err" "the volume spans axial"
check "render slice unknown" 2 "$calvaria" render "$work/patient/case.plan.json" --slice oblique:3 --out "$work/x.png" &&
  contains "render slice unknown" "$work/err" "expected axial:Z, coronal:Y, sagittal:X or plane:ID"
check "render slice without ct" 2 "$calvaria" render "$assets/meshes/skull_low_resolution.obj" --slice axial --out "$work/x.png" &&
  contains "render slice without ct" "$work/err" "no CT to slice"
# Along a cutting plane: the bundled CT skull mask, the demo's surface of it and a plane tilted through the forehead.
mkdir -p "$work/oblique"
cat >"$work/oblique/plan.json" <<JSON
{"calvaria_plan": 1, "id": "oblique", "date": "2026-12-18", "next_entity_number": 2,
 "inputs": [{"id": "mask", "kind": "volume", "path": "$assets/volumes/Skull.nrrd"},
            {"id": "skull", "kind": "mesh", "path": "$work/demo1/skull_from_ct.stl"}],
 "entities": [{"type": "cutting_plane", "id": "cutting-plane-1", "name": "Frontal cut",
               "point": [300.0, -20.0, 520.0], "normal": [0.0, 0.6, 0.8]}],
 "products": [{"type": "clean_mesh", "id": "skull-clean", "input": "skull", "file": "skull.stl"}]}
JSON
check "render slice plane" 0 "$calvaria" render "$work/oblique/plan.json" --slice plane:cutting-plane-1 --size 400x300 \
  --out "$work/slice_plane.png" &&
  contains "render slice plane mask window" "$work/out" "window full range" && golden "$work/slice_plane.png" slice_plane.png
check "render slice no such plane" 2 "$calvaria" render "$work/oblique/plan.json" --slice plane:cutting-plane-9 --out "$work/x.png" &&
  contains "render slice no such plane" "$work/err" "no cutting plane or strip template 'cutting-plane-9'"
# A strip template's planes: the main plane (as the run's report has it), a strip's, an unknown strip.
check "render slice template plane" 0 "$calvaria" render "$assets/plans/templates.plan.json" --ct "$assets/volumes/Skull.nrrd" \
  --slice plane:strip-template-9 --size 200x150 --out "$work/template_plane.png" &&
  contains "render slice template plane is the main plane" "$work/out" "$(python3 -c '
import json, sys
report = json.load(open(sys.argv[1]))
plane = next(p for p in report["products"] if p["id"] == "frontal-template")["main_plane"]
print("normal (%s)" % ", ".join("%.4f" % x for x in plane["normal"]))' "$work/demo1/templates/report.json")"
check "render slice template strip" 0 "$calvaria" render "$assets/plans/templates.plan.json" --ct "$assets/volumes/Skull.nrrd" \
  --slice plane:strip-template-9/V1 --size 200x150 --out "$work/template_strip.png"
check "render slice template no strip" 2 "$calvaria" render "$assets/plans/templates.plan.json" --ct "$assets/volumes/Skull.nrrd" \
  --slice plane:strip-template-9/V9 --out "$work/x.png" &&
  contains "render slice template no strip" "$work/err" "strip template 'strip-template-9' has no strip 'V9' (it has H, V1"
# A DICOMDIR, as a CD from the archive holds it (written by GDCM's gdcmgendir), reads its series.
"$write_dicom" "$assets/ct/headsq.mhd" "$work/cd/DICOM/SER1" --hu-offset 1024 >/dev/null  # a DICOMDIR needs Explicit VR
(cd "$work/cd" && gdcmgendir -r -i DICOM -o DICOMDIR >/dev/null 2>&1)
check "info dicomdir" 0 "$calvaria" info "$work/cd/DICOMDIR" && contains "info dicomdir" "$work/out" "93 slices of 64 x 64"
check "new never overwrites" 2 "$calvaria" new "$work/patient/case.plan.json" --ct "$work/dicom" &&
  contains "new never overwrites" "$work/err" "already exists"
# Renaming the slices leaves the plan's hash as it was; a changed voxel stops the run.
for f in "$work/dicom/thin"/IM*; do mv "$f" "$work/dicom/thin/renamed_$(basename "$f")"; done
check "renamed slices verified" 0 "$calvaria" run "$work/patient/case.plan.json" --out "$work/patient/out2" &&
  contains "renamed slices verified" "$work/patient/out2/report.json" '"status": "verified"'
"$write_dicom" "$assets/ct/headsq.mhd" "$work/dicom/thin" --hu-offset 1000 --uid 1.2.826.0.1.3680043.2.1125.7.1 --prefix X >/dev/null
rm -f "$work/dicom/thin"/renamed_*
check "changed series stops the run" 2 "$calvaria" run "$work/patient/case.plan.json" --out "$work/patient/out3" &&
  contains "changed series stops the run" "$work/err" "changed since the plan recorded it"
# Every series that is not one regular grid: exit 2, one line naming the series and what is wrong.
bad_series() {  # bad_series NAME PHRASE WRITER_OPTIONS...
  local name=$1 phrase=$2
  shift 2
  "$write_dicom" "$assets/ct/headsq.mhd" "$work/bad/$name" --hu-offset 1024 "$@" >/dev/null
  check "dicom $name" 2 "$calvaria" info "$work/bad/$name" || return
  [[ $(wc -l <"$work/err") -eq 1 ]] || { echo "FAIL dicom $name: more than one line"; failed=$((failed + 1)); }
  contains "dicom $name" "$work/err" "$phrase"
}
bad_series missing "1 slice missing between" --skip 30
bad_series uneven "uneven slice spacing" --skew 30
bad_series sizes "slices of different sizes" --resize 5
bad_series tilt "gantry tilt of 15.00°" --tilt 15
mkdir -p "$work/bad/empty" && echo "not a scan" >"$work/bad/empty/readme.txt"
check "dicom empty" 2 "$calvaria" new "$work/bad/empty.plan.json" --ct "$work/bad/empty" &&
  contains "dicom empty" "$work/err" "no DICOM files found"
[[ ! -e "$work/bad/empty.plan.json" ]] || { echo "FAIL a refused scan wrote a plan"; failed=$((failed + 1)); }

# compare: the bundled skull moved by 2 mm and 3° and measured against itself is found back (ICP RMS
# and deviations under 0.01 mm); every file of the comparison is written; the table mode makes one
# PDF page per row; bad inputs are one-line refusals that leave no folder behind.
/usr/bin/python3 - "$assets/meshes/skull_low_resolution.obj" "$work/compare" <<'PYTHON'
import math, os, sys
source, folder = sys.argv[1:3]
os.makedirs(folder, exist_ok=True)
a = math.radians(3.0)
c, s = math.cos(a), math.sin(a)
with open(source) as lines, open(os.path.join(folder, "moved.obj"), "w") as moved, open(os.path.join(folder, "scan.xyz"), "w") as scan:
    for line in lines:
        if line.startswith("v "):
            x, y, z = (float(v) for v in line.split()[1:4])
            x, y = c * x - s * y + 2.0, s * x + c * y - 1.0
            moved.write(f"v {x:.6f} {y:.6f} {z:.6f}\n")
            scan.write(f"{x:.6f} {y:.6f} {z:.6f}\n")
        elif line.startswith("f "):
            moved.write(line)
PYTHON
check "compare moved skull" 0 "$calvaria" compare "$work/compare/moved.obj" "$assets/meshes/skull_low_resolution.obj" --out "$work/compare/one" &&
  /usr/bin/python3 - "$work/compare/one/report.json" <<'PYTHON' || { echo "FAIL compare report"; failed=$((failed + 1)); }
import json, math, sys
r = json.load(open(sys.argv[1]))
t = r["alignment"]["transform"]
assert len(t) == 16 and t[12:] == [0, 0, 0, 1], t
assert abs(r["alignment"]["rotation_degrees"] - 3.0) < 0.01, r["alignment"]
assert r["alignment"]["rms_mm"] < 0.01 and r["deviation"]["unsigned"]["p99"] < 0.01, r
assert set(r["deviation"]["signed"]) == {"min", "max", "mean", "sd", "rms", "p50", "p90", "p95", "p99"}
PYTHON
for f in report.json deviations.csv histogram.csv histogram.png comparison.pdf views/deviation_anterior.png views/deviation_inferior.png; do
  [[ -s "$work/compare/one/$f" ]] || { echo "FAIL compare wrote no $f"; failed=$((failed + 1)); }
done
contains "compare per-point csv" "$work/compare/one/deviations.csv" "x,y,z,x_on_b,y_on_b,z_on_b,signed_mm,unsigned_mm"
# The table's paths are relative to its own folder, or absolute.
skull_file="$(cd "$assets/meshes" && pwd)/skull_low_resolution.obj"
printf 'name,a,b,alignment\nmoved copy,moved.obj,%s,icp\nscan in place,scan.xyz,%s,none\n' "$skull_file" "$skull_file" >"$work/compare/pairs.csv"
check "compare table" 0 "$calvaria" compare --table "$work/compare/pairs.csv" --out "$work/compare/table" --no-pictures &&
  contains "compare table" "$work/out" "| 2 | scan in place | scan.xyz | skull_low_resolution.obj | none |" &&
  pdfinfo "$work/compare/table/comparisons.pdf" >"$work/pdfinfo" && contains "compare table pages" "$work/pdfinfo" "Pages:           2"
compare_refuses() {  # compare_refuses NAME PHRASE ARGUMENTS...
  local name=$1 phrase=$2
  shift 2
  check "compare $name" 2 "$calvaria" compare "$@" --out "$work/compare/refused" || return
  [[ $(wc -l <"$work/err") -eq 1 ]] || { echo "FAIL compare $name: more than one line"; failed=$((failed + 1)); }
  [[ ! -e "$work/compare/refused" ]] || { echo "FAIL compare $name left a folder"; failed=$((failed + 1)); rm -rf "$work/compare/refused"; }
  contains "compare $name" "$work/err" "$phrase"
}
: >"$work/compare/empty.xyz"
compare_refuses "empty cloud" "empty.xyz: contains no points" "$work/compare/empty.xyz" "$assets/meshes/skull_low_resolution.obj"
printf '0,0,0,0,0,0\n10,0,0,10,0,0\n' >"$work/compare/two.csv"
compare_refuses "two landmarks" "at least 3 pairs" "$work/compare/moved.obj" "$assets/meshes/skull_low_resolution.obj" --landmarks "$work/compare/two.csv"
printf '0,0,0,400,0,0\n50,0,0,450,0,0\n0,50,0,400,50,0\n0,0,50,400,0,50\n' >"$work/compare/far.csv"
compare_refuses "no overlap" "do not overlap" "$work/compare/moved.obj" "$assets/meshes/skull_low_resolution.obj" --landmarks "$work/compare/far.csv"
compare_refuses "no ICP convergence" "did not converge in 1 iteration:" "$work/compare/moved.obj" "$assets/meshes/skull_low_resolution.obj" --icp-iterations 1

# postop: a post-operative skull made from the template plan's run (each moved segment off its plan
# by a known 1.5-3 mm and 3-4.5°, the whole in another scanner's pose) gives each error back within
# 0.2 mm and 0.3°; a plan that moves nothing is refused by name.
/usr/bin/python3 "$scripts/make_postop.py" "$work/demo1/templates" "$work/compare/postop.stl" >"$work/compare/postop_truth.json"
check "postop" 0 "$calvaria" postop "$assets/plans/templates.plan.json" "$work/compare/postop.stl" --out "$work/compare/postop" &&
  /usr/bin/python3 - "$work/compare/postop/report.json" "$work/compare/postop_truth.json" <<'PYTHON' || { echo "FAIL postop report"; failed=$((failed + 1)); }
import json, math, sys
report, truth = (json.load(open(f)) for f in sys.argv[1:3])
assert len(report["segments"]) == 2, report["segments"]
for s in report["segments"]:
    t = truth[s["id"]]
    shift = s["planned_to_achieved"]["centroid_shift_mm"]
    assert math.dist(shift, t["shift_mm"]) < 0.2, (s["id"], shift, t)
    assert abs(s["planned_to_achieved"]["rotation_degrees"] - t["degrees"]) < 0.3, (s["id"], s["planned_to_achieved"], t)
    assert s["fit_rms_mm"] < 0.05, s
PYTHON
[[ -s "$work/compare/postop/postop.pdf" && -s "$work/compare/postop/segments/bone-segment-4/views/deviation_left.png" ]] ||
  { echo "FAIL postop wrote no pdf or views"; failed=$((failed + 1)); }
check "postop of an implant plan without its run" 2 "$calvaria" postop "$assets/plans/demo.plan.json" "$work/compare/postop.stl" --out "$work/compare/postop_refused" &&
  contains "postop of an implant plan without its run" "$work/err" "demo.plan.json has an implant or a plate: give the folder"
[[ ! -e "$work/compare/postop_refused" ]] || { echo "FAIL a refused postop left a folder"; failed=$((failed + 1)); }

# postop of the cranioplasty: the demo's implant, then its plate, set in the defect 2.1 mm and 2.5°
# off the plan. Matched to its own surface exactly as made, the error is found within 0.05 mm and
# 0.05°; to that surface voxelised at 0.4 mm by VTK (as a segmentation by material gives it), within
# 0.5 mm and 0.5° (the faces of a cap on a dome hold it from sliding only at its rim and holes).
for device in implant plate; do
  /usr/bin/python3 "$scripts/make_postop.py" --device "$work/demo1" skull_with_defect.stl "$device.stl" "$work/compare/postop_$device.stl" \
    "$work/compare/${device}_alone.stl" >"$work/compare/${device}_truth.json"
  check "postop $device" 0 "$calvaria" postop "$assets/plans/demo.plan.json" "$work/compare/postop_$device.stl" --products "$work/demo1" \
    "--$device" "$work/compare/${device}_alone.stl" --out "$work/compare/postop_$device" &&
    contains "postop $device base" "$work/out" "designed skull   matched" &&
    check "postop $device error" 0 /usr/bin/python3 "$scripts/check_postop_device.py" "$work/compare/postop_$device/report.json" \
      "$work/compare/${device}_truth.json" "$device" "$work/demo1/$device.stl" 0.05 0.05
  check "postop $device voxelised" 0 /usr/bin/python3 "$scripts/voxelise.py" "$work/compare/${device}_alone.stl" "$work/compare/${device}_mask.mhd" 0.4 &&
    check "postop $device from a mask" 0 "$calvaria" postop "$assets/plans/demo.plan.json" "$work/compare/postop_$device.stl" --products "$work/demo1" \
      "--$device" "$work/compare/${device}_mask.mhd" --out "$work/compare/postop_${device}_mask" --no-pictures &&
    check "postop $device error from a mask" 0 /usr/bin/python3 "$scripts/check_postop_device.py" "$work/compare/postop_${device}_mask/report.json" \
      "$work/compare/${device}_truth.json" "$device" "$work/demo1/$device.stl" 0.5 0.5
done
# A 0.5 mm plate voxelised at 0.8 mm falls apart into crumbs: refused, not matched to them (too little
# of the plate on them, or no convergence, as the build rounds).
check "postop plate of too coarse a scan voxelised" 0 /usr/bin/python3 "$scripts/voxelise.py" "$work/compare/plate_alone.stl" "$work/compare/plate_coarse.mhd" 0.8 &&
  check "postop plate of too coarse a scan" 2 "$calvaria" postop "$assets/plans/demo.plan.json" "$work/compare/postop_plate.stl" --products "$work/demo1" \
    --plate "$work/compare/plate_coarse.mhd" --out "$work/compare/postop_refused" --no-pictures &&
  contains "postop plate of too coarse a scan" "$work/err" "matching plate.stl (plate) to its own surface: "
[[ -s "$work/compare/postop_plate/devices/plate/views/deviation_superior.png" && -s "$work/compare/postop_plate/postop.pdf" ]] ||
  { echo "FAIL postop wrote no device views"; failed=$((failed + 1)); }
/usr/bin/python3 - "$work/compare/postop_implant/report.json" <<'PYTHON' || { echo "FAIL postop plate without its surface"; failed=$((failed + 1)); }
import json, sys
plate = next(d for d in json.load(open(sys.argv[1]))["devices"] if d["id"] == "plate")
assert plate["planned_to_achieved"] is None and plate["measured_against"] == "the post-operative skull", plate
PYTHON
check "postop --plate of a plan with none" 2 "$calvaria" postop "$assets/plans/templates.plan.json" "$work/compare/postop.stl" --products "$work/demo1/templates" \
  --plate "$work/compare/plate_alone.stl" --out "$work/compare/postop_refused" &&
  contains "postop --plate of a plan with none" "$work/err" "has no plate product for --plate"
check "postop with two landmarks" 2 "$calvaria" postop "$assets/plans/templates.plan.json" "$work/compare/postop.stl" \
  --landmarks "$work/compare/two.csv" --out "$work/compare/postop_refused" &&
  contains "postop with two landmarks" "$work/err" "at least 3 pairs"
check "postop --implant without --products" 2 "$calvaria" postop "$assets/plans/demo.plan.json" "$work/compare/postop_implant.stl" \
  --implant "$work/compare/implant_alone.stl" --out "$work/compare/postop_refused" &&
  contains "postop --implant without --products" "$work/err" "need the run's products (--products DIR)"
[[ ! -e "$work/compare/postop_refused" ]] || { echo "FAIL a refused postop left a folder"; failed=$((failed + 1)); }

# view --deviation-from: the mesh coloured by its deviation from another, with the figures printed.
check "view deviation" 0 env CALVARIA_VULKAN_VALIDATION=1 xvfb-run -a -s "-screen 0 1280x1024x24" "$calvaria" view "$work/compare/moved.obj" --deviation-from "$assets/meshes/skull_low_resolution.obj" \
  --deviation-align --frames 2 --size 320x240 --screenshot "$work/compare/view_deviation.png" &&
  contains "view deviation" "$work/out" "against $assets/meshes/skull_low_resolution.obj (icp): signed 0.000" &&
  [[ -s "$work/compare/view_deviation.png" ]]
check "view deviation of two meshes" 2 "$calvaria" view "$work/compare/moved.obj" "$work/compare/moved.obj" --deviation-from "$assets/meshes/skull_low_resolution.obj" &&
  contains "view deviation of two meshes" "$work/err" "give one mesh, not 2 inputs"

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
