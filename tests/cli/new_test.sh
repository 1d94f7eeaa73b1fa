#!/usr/bin/env bash
# swish new: each starter is written whole, refuses to replace a file without
# --force, checks without a warning, and runs as it is to show a ball going
# into its net: the ball ends inside the net's bounds (x and z from check's
# bounds row), and, but for the goal (whose ball ends on the ground inside
# it), held above the ground. A frame of each renders.
#
#   new_test.sh SWISH
set -uo pipefail
swish=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$tmp" || exit 1

for net in box goal flat hammock; do
  f=$net.toml
  "$swish" new "$f" --net "$net" >"$net.new.log" 2>&1 || { cat "$net.new.log"; fail "swish new $f --net $net"; }
  cp "$f" "$net.first"
  "$swish" new "$f" --net box >"$net.again.log" 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || fail "a second swish new $f without --force: exit $rc, not 2"
  grep -q "$f: exists; give --force to replace it" "$net.again.log" || { cat "$net.again.log"; fail "no reason given"; }
  cmp -s "$f" "$net.first" || fail "the refused swish new changed $f"
  "$swish" check "$f" --probe 0 >"$net.check.log" 2>&1 || { cat "$net.check.log"; fail "swish check $f"; }
  if grep -q "warning" "$net.check.log"; then cat "$net.check.log"; fail "$f warns"; fi
  read -r x0 x1 z0 z1 < <(sed -n 's/^ *bounds x \([^ ]*\) to \([^,]*\), y .*, z \([^ ]*\) to \([^ ]*\) m.*/\1 \2 \3 \4/p' "$net.check.log")
  [ -n "${z1:-}" ] || { cat "$net.check.log"; fail "no bounds row in check's output"; }
  "$swish" simulate "$f" --csv "$net.csv" --trace ball:0 --every 100 -q >"$net.sim.log" 2>&1 ||
    { cat "$net.sim.log"; fail "swish simulate $f"; }
  python3 - "$net" "$net.csv" "$x0" "$x1" "$z0" "$z1" <<'PY' || fail "$net: the ball does not end in the net"
import csv, sys
net, last = sys.argv[1], list(csv.DictReader(open(sys.argv[2], newline="")))[-1]
x0, x1, z0, z1 = map(float, sys.argv[3:7])
x, y, z = (float(last[f"ball0_{a}_m"]) for a in "xyz")
inside = x0 < x < x1 and z0 < z < z1
held = net == "goal" or y > -1.0 + 0.3 + 0.1
print(f"{net}: ball ends at ({x:.3f}, {y:.3f}, {z:.3f}); net x {x0}..{x1}, z {z0}..{z1}")
sys.exit(0 if inside and held else 1)
PY
  "$swish" render "$f" -o "$net.frames" --frames 30 --size 96x54 -q >"$net.render.log" 2>&1 ||
    { cat "$net.render.log"; fail "swish render $f"; }
  [ -s "$net.frames/frame_00030.png" ] || fail "no frame from $f"
done
"$swish" new x.toml --net trampoline >bad.log 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "--net trampoline: exit $rc, not 2"
[ ! -e x.toml ] || fail "--net trampoline wrote x.toml"
echo "swish new: four starters, each runs and catches its ball"
