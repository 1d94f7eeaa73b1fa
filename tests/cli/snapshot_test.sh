#!/usr/bin/env bash
# swish snapshot as a user's CI runs it, on baselines made here (the
# project's own in tests/snapshots are never written): the manifest's
# contents; a failure that says whether the picture or the physics changed
# (a camera moved, a damper, a scene file edited, a texture or mesh
# replaced), with the first frame that
# differs and how far; --physics-tolerance; a size or fps not the baseline's
# reported as that; report folders replaced each run and removed when all
# pass, their captioned images, a folder of someone else's refused; JUnit
# read back by Python's XML parser; --keep-actual, an alternative copied in
# by hand, --update removing stale ones, --update --add-alternative; masks;
# the SSIM metric; a baseline without a manifest; an interrupted update
# changes nothing.
# Usage: snapshot_test.sh SWISH SOURCE_DIR
set -u
unset SWISH_UPDATE_SNAPSHOTS
swish=$1
src=$2
basket=$src/scenes/basket.toml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
cd "$tmp" || exit 1

bad() { echo "FAIL: $*"; fail=1; }
# snap NAME WANTED_EXIT ARGS...: runs swish snapshot, output in NAME.out.
snap() {
  local name=$1 want=$2
  shift 2
  "$swish" snapshot "$@" >"$name.out" 2>"$name.err"
  local got=$?
  if [ "$got" != "$want" ]; then bad "$name: exit $got, expected $want"; cat "$name.out" "$name.err"; fi
}
has() {  # has NAME TEXT: NAME.out holds TEXT
  grep -qF -- "$2" "$1.out" || { bad "$1: no \"$2\" in:"; cat "$1.out"; }
}

# The baseline and its manifest.
snap make 0 "$basket" --baseline b --frames 4,45 --update --junit make.xml
python3 - "$basket" <<'EOF' || bad "the manifest"
import json, os, sys
m = json.load(open("b/manifest.json"))
assert m["format"] == 1 and m["size"] == [320, 180] and m["fps"] == 30 and m["samples"] == 4, m
assert os.path.samefile(os.path.join("b", m["scene"]["file"]), sys.argv[1]) and len(m["scene"]["hash"]) == 16 and m["scene"]["set"] == [], m["scene"]
assert m["gl"]["renderer"].startswith("llvmpipe") and "Mesa" in m["gl"]["version"], m["gl"]
assert [f["frame"] for f in m["frames"]] == [4, 45]
for f in m["frames"]:
    assert f["state_hash"].startswith("0x") and len(f["state_hash"]) == 18
    assert abs(f["t_s"] - f["frame"] / 30) < 2e-3, f
    size = os.path.getsize("b/" + f["state"])
    knots, balls = int.from_bytes(open("b/" + f["state"], "rb").read()[8:12], "little"), 0
    balls = int.from_bytes(open("b/" + f["state"], "rb").read()[12:16], "little")
    assert size == 24 + 8 * (3 * knots + 7 * balls), (size, knots, balls)
    assert [i["file"] for i in f["images"]] == ["frame_%05d.png" % f["frame"]]
assert m["frames"][0]["state_hash"] != m["frames"][1]["state_hash"]
EOF
version=$("$swish" --version | awk '{print $2}')
grep -q "\"swish_version\": \"$version\"" b/manifest.json || bad "the manifest's swish_version is not $version"

# The rerun passes and leaves no report; a failed run's report goes when a later run passes.
snap same 0 "$basket" --baseline b --junit same.xml
[ ! -e b.report ] || bad "a passing run left b.report"

