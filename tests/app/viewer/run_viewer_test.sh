#!/bin/sh
# Viewer tests under a virtual X server (x_server.sh: one per case, on a free display; CI has no
# display).
# usage: run_viewer_test.sh CASE VFCVIEW COMPARE_TOOL SOURCE_DIR WORK_DIR UI_CHECK_TOOL
set -eu
case_name=$1 vfcview=$2 compare=$3 src=$4 work=$5 check=$6
mkdir -p "$work/$case_name"
cd "$work/$case_name"
rm -f ./*.png ./*.csv ./*.vfcs ./*.txt
. "$src/x_server.sh"
# The plots need a window taller than the default screen.
if [ "$case_name" = plots ]; then start_x_server 1280x1200x24; else start_x_server; fi
fail() { echo "FAIL: $*" >&2; exit 1; }
size=640x360
# The poses of poses.vfcs.in, prefixed PREFIX: culler CULLER, occlusion OCC then OCC2 (live).
# usage: poses PREFIX CULLER OCC OCC2 [viewer options...]
poses() {
    p=$1 c=$2 occ=$3 occ2=$4
    shift 4
    sed "s/@CULLER@/$c/; s/@OCCLUSION@/$occ/; s/@OCCLUSION2@/$occ2/; s/@PREFIX@/$p/g" "$src/poses.vfcs.in" > "$p.vfcs"
    xrun "$vfcview" factory --resolution $size --script "$p.vfcs" --no-vsync "$@"
}

# Fails unless the script $1 is refused: exit 2 and one line on stderr that says $2.
refused_script() {
    set +e
    xrun "$vfcview" --resolution $size --script "$1" 2> err.txt
    rc=$?
    set -e
    [ $rc -eq 2 ] || fail "$1: exit code $rc, expected 2"
    [ "$(wc -l < err.txt)" -eq 1 ] || fail "$1: not one line: $(cat err.txt)"
    grep -qF "$2" err.txt || fail "$1: the error does not say '$2': $(cat err.txt)"
}

# Fails unless poses 0-3 with prefix $1 are those with prefix $2, pixel for pixel; $3 names the change.
same_poses() {
    for i in 0 1 2 3; do
        "$compare" "$1_$i.png" "$2_$i.png" --tolerance 0 --threshold 0 || fail "$3 changed pose $i"
    done
}
# The (1-based) number of the column named $2 in the CSV file $1.
col() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }

case $case_name in
frames)
    # Starts on the default scene, renders, exits after --frames with the last frame written.
    xrun "$vfcview" --resolution $size --frames 3 --screenshot frames.png --no-vsync
    [ -s frames.png ] || fail "frames.png not written"
    ;;
script)
    xrun "$vfcview" factory --resolution $size --script "$src/scripted.vfcs" --timings timings.csv --no-vsync
    for f in scripted.png scripted_nohud.png recorded_path.csv timings.csv; do
        [ -s "$f" ] || fail "$f not written"
    done
    head -1 recorded_path.csv | grep -q '^t,px,py,pz,qx,qy,qz,qw' || fail "recorded_path.csv has no CSV path header"
    [ "$(wc -l < recorded_path.csv)" -ge 4 ] || fail "recorded_path.csv has too few keyframes"
    grep -q '"vfc-aabb:pc,mask"' timings.csv || fail "timings.csv does not show the option changes"
    grep -q '^[0-9]*,none,' timings.csv || fail "key 1 did not switch to the culler 'none'"
    # The HUD screenshot differs from the one without it (panels are in it).
    ! "$compare" scripted.png scripted_nohud.png >/dev/null 2>&1 || fail "panels missing from scripted.png"
    # A glTF scene has both hierarchies: the script switches to the rebuilt one and back, and the
    # frames' nodes visited follow the tree culled (the two differ in size): authored, rebuilt, authored.
    xrun "$vfcview" "$src/../../../scenes/small/small.gltf" --resolution $size --script "$src/hierarchies.vfcs" \
        --timings hierarchies.csv --no-vsync
    runs=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "nodes_visited") c = i; next } { print $c }' \
        hierarchies.csv | uniq | wc -l)
    [ "$runs" -eq 3 ] || fail "nodes visited per frame do not follow the hierarchy switches: $(cat hierarchies.csv)"
    ;;
baseline)
    # Scene and panels against a committed baseline. The stats text and plots change from run to
    # run (timings), hence the threshold; a missing panel or scene changes far more pixels.
    xrun "$vfcview" --resolution $size --frames 4 --screenshot viewer_default.png --no-vsync
    "$compare" viewer_default.png "$src/baselines/viewer_default.png" --tolerance 24 --threshold 0.04
    ;;
bad_script_line)
    # Each a one-line error naming the line and the reason, exit 2.
    for bad in "bad_line.vfcs:3: unknown option 'bogus'" "bad_occlusion.vfcs:3: unknown occluder 'nope'" \
               "bad_hierarchy.vfcs:3: builtin:factory: no rebuilt hierarchy"; do
        refused_script "$src/${bad%%:*}" "$bad"
    done
    # A script's output may not replace the script, nor the timings; a recording saved as .path
    # goes into a folder made for it, as OSG text.
    # (A script may have any name, so this one is named as a screenshot must be.)
    printf 'frames 1\nscreenshot over_script.png\n' > over_script.png
    cp over_script.png over_script.keep
    refused_script over_script.png "over_script.png:2: screenshot over_script.png is also the --script it reads"
    cmp -s over_script.png over_script.keep || fail "the script was overwritten"
    # A screenshot is PNG: a name that says otherwise is a bad line, before anything runs.
    printf 'frames 1\nscreenshot shot.jpg\n' > jpg_shot.vfcs
    refused_script jpg_shot.vfcs "jpg_shot.vfcs:2: screenshot shot.jpg: it is written as PNG; the name must end in .png"
    printf 'record start\nframes 3\nrecord stop rec/new/walk.path\n' > record_osg.vfcs
    xrun "$vfcview" --resolution $size --script record_osg.vfcs || fail "record stop into a new folder as .path failed"
    grep -q "," rec/new/walk.path && fail "rec/new/walk.path is not OSG text"
    # A script with no commands (only a comment) ends the viewer at once.
    printf '# nothing to do\n' > comment_only.vfcs
    set +e
    xrun timeout 60 "$vfcview" --resolution $size --script comment_only.vfcs
    rc=$?
    set -e
    [ $rc -eq 0 ] || fail "comment_only.vfcs: exit code $rc, expected 0 (124: the viewer did not end with the script)"
    ;;
no_display)
    set +e
    env -u DISPLAY "$vfcview" factory --frames 5 --screenshot x.png 2> err.txt
    rc=$?
    set -e
    [ $rc -eq 2 ] || fail "exit code $rc, expected 2"
    [ "$(cat err.txt)" = "vfcview: no display (DISPLAY is not set); use --headless" ] || fail "stderr: $(cat err.txt)"
    [ ! -e x.png ] || fail "x.png written without a display"
    # A GLSL override below 3.30 (Mesa crashes making the window's context with it): one line.
    set +e
    MESA_GLSL_VERSION_OVERRIDE=120 xrun "$vfcview" factory --frames 5 --screenshot y.png 2> err.txt
    rc=$?
    set -e
    [ $rc -eq 2 ] || fail "GLSL override: exit code $rc, expected 2"
    grep -qx "vfcview: cannot open a window: MESA_GLSL_VERSION_OVERRIDE=120 caps GLSL below 330, .*: unset it" err.txt ||
        fail "GLSL override: stderr: $(cat err.txt)"
    [ "$(wc -l < err.txt)" -eq 1 ] || fail "GLSL override: not one line on stderr: $(cat err.txt)"
    [ ! -e y.png ] || fail "y.png written under a GLSL override the shaders cannot run on"
    ;;
culling_identical)
    # The same poses with no culling and with the most aggressive culler: identical pixels.
    for c in none vfc-aabb:all clip-aabb; do
        poses "$(echo "$c" | tr ':,' '__')" "$c" none none
    done
    for p in vfc-aabb_all clip-aabb; do same_poses "$p" none "culler $p"; done
    ;;
occlusion_identical)
    # The occlusion stage never changes a pixel either: the same poses without it, and with hiz
    # switched on live (then hiz:gpu half way), identical; and it did remove leaves meanwhile.
    poses none simd-aabb none none
    poses hiz simd-aabb hiz hiz:gpu --timings hiz.csv
    same_poses hiz none "occlusion"
    removed=$(awk -F, -v c="$(col hiz.csv occ_leaves_removed)" 'NR > 1 && $c > 0' hiz.csv | wc -l)
    [ "$removed" -gt 0 ] || fail "hiz removed no leaf in any frame"
    grep -q '^[0-9]*,simd-aabb,hiz:gpu,' hiz.csv || fail "the live switch to hiz:gpu is not in hiz.csv"
    ;;
submit_identical)
    # The batched submission draws the pixels of one call per item in the window too, behind a
    # culler and behind hiz (docs/drawing.md); its timings say it was indirect, in few calls.
    poses perleaf simd-aabb none hiz --submit per-leaf
    poses indirect simd-aabb none hiz --submit indirect --timings indirect.csv
    same_poses indirect perleaf "indirect"
    many=$(awk -F, -v c="$(col indirect.csv draw_calls)" 'NR > 1 && $c > 32' indirect.csv | wc -l)
    [ "$many" -eq 0 ] || fail "$many indirect frames took more than 32 draw calls"
    # Switched live (the script's `submit`, as the Culling panel does) half way: still identical,
    # and the draw calls drop from one per item to a few.
    sed "s/@CULLER@/simd-aabb/; s/@OCCLUSION@/none/; s/@OCCLUSION2@/hiz/; s/@PREFIX@/switched/g" \
        "$src/poses.vfcs.in" | sed 's/^occlusion hiz$/occlusion hiz\nsubmit indirect/' > switched.vfcs
    grep -q '^submit indirect$' switched.vfcs || fail "switched.vfcs lacks the switch"
    xrun "$vfcview" factory --resolution $size --script switched.vfcs --no-vsync --submit per-leaf --timings switched.csv
    same_poses switched perleaf "the live switch"
    calls=$(col switched.csv draw_calls)
    first=$(awk -F, -v c="$calls" 'NR == 2 {print $c}' switched.csv)
    last=$(awk -F, -v c="$calls" 'END {print $c}' switched.csv)
    [ "$first" -gt 32 ] && [ "$last" -le 32 ] || fail "draw calls $first at the start, $last at the end: no live switch"
    ;;
cutaway)
    # Frozen culling camera, observer high above the factory: the roof hides everything until the
    # cut-away removes what is above the culling camera's eye. Unfrozen, the setting changes nothing.
    xrun "$vfcview" factory --resolution $size --script "$src/cutaway.vfcs" --no-vsync
    ! "$compare" cut_on.png cut_off.png --tolerance 8 --threshold 0.25 >/dev/null 2>&1 ||
        fail "the cut-away changed less than a quarter of the observer's view"
    "$compare" unfrozen_on.png unfrozen_off.png --tolerance 0 --threshold 0 || fail "the cut-away acted while not frozen"
    ;;
plots)
    # The Stats and Compare plots show their curves (a window tall enough for all panels).
    xrun "$vfcview" factory --resolution 800x1100 --script "$src/plots.vfcs" --no-vsync
    "$check" plots plots.png plots.txt
    for p in frame_ms cull_us frame_stages compare_cull_us; do
        grep -q "^plot\.$p " plots.txt || fail "plot $p missing from the layout"
    done
    ;;
viewport)
    # Nothing drawn under the side bar; the scene viewport is the rest, all of the window with
    # the panels hidden, and follows a resize. Clear colour: src/gl/renderer.cpp.
    xrun "$vfcview" factory --resolution $size --script "$src/viewport.vfcs" --no-vsync
    rect() { awk -v n="$1" '$1 == n { print $2, $3, $4, $5 }' "$2"; }
    expect() { [ "$(rect "$1" "$2")" = "$3" ] || fail "$2: $1 is '$(rect "$1" "$2")', expected '$3'"; }
    expect sidebar shown.txt "0 0 320 360"
    expect scene shown.txt "320 0 320 360"
    expect scene hidden.txt "0 0 640 360"
    [ -z "$(rect sidebar hidden.txt)" ] || fail "a side bar in hidden.txt"
    expect window resized.txt "0 0 800 450"
    expect sidebar resized.txt "0 0 320 450"
    expect scene resized.txt "320 0 480 450"
    "$check" viewport shown.png shown.txt 9eadbf
    "$check" viewport resized.png resized.txt 9eadbf
    ;;
scene_aspect)
    for panels in on off; do
        sed "s/@PANELS@/$panels/; s/@PREFIX@/panels_$panels/g" "$src/aspect.vfcs.in" > "panels_$panels.vfcs"
    done
    xrun "$vfcview" factory --resolution $size --script panels_on.vfcs --no-vsync
    xrun "$vfcview" factory --resolution 320x360 --script panels_off.vfcs --no-vsync
    "$check" scene-equals panels_on.png panels_on.txt panels_off.png
    ;;
open_bad)
    # A missing file and a malformed glTF: one stderr line each naming the file, exit 0, the
    # factory still on screen (frames without panels identical to before) and the notice shown.
    printf '{"asset":{"version":"2.0"},"nodes":[{"mesh":7}],"scenes":[{"nodes":[0]}]}' > malformed.gltf
    xrun "$vfcview" factory --resolution $size --script "$src/open_bad.vfcs" --no-vsync 2> err.txt ||
        fail "exit code $?, expected 0: $(cat err.txt)"
    [ "$(grep -c 'no-such-model.glb' err.txt)" -eq 1 ] || fail "missing file not reported once: $(cat err.txt)"
    [ "$(grep -c 'malformed.gltf' err.txt)" -eq 1 ] || fail "malformed file not reported once: $(cat err.txt)"
    grep -q 'the current scene is kept' err.txt || fail "stderr does not say the scene is kept: $(cat err.txt)"
    for f in missing_nohud.png malformed_nohud.png; do
        "$compare" "$f" before_nohud.png --tolerance 0 --threshold 0 || fail "$f: the scene changed after a failed open"
    done
    ! "$compare" missing.png before.png --tolerance 0 --threshold 0 >/dev/null 2>&1 || fail "no notice after a failed open"
    ;;
open_valid)
    # An exported built-in scene replaces the factory: the frame changes, stderr says so and the
    # timings switch to the new scene's triangle count.
    "$vfcview" export-gltf cell -o cell.glb
    xrun "$vfcview" factory --resolution $size --script "$src/open_valid.vfcs" --no-vsync --timings timings.csv 2> err.txt
    grep -q 'opened cell.glb (163692 triangles)' err.txt || fail "no 'opened' line: $(cat err.txt)"
    ! "$compare" opened_nohud.png before_nohud.png --tolerance 8 --threshold 0.05 >/dev/null 2>&1 ||
        fail "the frame did not change after opening cell.glb"
    tail -1 timings.csv | grep -q ',163692,' || fail "the last frame's timings are not cell's: $(tail -1 timings.csv)"
    head -2 timings.csv | tail -1 | grep -vq ',163692,' || fail "the first frame already had cell's counts"
    ;;
open_loading)
    # The frame an open starts in shows the notice over the old scene; a later one the new scene.
    # A second open while loading is refused by name (a script's failed command: exit 2).
    "$vfcview" export-gltf cell -o cell.glb
    xrun "$vfcview" factory --resolution $size --script "$src/open_loading.vfcs" --no-vsync
    # The notice covers about a tenth of the frame; the new scene would change nearly all of it.
    ! "$compare" loading.png before.png --tolerance 8 --threshold 0 >/dev/null 2>&1 || fail "no loading notice"
    "$compare" loading.png before.png --tolerance 8 --threshold 0.2 || fail "the old scene left before the load ended"
    ! "$compare" after.png before.png --tolerance 8 --threshold 0.05 >/dev/null 2>&1 || fail "the new scene never came"
    set +e
    xrun "$vfcview" factory --resolution $size --script "$src/open_twice.vfcs" --no-vsync 2> err.txt
    rc=$?
    set -e
    [ $rc -eq 2 ] || fail "second open: exit code $rc, expected 2"
    grep -q 'open_twice.vfcs:4: .*still loading' err.txt || fail "second open not refused by line: $(cat err.txt)"
    ;;
*) fail "unknown case $case_name" ;;
esac
echo "PASS: $case_name"
