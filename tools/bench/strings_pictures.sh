#!/usr/bin/env bash
# Before and after pictures of the strings, knots and shadows: SCENE drawn by
# an older and a newer swish (the same camera, given with --set so that both
# see the same view) at 1280 x 720, 640 x 360 and 320 x 180; each cell is the
# frame's middle half, scaled with nearest-neighbour to 640 x 360 so that the
# pixels show. Columns: before, after; rows: the three sizes.
#
#   tools/bench/strings_pictures.sh OLD_SWISH NEW_SWISH SCENE FRAME OUT.png [--set ...]
set -euo pipefail
old=$1 new=$2 scene=$3 frame=$4 out=$5
shift 5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
inputs=() graph=""
n=0
for size in 1280x720 640x360 320x180; do
  w=${size%x*} h=${size#*x}
  for who in old new; do
    bin=$old
    [ "$who" = new ] && bin=$new
    "$bin" render "$scene" --frames "$frame" --size "$size" -q -o "$work/$who-$size" "$@" >/dev/null
    inputs+=(-i "$(printf '%s/%s-%s/frame_%05d.png' "$work" "$who" "$size" "$frame")")
    graph+="[$n]crop=$((w / 2)):$((h / 2)):$((w / 4)):$((h / 4)),scale=640:360:flags=neighbor[c$n];"
    n=$((n + 1))
  done
done
graph+="[c0][c1]hstack[r0];[c2][c3]hstack[r1];[c4][c5]hstack[r2];[r0][r1][r2]vstack=3"
ffmpeg -nostdin -v error -y "${inputs[@]}" -filter_complex "$graph" "$out"