# The picture: a camera moved 2 cm up. Nothing in the simulation differs.
snap camera 4 "$basket" --baseline b --set 'camera.eye_m=[8,6.02,8]' --junit camera.xml
has camera "frame 4: FAIL simulation identical; pixels differ: the picture changed"
has camera "note: --set differs from the baseline's: camera.eye_m=[8,6.02,8] against (none)"
{ [ -f b.report/frame_00004.png ] && [ -f b.report/frame_00045.png ]; } || bad "no report images"
grep -q "2 of 2 frames differ" b.report/summary.txt || bad "summary.txt"
python3 - <<'EOF' || bad "the report image's size"
import struct
w, h = struct.unpack(">II", open("b.report/frame_00004.png", "rb").read()[16:24])
assert w == 3 * 640 + 2 * 8 and 360 < h < 420, (w, h)
EOF

# The assets: every file the scene draws with is hashed in the manifest
# (swish's own by name); a texture or mesh changed with the scene and the
# simulation as they were is said to be that, not the renderer.
python3 - <<'EOF' || bad "the manifest's assets"
import json
m = json.load(open("b/manifest.json"))
assert [a["role"] for a in m["assets"]] == ["ball_mesh", "ball_texture", "frame_mesh", "ground_texture"], m["assets"]
assert [a["file"] for a in m["assets"]] == ["swish:assets/ball.obj", "swish:assets/ball.png", "swish:assets/cylinder.obj", "swish:assets/ground.png"], m["assets"]
assert all(len(a["hash"]) == 16 for a in m["assets"])
EOF
mkdir -p own/tex
cp "$src/assets/ground.png" own/tex/ground.png
cp "$src/assets/cylinder.obj" own/bar.obj
{ cat "$basket"; printf '[render]\nground_texture = "tex/ground.png"\nframe_mesh = "bar.obj"\n'; } >own/scene.toml
snap own_make 0 own/scene.toml --baseline ob --frames 4 --update
grep -q '"file": "../own/tex/ground.png"' ob/manifest.json || { bad "the scene's own texture is not in the manifest"; cat ob/manifest.json; }
cp "$src/assets/ball.png" own/tex/ground.png  # another texture under the same name
snap own_texture 4 own/scene.toml --baseline ob
has own_texture "note: the ground_texture asset differs from the baseline's: ../own/tex/ground.png hashes to"
has own_texture "frame 4: FAIL simulation identical; pixels differ: an asset changed: ground_texture (../own/tex/ground.png)"
cp "$src/assets/ground.png" own/tex/ground.png
snap own_back 0 own/scene.toml --baseline ob
# A mesh: the frame's bars drawn from the ball's mesh.
cp "$src/assets/ball.obj" own/bar.obj
snap own_mesh 4 own/scene.toml --baseline ob
has own_mesh "an asset changed: frame_mesh (../own/bar.obj)"

# The physics: the structural damper 1% stronger. The net settling under
# gravity differs at frame 4 already, by micrometres (not visibly); frame
# 45 says how far, and that the renderer did not change.
snap damper 4 "$basket" --baseline b --set net.structural.damper_n_s_m=50.5 --junit damper.xml
has damper "frame 4: ok against frame_00004.png"
has damper "; simulation differs from frame 4: largest knot displacement"
has damper "µm"
has damper "frame 45: FAIL simulation differs from frame 4 on; here: largest knot displacement"
has damper "the baseline's state drawn now matches frame_00045.png: the renderer did not change"
[ ! -e b.report/frame_00004.png ] || bad "the camera run's report image of frame 4 stayed"
shift_mm=$(grep -oE "ball 0 moved [0-9.]+ mm" damper.out | grep -oE "[0-9.]+ mm" | cut -d' ' -f1)
echo "ok: the damper moved ball 0 by ${shift_mm:-?} mm"
# Within a metre it passes (the baseline's state drawn now matches); within a nanometre not.
snap within 0 "$basket" --baseline b --set net.structural.damper_n_s_m=50.5 --physics-tolerance 1
has within "frame 45: ok: simulation within 1.00 m of the baseline's"
snap beyond 4 "$basket" --baseline b --set net.structural.damper_n_s_m=50.5 --physics-tolerance 1e-9
has beyond "frame 45: FAIL simulation differs from frame 4 on; here beyond 0.001 µm: largest knot"
snap pass_again 0 "$basket" --baseline b
[ ! -e b.report ] || bad "the report folder stayed after a passing run"

