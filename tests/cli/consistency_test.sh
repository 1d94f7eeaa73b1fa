#!/usr/bin/env bash
# The command line's rules, across subcommands: every --help ends with the
# exit statuses; every subcommand that reads a scene takes --threads and
# --memory-budget; --samples means MSAA samples wherever it is; an option
# given twice takes the last value (repeatable ones take all); render takes
# the frame lists snapshot takes; a folder an earlier run filled is refused
# without --force (render, accuracy).
#
#   consistency_test.sh SWISH SOURCE_DIR
set -uo pipefail
swish=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
scene=$src/scenes/hammock.toml

for sub in check simulate render snapshot accuracy compare keys new; do
  help=$("$swish" "$sub" --help) || fail "swish $sub --help"
  tail -n 1 <<<"$help" | grep -q "^Exit status: 0 ok, 1 stopped by the stability monitor, 2 bad input" ||
    fail "swish $sub --help does not end with the exit statuses"
  if [ "$sub" != keys ] && [ "$sub" != new ]; then
    grep -q -- "--threads" <<<"$help" || fail "swish $sub takes no --threads"
    grep -q -- "--memory-budget" <<<"$help" || fail "swish $sub takes no --memory-budget"
  fi
  if grep -q -- "--samples" <<<"$help"; then
    grep -A1 -- "--samples" <<<"$help" | grep -q "MSAA" || fail "swish $sub: --samples is not MSAA samples"
  fi
done
"$swish" accuracy --help | grep -q -- "--error-times" || fail "accuracy has no --error-times"

# Given twice: the last --size wins, both --set apply.
"$swish" render "$scene" -o "$tmp/twice" --frames 3 --size 64x36 --size 96x54 --set thrower.count=0 \
  --set balls.mass_kg=3 -q --force --force >/dev/null 2>"$tmp/twice.log" || { cat "$tmp/twice.log"; fail "options given twice"; }
size=$(python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print(*struct.unpack('>II', d[16:24]))" \
  "$tmp/twice/frame_00003.png")
[ "$size" = "96 54" ] || fail "--size given twice: $size, not the last (96 54)"

# Frame lists, as snapshot takes them; a video needs them consecutive.
"$swish" render "$scene" -o "$tmp/list" --frames 0,7,10:11 --size 64x36 -q >/dev/null || fail "render --frames 0,7,10:11"
[ "$(cd "$tmp/list" && echo frame_*.png)" = "frame_00000.png frame_00007.png frame_00010.png frame_00011.png" ] ||
  fail "render --frames 0,7,10:11 wrote $(cd "$tmp/list" && echo frame_*.png)"
"$swish" render "$scene" -o "$tmp/gap" --frames 0,7 --video "$tmp/gap.mp4" --size 64x36 -q >/dev/null 2>&1
[ $? -eq 2 ] || fail "render --frames 0,7 --video: not exit 2"

# A filled folder needs --force: accuracy as render.
acc=(accuracy "$src/scenes/swing.toml" --integrators rk4 --dt 2e-3 --seconds 0.05 --repeats 1 --iterations none -o "$tmp/acc")
"$swish" "${acc[@]}" >/dev/null 2>&1 || fail "accuracy into a new folder"
cp "$tmp/acc/runs.csv" "$tmp/runs.first"
"$swish" "${acc[@]}" >/dev/null 2>"$tmp/acc.log"
rc=$?
[ "$rc" -eq 2 ] || fail "accuracy into a filled -o without --force: exit $rc, not 2"
grep -q -- "--force" "$tmp/acc.log" || { cat "$tmp/acc.log"; fail "the refusal does not name --force"; }
cmp -s "$tmp/acc/runs.csv" "$tmp/runs.first" || fail "the refused accuracy run changed runs.csv"
"$swish" "${acc[@]}" --force >/dev/null 2>&1 || fail "accuracy --force"

# compare takes --threads and --memory-budget, and hands the budget on.
"$swish" compare "$scene" --vary balls.mass_kg=1,2 -o "$tmp/c.mp4" --keep-frames "$tmp/ck" --plan --threads 1 \
  --memory-budget 2G >"$tmp/plan.txt" || fail "compare --threads --memory-budget --plan"
grep -q -- "--memory-budget 2G" "$tmp/plan.txt" || fail "compare's variants do not get --memory-budget"
echo "command line rules hold across subcommands"
