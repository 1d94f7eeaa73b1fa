#!/usr/bin/env bash
# How close swish's videos come to their PNG frames: for each --crf and
# --preset given, renders SCENE's first SECONDS at SIZE with both PNGs and a
# video, decodes the video back to RGB (BT.709, studio range, as it is
# tagged) and prints ffmpeg's PSNR and SSIM of the frames against the PNGs,
# the file size and the run's wall time (drawing, PNG and video together).
# "Y dB" is the luma's PSNR against the PNGs converted alike (the encoder's
# own loss); "RGB dB" adds what 4:2:0 chroma and 8-bit YUV lose (crf 0 shows
# that floor). Both inputs are re-timed frame by frame (a container may round
# times to milliseconds, which would pair a frame with its neighbour).
#
#   tools/bench/video_quality.sh build/swish scenes/goal_net.toml 640x360 2 "23 18 14" "faster medium"
set -euo pipefail
swish=$1 scene=$2 size=${3:-640x360} seconds=${4:-2} crfs=${5:-"23 18"} presets=${6:-"faster"} ext=${7:-mp4}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-6s %-4s %-9s %7s %7s %7s %8s %8s\n' format crf preset "Y dB" "RGB dB" SSIM "size KB" "wall s"
for preset in $presets; do
  for crf in $crfs; do
    out=$("$swish" render "$scene" --seconds "$seconds" --size "$size" -q --force -o "$work/png" \
      --video "$work/v.$ext" --crf "$crf" --preset "$preset")
    wall=$(sed -n 's/^wall *\([0-9.]*\) s.*/\1/p' <<<"$out")
    # Both inputs to planar RGB; the video read as its tags say.
    scores=$(ffmpeg -nostdin -loglevel info -i "$work/v.$ext" -framerate 30 -i "$work/png/frame_%05d.png" \
      -lavfi "[0:v]settb=1/30,setpts=N,scale=in_color_matrix=bt709:in_range=tv,format=gbrp[a];[1:v]settb=1/30,setpts=N,format=gbrp[b];[a][b]psnr;[0:v]null[c]" \
      -map '[c]' -f null - 2>&1 | sed -n 's/.*PSNR.* average:\([0-9.inf]*\).*/\1/p' | tail -1)
    luma=$(ffmpeg -nostdin -loglevel info -i "$work/v.$ext" -framerate 30 -i "$work/png/frame_%05d.png" \
      -lavfi "[0:v]settb=1/30,setpts=N[a];[1:v]settb=1/30,setpts=N,scale=out_color_matrix=bt709:out_range=tv,format=yuv420p[b];[a][b]psnr" \
      -f null - 2>&1 | sed -n 's/.*PSNR y:\([0-9.inf]*\).*/\1/p' | tail -1)
    ssim=$(ffmpeg -nostdin -loglevel info -i "$work/v.$ext" -framerate 30 -i "$work/png/frame_%05d.png" \
      -lavfi "[0:v]settb=1/30,setpts=N,scale=in_color_matrix=bt709:in_range=tv,format=gbrp[a];[1:v]settb=1/30,setpts=N,format=gbrp[b];[a][b]ssim" \
      -f null - 2>&1 | sed -n 's/.*SSIM.* All:\([0-9.]*\).*/\1/p' | tail -1)
    kb=$(($(stat -c %s "$work/v.$ext") / 1024))
    printf '%-6s %-4s %-9s %7.2f %7.2f %7.4f %8s %8s\n' "$ext" "$crf" "$preset" "$luma" "$scores" "$ssim" "$kb" "$wall"
  done
done