# JUnit: well-formed, one testcase per frame, the failures' messages.
python3 - <<'EOF' || bad "JUnit"
import xml.etree.ElementTree as ET
for name, failures in (("same", 0), ("camera", 2), ("damper", 1)):
    suite = ET.parse(name + ".xml").getroot().find("testsuite")
    cases = suite.findall("testcase")
    assert [c.get("name") for c in cases] == ["frame 4", "frame 45"], name
    assert int(suite.get("failures")) == failures == sum(c.find("failure") is not None for c in cases), name
    for c in cases:
        f = c.find("failure")
        assert f is None or f.get("message").startswith("simulation"), f.get("message")
EOF

# The scene file edited: said as that, and the physics diagnosed.
sed 's/^damper_n_s_m = 50.0 /damper_n_s_m = 49.0 /' "$basket" >edited.toml
cmp -s "$basket" edited.toml && bad "edited.toml is the basket"
snap edited 4 edited.toml --baseline b
has edited "note: the scene file differs from the baseline's: edited.toml hashes to"
has edited "frame 45: FAIL simulation differs from frame 4 on; here: largest knot displacement"

# A size or fps not the baseline's is reported as that; nothing is drawn.
snap size 4 "$basket" --baseline b --size 640x360 --junit size.xml
has size "frame 4: FAIL this run asks for size 640x360 (the baseline's is 320x180)"
snap fps 4 "$basket" --baseline b --fps 25
has fps "25 fps (the baseline's is 30)"
[ -z "$(ls b.report/*.png 2>/dev/null)" ] || bad "a mismatch drew report images"
grep -c "<failure" size.xml | grep -qx 2 || bad "size.xml has not two failures"

# Frames the baseline lacks, and frames past the scene.
snap missing 4 "$basket" --baseline b --frames 4,7
has missing "frame 7: FAIL no baseline b/frame_00007.png (run with --update to make it)"
snap past 2 "$basket" --baseline b --frames 500 --update
grep -q "frame 500 is past the run" past.err || bad "frames past the run: $(cat past.err)"
# The baseline's own frames past a shortened scene: said of the manifest.
snap shorter 2 "$basket" --baseline b --set simulation.duration_s=1
grep -q "b/manifest.json: frame 45 is past the run, which has frames 0:30" shorter.err || bad "shorter: $(cat shorter.err)"

# --keep-actual keeps the report with every actual frame; one copied in by
# hand as an alternative is accepted.
snap keep 0 "$basket" --baseline b --keep-actual
{ [ -f b.report/actual/frame_00004.png ] && [ -f b.report/actual/frame_00045.png ]; } || bad "--keep-actual"
snap moved_keep 4 "$basket" --baseline b --set 'camera.eye_m=[8,6.02,8]' --keep-actual
cp b.report/actual/frame_00004.png b/frame_00004_1.png
snap alt 4 "$basket" --baseline b --set 'camera.eye_m=[8,6.02,8]'
has alt "frame 4: ok against frame_00004_1.png"
has alt "frame 45: FAIL"
# --update replaces the baseline: the alternative goes.
snap replace 0 "$basket" --baseline b --update
has replace "removed frame_00004_1.png"
[ ! -e b/frame_00004_1.png ] || bad "--update left a stale alternative"
# --update --add-alternative adds one for each frame that matches none.
snap add 0 "$basket" --baseline b --update --add-alternative --set 'camera.eye_m=[8,6.02,8]'
has add "frame 4: alternative frame_00004_1.png added"
has add "frame 45: alternative frame_00045_1.png added"
snap add_again 0 "$basket" --baseline b --update --add-alternative --frames 4 --set 'camera.eye_m=[8,6.02,8]'
has add_again "frame 4: matches frame_00004_1.png, nothing added"
SWISH_UPDATE_SNAPSHOTS=alternative snap env_alt 0 "$basket" --baseline b --frames 4 --set 'camera.eye_m=[8,6.04,8]'
has env_alt "frame 4: alternative frame_00004_2.png added"
SWISH_UPDATE_SNAPSHOTS=yes snap env_bad 2 "$basket" --baseline b
grep -q "SWISH_UPDATE_SNAPSHOTS=yes: expected 1" env_bad.err || bad "SWISH_UPDATE_SNAPSHOTS=yes: $(cat env_bad.err)"
snap both_a 0 "$basket" --baseline b --set 'camera.eye_m=[8,6.02,8]'
snap both_b 0 "$basket" --baseline b
python3 -c "
import json; m = json.load(open('b/manifest.json'))
assert [len(f['images']) for f in m['frames']] == [3, 2], m['frames']" || bad "the alternatives are not in the manifest"
snap alt_size 2 "$basket" --baseline b --update --add-alternative --size 160x90

