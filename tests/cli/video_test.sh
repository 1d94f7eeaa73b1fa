#!/usr/bin/env bash
# Videos as users ask for them: the container and codec follow the file's
# extension (read back with ffprobe), a video alone writes no PNG and is the
# same file as one made beside PNGs (the same frames went down the pipe), and
# the default quality keeps the strings: the decoded frames' luma against the
# PNGs' (converted alike) and the RGB floor that 4:2:0 chroma sets.
# Usage: video_test.sh SWISH SOURCE_DIR
set -u
swish=$1
src=$2
goal=$src/scenes/goal_net.toml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
cd "$tmp" || exit 1

probe() {  # probe FILE: codec,width,height,pix_fmt,frames
  ffprobe -v error -count_frames -select_streams v:0 \
    -show_entries stream=codec_name,width,height,pix_fmt,nb_read_frames -of csv=p=0 "$1"
}
expect() {  # expect WHAT GOT WANTED
  if [ "$2" = "$3" ]; then echo "ok: $1: $2"; else echo "FAIL: $1: $2, expected $3"; fail=1; fi
}

# Each format from its extension, a video alone (no -o): 0.5 s at 24 fps is
# 13 frames; odd sizes are padded to even for 4:2:0 and 4:2:2.
for spec in "v.mp4 h264,162,92,yuv420p,13" "v.mkv h264,162,92,yuv420p,13" "v.webm vp9,162,92,yuv420p,13" \
  "v.mov prores,162,92,yuv422p10le,13" "v.gif gif,161,91,bgra,13" "V.MP4 h264,162,92,yuv420p,13"; do
  read -r file want <<<"$spec"
  if ! "$swish" render "$goal" --seconds 0.5 --fps 24 --size 161x91 -q --video "$file" >"$file.out" 2>"$file.err"; then
    echo "FAIL: --video $file: $(cat "$file.err")"; fail=1; continue
  fi
  expect "--video $file" "$(probe "$file")" "$want"
  grep -q "^video  *$file (" "$file.out" || { echo "FAIL: --video $file: no video line"; cat "$file.out"; fail=1; }
done
[ -z "$(find . -name '*.png')" ] || { echo "FAIL: a video alone wrote PNGs: $(find . -name '*.png')"; fail=1; }

# A GIF above 50 fps keeps every other frame: 1 s at 60 fps plays at 30.
"$swish" render "$goal" --seconds 1 --fps 60 --size 96x54 -q --video g60.gif >g60.out || fail=1
expect "a 60 fps GIF's frames" "$(probe g60.gif | cut -d, -f5)" 31
grep -q "30 fps" g60.out || { echo "FAIL: the GIF's line does not say 30 fps"; cat g60.out; fail=1; }

# compare takes the formats and the quality too: a VP9 grid, and at a
# coarser --crf a smaller file of the same frames.
for crf in 24 45; do
  "$swish" compare "$goal" --vary thrower.seed=1,2 --seconds 0.5 --size 160x90 -q --no-cost -o "grid$crf.webm" \
    --crf "$crf" >/dev/null || { echo "FAIL: compare -o grid$crf.webm"; fail=1; }
done
expect "compare -o .webm" "$(probe grid24.webm | cut -d, -f1,5)" "vp9,16"
if [ "$(stat -c %s grid45.webm)" -lt "$(stat -c %s grid24.webm)" ]; then echo "ok: compare --crf 45 is smaller than 24"; else
  echo "FAIL: compare --crf 45 is not smaller than --crf 24"; fail=1; fi

# The pipe carries the frames the PNGs hold: the same H.264 file either way.
"$swish" render "$goal" --seconds 1 --size 320x180 -q --video alone.mp4 >/dev/null || fail=1
"$swish" render "$goal" --seconds 1 --size 320x180 -q -o png --video beside.mp4 >/dev/null || fail=1
if cmp -s alone.mp4 beside.mp4; then echo "ok: a video alone is the file made beside PNGs"; else
  echo "FAIL: the video alone differs from the one made beside PNGs"; fail=1; fi

# Quality at 640 x 360, where x264's own default (crf 23) left the strings
# mushy: the default's luma and RGB PSNR against the PNGs (measured 40.4 and
# 31.1 dB; crf 23 gives 35.8 and 29.5).
"$swish" render "$goal" --seconds 1 --size 640x360 -q -o q --video q.mp4 >/dev/null || fail=1
luma=$(ffmpeg -nostdin -i q.mp4 -framerate 30 -i q/frame_%05d.png \
  -lavfi "[0:v]settb=1/30,setpts=N[a];[1:v]settb=1/30,setpts=N,scale=out_color_matrix=bt709:out_range=tv,format=yuv420p[b];[a][b]psnr" -f null - 2>&1 |
  sed -n 's/.*PSNR y:\([0-9.]*\).*/\1/p' | tail -1)
rgb=$(ffmpeg -nostdin -i q.mp4 -framerate 30 -i q/frame_%05d.png \
  -lavfi "[0:v]settb=1/30,setpts=N,scale=in_color_matrix=bt709:in_range=tv,format=gbrp[a];[1:v]settb=1/30,setpts=N,format=gbrp[b];[a][b]psnr" -f null - 2>&1 |
  sed -n 's/.*PSNR.* average:\([0-9.]*\).*/\1/p' | tail -1)
if awk -v y="$luma" -v c="$rgb" 'BEGIN { exit !(y >= 39 && c >= 30) }'; then
  echo "ok: default quality at 640 x 360: luma $luma dB, RGB $rgb dB"
else
  echo "FAIL: default quality at 640 x 360: luma '$luma' dB (at least 39), RGB '$rgb' dB (at least 30)"; fail=1
fi

# --caption: the --label on every frame, the PNGs and the video alike; the
# frame below the caption's box is the uncaptioned frame's, pixel for pixel.
"$swish" render "$goal" --seconds 0.2 --size 320x180 -q -o plain >/dev/null || fail=1
"$swish" render "$goal" --seconds 0.2 --size 320x180 -q -o cap --video cap.mp4 --label "k = 40 N/m" --caption \
  >/dev/null || fail=1
same_below() { ffmpeg -v error -i "$1" -vf crop=320:150:0:30 -f framemd5 - | grep -v '^#'; }
[ "$(same_below plain/frame_00003.png)" = "$(same_below cap/frame_00003.png)" ] ||
  { echo "FAIL: --caption changed the frame outside its box"; fail=1; }
# The box's top left: white text (the brightest pixel) on a darkened frame.
bright() { ffmpeg -v error -i "$1" -vf "crop=48:10:5:5,format=gray" -f rawvideo - | od -An -v -tu1 | tr -s ' ' '\n' | sort -n | tail -1; }
dark() { ffmpeg -v error -i "$1" -vf "crop=48:10:5:5,format=gray" -f rawvideo - | od -An -v -tu1 | tr -s ' ' '\n' | grep . | sort -n | awk '{ a[NR] = $1 } END { print a[int(NR / 2)] }'; }
for f in cap/frame_00003.png cap.mp4; do
  b=$(bright "$f") d=$(dark "$f") p=$(dark plain/frame_00003.png)
  if [ "$b" -lt 230 ] || [ "$d" -gt $((p * 6 / 10)) ]; then
    echo "FAIL: --caption in $f: brightest $b, median $d against $p uncaptioned"; fail=1
  else
    echo "ok: --caption in $f: brightest $b, median $d against $p uncaptioned"
  fi
done

exit $fail
