#!/usr/bin/env bash
# Render end to end, an older swish against a newer one, alternating in one
# run (this machine's speed swings by a third from hour to hour): PNG frames
# alone, PNGs with a video, and (new only) a video alone, each ROUNDS times;
# prints the wall seconds of each run and the frames per second of the best.
#
#   tools/bench/render_ab.sh OLD_SWISH NEW_SWISH [SCENE] [SIZE] [ROUNDS]
set -euo pipefail
old=$1 new=$2 scene=${3:-scenes/basket.toml} size=${4:-1280x720} rounds=${5:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
duration=$(sed -n 's/^duration_s *= *\([0-9.]*\).*/\1/p' "$scene")
frames=$(echo "$duration * 30 / 1 + 1" | bc)
declare -A best
run() {  # run NAME COMMAND...
  local name=$1 t0 t1 s
  shift
  rm -rf "$work/out" "$work/v.mp4"
  t0=$(date +%s.%N)
  "$@" >/dev/null
  t1=$(date +%s.%N)
  s=$(echo "$t1 - $t0" | bc)
  printf '%-28s %6.2f s\n' "$name" "$s"
  if [ -z "${best[$name]:-}" ] || [ "$(echo "$s < ${best[$name]}" | bc)" -eq 1 ]; then best[$name]=$s; fi
}
for r in $(seq "$rounds"); do
  echo "# round $r"
  run "old: PNG" "$old" render "$scene" --size "$size" -q -o "$work/out"
  run "new: PNG" "$new" render "$scene" --size "$size" -q -o "$work/out"
  run "old: PNG + video after" "$old" render "$scene" --size "$size" -q -o "$work/out" --video "$work/v.mp4"
  run "new: PNG + video" "$new" render "$scene" --size "$size" -q -o "$work/out" --video "$work/v.mp4"
  run "new: video alone" "$new" render "$scene" --size "$size" -q --video "$work/v.mp4"
done
echo "# best of $rounds, $frames frames of $size (the command's whole wall time, start-up included)"
for name in "old: PNG" "new: PNG" "old: PNG + video after" "new: PNG + video" "new: video alone"; do
  printf '%-28s %6.2f s  %5.1f frames/s\n' "$name" "${best[$name]}" "$(echo "$frames / ${best[$name]}" | bc -l)"
done