# Masks, recorded by --update and kept by the next: the moved camera's
# change passes under one over the whole frame but the bottom row, not
# under one over the top third.
snap mask_make 0 "$basket" --baseline m --frames 4 --update --mask 0,0,320,179
grep -q '"height": 179' m/manifest.json || bad "the mask is not in the manifest"
snap mask_all 0 "$basket" --baseline m --set 'camera.eye_m=[8,6.02,8]'
has mask_all "1 mask"
snap mask_top 0 "$basket" --baseline m --frames 4 --update --mask 0,0,320,60
snap mask_top_moved 4 "$basket" --baseline m --set 'camera.eye_m=[8,6.02,8]'
snap mask_kept 0 "$basket" --baseline m --update
grep -q '"height": 60' m/manifest.json || bad "--update without --mask dropped the mask"
snap mask_out 2 "$basket" --baseline m --update --mask 0,0,330,10
snap mask_check 2 "$basket" --baseline m --mask 0,0,10,10

# SSIM: the moved camera fails with the worst tile's figure, the same frame passes.
snap ssim_same 0 "$basket" --baseline b --metric ssim
snap ssim_moved 4 "$basket" --baseline m --metric ssim --set 'camera.eye_m=[8,6.05,8]'
has ssim_moved "worst tile's SSIM"

# A baseline made before manifests: pixels compared, the simulation not.
mkdir legacy && cp b/frame_00004.png legacy/
snap legacy 0 "$basket" --baseline legacy --frames 4
has legacy "ok against frame_00004.png"

# A broken manifest is bad input with its line and column.
cp -r b broken && sed -i '0,/"fps": 30/s//"fps": 30,,/' broken/manifest.json
snap broken 2 "$basket" --baseline broken
grep -qE "broken/manifest.json:[0-9]+:[0-9]+: syntax error" broken.err || bad "broken manifest: $(cat broken.err)"

# A report folder holding someone else's file is refused and kept.
mkdir mine && echo keep >mine/notes.txt
snap theirs 2 "$basket" --baseline b --report mine
[ "$(cat mine/notes.txt)" = keep ] || bad "--report emptied someone's folder"

# JUnit inside the report folder would be removed with it: refused.
snap junit_in_report 2 "$basket" --baseline b --junit b.report/j.xml
grep -q "inside the report folder b.report" junit_in_report.err || bad "junit in the report: $(cat junit_in_report.err)"

# An interrupted update leaves the baseline as it was, and no staging folder.
before=$(cat b/manifest.json b/*.png | md5sum)
"$swish" snapshot "$basket" --baseline b --update --frames 0:180 --size 1280x720 >int.out 2>&1 &
pid=$!
sleep 2
kill -INT $pid
wait $pid
rc=$?
[ "$rc" = 130 ] || bad "an interrupted update exited $rc, expected 130: $(cat int.out)"
[ "$(cat b/manifest.json b/*.png | md5sum)" = "$before" ] || bad "an interrupted update changed the baseline"
[ ! -e b/.update ] || bad "an interrupted update left b/.update"

[ "$fail" = 0 ] && echo "snapshot: all ok"
exit "$fail"
