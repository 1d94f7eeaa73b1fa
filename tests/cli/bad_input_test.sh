#!/usr/bin/env bash
# The bad-input suite: what a hostile or careless user can type, one class of
# failure per test (CTest runs each as bad_input.CLASS). Every case asserts
# the exit code, that the message names the place (the key, file:line:col,
# the option or the path), and that nothing was written or left behind.
# Usage: bad_input_test.sh SWISH SOURCE_DIR CLASS
set -u
swish=$1
src=$2
class=$3
basket=$src/scenes/basket.toml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

# run CODE DESCRIPTION -- command...: runs it (60 s at most: a hang fails),
# checks its exit code and that stderr is one line of sensible length (or
# $want_lines lines, for a file with several mistakes).
run() {
  local want=$1 what=$2
  shift 3
  timeout -s KILL 60 "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"; head -c 2000 "$tmp/err"; fail=1; return
  fi
  if [ "$want" -eq 2 ]; then
    local lines longest
    lines=$(grep -c . "$tmp/err")
    longest=$(awk '{ if (length($0) > m) m = length($0) } END { print m + 0 }' "$tmp/err")
    if [ "$lines" -ne "${want_lines:-1}" ] || [ "$longest" -gt 400 ]; then
      echo "FAIL: $what: the error is $lines lines, the longest $longest characters:"; cat "$tmp/err"; fail=1; return
    fi
  fi
  echo "ok: $what (exit $got): $(head -1 "$tmp/err")"
}
says() {  # says TEXT: the last command's stderr holds TEXT
  grep -qF -- "$1" "$tmp/err" || { echo "FAIL: the message lacks: $1"; cat "$tmp/err"; fail=1; }
}
absent() {  # absent PATH...: nothing there
  for p in "$@"; do
    [ ! -e "$p" ] || { echo "FAIL: $p was written"; ls -la "$p"; fail=1; }
  done
}
no_part() {  # no_part DIR: no temporary file left in it
  local left
  left=$(find "$1" -name '*.part*' 2>/dev/null)
  [ -z "$left" ] || { echo "FAIL: temporary files left: $left"; fail=1; }
}
only_whole_frames() {  # only_whole_frames DIR: every file a readable PNG frame
  for f in "$1"/*; do
    [ -e "$f" ] || continue
    case $(basename "$f") in frame_[0-9][0-9][0-9][0-9][0-9].png) ;; *) echo "FAIL: stray file $f"; fail=1; continue ;; esac
    ffprobe -v error "$f" >/dev/null 2>&1 || { echo "FAIL: $f is not a whole PNG"; fail=1; }
  done
}
# started COMMAND...: starts it in the background with its output in $tmp,
# sets $pid once its first frame is on disk (or after 20 s).
started() {
  local dir=$1
  shift
  "$@" >"$tmp/out" 2>"$tmp/err" &
  pid=$!
  for _ in $(seq 200); do
    ls "$dir"/frame_*.png >/dev/null 2>&1 && break
    sleep 0.1
  done
}
# stop_within SIGNAL SECONDS WANT: sends SIGNAL to $pid, expects exit WANT
# within SECONDS.
stop_within() {
  local sig=$1 limit=$2 want=$3 t0 t1 rc
  t0=$(date +%s.%N)
  kill -"$sig" "$pid"
  wait "$pid"
  rc=$?
  t1=$(date +%s.%N)
  local took
  took=$(echo "$t1 - $t0" | bc)
  if [ "$rc" -ne "$want" ]; then echo "FAIL: SIG$sig: exit $rc, expected $want"; cat "$tmp/err"; fail=1; fi
  if [ "$(echo "$took > $limit" | bc)" -eq 1 ]; then echo "FAIL: SIG$sig took $took s (limit $limit)"; fail=1; fi
  echo "ok: SIG$sig stopped it in $took s (exit $rc)"
}

case $class in

# Nets and options whose size would overflow or exhaust memory: refused
# from an estimate, before anything is allocated, naming the key.
sizes)
  for pts in "[3000,3000,3000]" "[1200,1200,1200]" "[4096,4096,2]" "[2047,2049,2048]"; do
    run 2 "box net.points=$pts" -- "$swish" check "$basket" --set "net.points=$pts" --probe 0
    says "net.points"; says "memory budget"
  done
  run 2 "flat 4096 x 4096 under a 2G budget" -- "$swish" simulate "$src/scenes/cloth.toml" --set "net.points=[4096,4096]" --memory-budget 2G -q
  says "net.points"; says "beyond the memory budget of 2.15 GB"
  run 2 "a 64 x 64 cloth under a 1M budget" -- env SWISH_MEMORY_BUDGET=1M "$swish" check "$src/scenes/cloth.toml" --set "net.points=[64,64]" --probe 0
  says "memory budget"
  run 2 "a budget that is not a size" -- "$swish" check "$basket" --memory-budget lots
  says "--memory-budget lots"
  run 2 "render a huge net: no folder made" -- "$swish" render "$basket" -o "$tmp/r" --set "net.points=[2500,2500,2500]"
  absent "$tmp/r"
  # A surface net is stored as a surface: a tall thin box loads quickly.
  run 0 "box [2,2000,2] loads" -- "$swish" check "$basket" --set "net.points=[2,2000,2]" --probe 0
  ;;

# Runs no machine could finish, and frame counts past any use: refused
# at once, naming dt_s or the option, instead of hanging.
work)
  for dt in 1e-9 1e-300 5e-324 2.2250738585072014e-308; do
    run 2 "dt_s = $dt" -- "$swish" simulate "$basket" --set "simulation.dt_s=$dt" -q
    says "simulation.dt_s"; says "beyond what a run can finish"
    run 2 "check with dt_s = $dt" -- "$swish" check "$basket" --set "simulation.dt_s=$dt"
  done
  sed 's/^dt_s = [0-9.e-]*/dt_s = 1e-9/' "$basket" >"$tmp/tiny_dt.toml"
  run 2 "dt_s in a file is blamed at its line" -- "$swish" simulate "$tmp/tiny_dt.toml" -q
  says "tiny_dt.toml:$(grep -n '^dt_s' "$basket" | cut -d: -f1):8: simulation.dt_s"
  run 2 "render --seconds 5e6" -- "$swish" render "$basket" -o "$tmp/r" --seconds 5e6
  says "--seconds 5e+06"; absent "$tmp/r"
  run 2 "render at 1000 fps for 1e5 s of a 1 s step" -- "$swish" render "$src/scenes/hard/large_step.toml" -o "$tmp/r" --seconds 20000 --fps 1000 --set simulation.dt_s=1
  says "frames; a run has at most"; absent "$tmp/r"
  run 2 "snapshot --frames past the run" -- "$swish" snapshot "$basket" --baseline "$tmp/b" --frames 0:2000000000 --update
  says "--frames 0:2000000000"; absent "$tmp/b"
  run 2 "accuracy with a step of 1e-12" -- "$swish" accuracy "$basket" --dt 1e-12 -o "$tmp/a"
  says "--dt 1e-12"; absent "$tmp/a"
  ;;

# Floating-point options: NaN, inf, out of range, not numbers: one line
# that states the limits.
numbers)
  for v in nan inf -inf -1 1e999 abc 1e10; do
    run 2 "simulate --seconds $v" -- "$swish" simulate "$basket" --seconds "$v" -q
    says "--seconds"
    run 2 "check --probe $v" -- "$swish" check "$basket" --probe "$v"
    says "--probe"
    run 2 "render --seconds $v" -- "$swish" render "$basket" -o "$tmp/r" --seconds "$v"
    absent "$tmp/r"
  done
  run 2 "snapshot --tolerance nan" -- "$swish" snapshot "$basket" --baseline "$tmp/b" --tolerance nan
  run 2 "snapshot --max-fraction 2" -- "$swish" snapshot "$basket" --baseline "$tmp/b" --max-fraction 2
  says "from 0 to 1"
  run 2 "accuracy --seconds inf" -- "$swish" accuracy "$basket" --seconds inf -o "$tmp/a"
  absent "$tmp/a"
  for dt in nan inf:1e-3 1e-3:nan 2 "1e-3,inf" 1e-1:1e-200; do
    run 2 "accuracy --dt $dt" -- "$swish" accuracy "$basket" --dt "$dt" -o "$tmp/a"
    says "--dt $dt"; absent "$tmp/a"
  done
  run 2 "compare --seconds nan" -- "$swish" compare "$basket" --vary thrower.seed=1,2 --seconds nan -o "$tmp/c.mp4"
  run 2 "--threads 100000" -- "$swish" simulate "$basket" --threads 100000
  ;;

# --samples and --size against what the GL context reports, before any work.
gl_limits)
  for n in 5 8 16; do
    run 2 "render --samples $n" -- "$swish" render "$basket" -o "$tmp/r" --samples "$n"
    says "--samples $n: this OpenGL gives at most"; absent "$tmp/r"
  done
  run 2 "render --samples 64" -- "$swish" render "$basket" -o "$tmp/r" --samples 64
  for size in 16385x100 100x20000 8192x8192 12000x12000; do
    run 2 "render --size $size" -- "$swish" render "$basket" -o "$tmp/r" --size "$size"
    says "--size"; absent "$tmp/r"
  done
  run 2 "compare --samples 8" -- "$swish" compare "$basket" --vary thrower.seed=1,2 --samples 8 -o "$tmp/c.mp4"
  says "--samples 8"; absent "$tmp/c.mp4"
  run 2 "snapshot --size 30000x10" -- "$swish" snapshot "$basket" --baseline "$tmp/b" --size 30000x10 --update
  absent "$tmp/b"
  "$swish" render --help >"$tmp/out"
  grep -q "GL_MAX_SAMPLES" "$tmp/out" || { echo "FAIL: render --help does not say what limits --samples"; fail=1; }
  ;;

# Assets: a PNG whose header claims a huge image is refused from its header,
# naming the file and the key; broken assets are refused by check and
# simulate as by render; libpng's own lines never reach stderr.
assets)
  python3 - "$tmp" <<'EOF'
import struct, sys, zlib
def png(path, w, h, body=b""):
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
    open(path, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)) + body)
png(sys.argv[1] + "/huge.png", 20000, 20000)
png(sys.argv[1] + "/wide.png", 16385, 4)
png(sys.argv[1] + "/cut.png", 64, 64, b"\x00\x00\x00\x10IDAT" + b"\x78\x9c" + b"\x00" * 4)
open(sys.argv[1] + "/garbage.png", "wb").write(bytes(range(256)) * 4)
open(sys.argv[1] + "/garbage.obj", "wb").write(b"v 1 2\nf 1 2 9\n" + bytes(range(256)))
EOF
  for cmd in check simulate render; do
    extra=()
    [ $cmd = render ] && extra=(-o "$tmp/r")
    [ $cmd = check ] && extra=(--probe 0)
    run 2 "$cmd: a texture claiming 20000 x 20000" -- /usr/bin/time -f "%M" -o "$tmp/rss" "$swish" $cmd "$basket" "${extra[@]}" --set "render.ground_texture=$tmp/huge.png"
    says "render.ground_texture"; says "huge.png"; says "20000 x 20000"
    [ "$(tail -1 "$tmp/rss")" -lt 400000 ] || { echo "FAIL: refusing the texture took $(tail -1 "$tmp/rss") KB"; fail=1; }
    run 2 "$cmd: a texture 16385 wide" -- "$swish" $cmd "$basket" "${extra[@]}" --set "render.ball_texture=$tmp/wide.png"
    says "render.ball_texture"; says "wide.png"
    for bad in "render.ball_texture=$tmp/cut.png" "render.ground_texture=$tmp/garbage.png" \
               "render.ball_mesh=$tmp/garbage.obj" "render.frame_mesh=$tmp/none.obj"; do
      run 2 "$cmd: --set $bad" -- "$swish" $cmd "$basket" "${extra[@]}" --set "$bad"
      says "${bad%%=*}"
      grep -q "libpng" "$tmp/err" && { echo "FAIL: libpng's own line on stderr"; fail=1; }
    done
    absent "$tmp/r"
  done
  ;;

# Signals: Ctrl-C and SIGTERM stop within half a second wherever the run is
# (inside one frame's simulation, inside check's probe), leaving only whole
# frames; a kill -9 leaves no temporary file and no stale lock.
signals)
  # A slow frame: the peer net under implicit Euler at 4 simulated seconds a frame.
  slow=("$swish" render "$src/scenes/peer_net.toml" --size 320x180 --fps 1 --seconds 30 -q --set simulation.integrator=implicit_euler)
  started "$tmp/s1" "${slow[@]}" -o "$tmp/s1"
  sleep 0.5
  stop_within TERM 0.5 143
  says "terminated"; only_whole_frames "$tmp/s1"; no_part "$tmp/s1"
  started "$tmp/s2" "${slow[@]}" -o "$tmp/s2"
  sleep 0.5
  stop_within INT 0.5 130
  says "interrupted"; only_whole_frames "$tmp/s2"
  "$swish" check "$src/scenes/peer_net.toml" --probe 60 --set simulation.duration_s=60 >"$tmp/out" 2>"$tmp/err" &
  pid=$!
  sleep 2
  stop_within TERM 0.5 143
  "$swish" simulate "$src/scenes/peer_net.toml" --seconds 60 -q --csv "$tmp/t.csv" --trace particle:0 \
    --set simulation.integrator=implicit_euler >"$tmp/out" 2>"$tmp/err" &
  pid=$!
  sleep 1.5
  stop_within INT 0.5 130
  absent "$tmp/t.csv"; no_part "$tmp"
  # A video alone, stopped after SECONDS: exit 130 within half a second,
  # ffmpeg ended with it, no file and no part left.
  stop_video_alone() {  # stop_video_alone SECONDS FILE RENDER-OPTIONS...
    local after=$1 file=$2
    shift 2
    "$swish" render "$basket" -q --video "$file" "$@" >"$tmp/out" 2>"$tmp/err" &
    pid=$!
    sleep "$after"
    stop_within INT 0.5 130
    says "no video written"; absent "$file"; no_part "$tmp"
    sleep 0.2
    # (the bracket keeps grep's own command line from matching)
    grep -qs "$(dirname "$file")/[$(basename "$file" | cut -c1)]$(basename "$file" | cut -c2-)" /proc/[0-9]*/cmdline &&
      { echo "FAIL: ffmpeg outlived swish"; fail=1; }
  }
  stop_video_alone 2 "$tmp/s.webm" --seconds 20 --size 320x180
  # Stopped while ffmpeg finishes a slow encode (all frames drawn by 5 s,
  # VP9 at veryslow takes seconds more): swish does not wait for ffmpeg.
  stop_video_alone 5 "$tmp/f.webm" --seconds 0.5 --size 1920x1080 --preset veryslow
  started "$tmp/s3" "$swish" render "$basket" -o "$tmp/s3" --seconds 20 -q
  sleep 1
  kill -KILL "$pid"; wait "$pid" 2>/dev/null
  only_whole_frames "$tmp/s3"; no_part "$tmp/s3"
  run 0 "after a kill -9 the folder is free (--force)" -- "$swish" render "$basket" -o "$tmp/s3" --seconds 0.1 --size 64x36 -q --force
  [ "$(ls "$tmp/s3" | wc -l)" -eq 4 ] || { echo "FAIL: --force left earlier frames: $(ls "$tmp/s3" | wc -l) files"; fail=1; }
  ;;

# An output folder holds one run; every output target is checked before the
# first step.
outputs)
  run 0 "a 1 s render at 10 fps" -- "$swish" render "$basket" -o "$tmp/f" --seconds 1 --fps 10 --size 64x36 -q
  run 0 "a 0.2 s render over it with --force, and its video" -- "$swish" render "$basket" -o "$tmp/f" --seconds 0.2 --fps 10 --size 64x36 -q --force --video "$tmp/f.mp4"
  [ "$(ls "$tmp/f" | wc -l)" -eq 3 ] || { echo "FAIL: the folder holds $(ls "$tmp/f" | wc -l) frames, not this run's 3"; fail=1; }
  n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$tmp/f.mp4")
  [ "$n" = 3 ] || { echo "FAIL: the video has $n frames, not 3"; fail=1; }
  run 0 "--frames 2:4 with --force: only those" -- "$swish" render "$basket" -o "$tmp/f" --seconds 1 --fps 10 --size 64x36 -q --force --frames 2:4 --video "$tmp/g.mp4"
  [ "$(ls "$tmp/f" | tr '\n' ' ')" = "frame_00002.png frame_00003.png frame_00004.png " ] || { echo "FAIL: $(ls "$tmp/f")"; fail=1; }
  n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$tmp/g.mp4")
  [ "$n" = 3 ] || { echo "FAIL: the --frames video has $n frames, not 3"; fail=1; }
  # Two runs into one folder: the second is refused, whichever comes first.
  mkdir "$tmp/two"
  "$swish" render "$basket" -o "$tmp/two" --seconds 3 --size 320x180 -q >/dev/null 2>"$tmp/err1" &
  p1=$!
  "$swish" render "$src/scenes/hammock.toml" -o "$tmp/two" --seconds 3 --size 320x180 -q >/dev/null 2>"$tmp/err2" &
  p2=$!
  wait $p1; r1=$?; wait $p2; r2=$?
  if ! { [ $r1 -eq 0 ] && [ $r2 -eq 2 ]; } && ! { [ $r1 -eq 2 ] && [ $r2 -eq 0 ]; }; then
    echo "FAIL: two runs into one folder exited $r1 and $r2"; cat "$tmp/err1" "$tmp/err2"; fail=1
  else
    grep -hq "another swish run is writing into this folder" "$tmp/err1" "$tmp/err2" || { echo "FAIL: no 'in use' message"; fail=1; }
    echo "ok: two runs into one folder: exits $r1 and $r2"
  fi
  run 2 "a non-empty folder without --force" -- "$swish" render "$basket" -o "$tmp/f" --seconds 0.1 -q
  says "not empty"
  touch "$tmp/file"
  for bad in "$tmp/file/sub" "" "/proc/swish-test" "$tmp/file"; do
    run 2 "-o '$bad'" -- "$swish" render "$basket" -o "$bad" --seconds 0.1 -q
    says "-o "
  done
  for bad in "$tmp/missing/v.mp4" "$tmp" "$tmp/v.avi" "/proc/v.mp4"; do
    run 2 "--video '$bad'" -- "$swish" render "$basket" -o "$tmp/v" --seconds 0.1 -q --video "$bad"
    says "--video $bad"; absent "$tmp/v"
  done
  # Video settings that cannot be: refused before any work, nothing written.
  for case in "--video $tmp/v.mpg|--video $tmp/v.mpg: swish writes .mp4" "--video $tmp/v|--video $tmp/v: swish writes" \
    "--video $tmp/v.mp4 --crf 52|--crf 52: H.264 in MP4 takes 0 (best) to 51" \
    "--video $tmp/v.webm --crf 64|--crf: Value 64 not in range" \
    "--video $tmp/v.mov --crf 10|--crf 10: ProRes 422 HQ in QuickTime (.mov) takes no --crf" \
    "--video $tmp/v.gif --preset fast|--preset fast: GIF, a palette for each frame (.gif) takes no --preset" \
    "--video $tmp/v.mkv --preset quick|--preset quick: not a preset" \
    "--crf 20|--crf sets the quality of the --video, and no --video was given" \
    "--preset slow|--preset sets the quality" \
    "--caption|--caption draws the --label on the frames, and no --label was given"; do
    IFS='|' read -r opts msg <<<"$case"
    # shellcheck disable=SC2086
    run 2 "render -o with $opts" -- "$swish" render "$basket" -o "$tmp/v" --seconds 0.1 -q $opts
    says "$msg"; absent "$tmp/v" "$tmp/v.mpg" "$tmp/v.mp4" "$tmp/v.webm" "$tmp/v.mov" "$tmp/v.gif" "$tmp/v.mkv"
  done
  run 2 "render with neither -o nor --video" -- "$swish" render "$basket" --seconds 0.1 -q
  says "nothing to write: give -o DIR"
  for case in "$tmp/missing/v.webm|its folder" "$tmp/file/v.gif|is not a folder" "$tmp/v.avi|swish writes .mp4, .mkv"; do
    IFS='|' read -r path msg <<<"$case"
    run 2 "--video '$path' alone" -- "$swish" render "$basket" --seconds 0.1 -q --video "$path"
    says "--video $path"; says "$msg"
  done
  for bad in "$tmp" "$tmp/missing/s.json" "$tmp/file/s.json"; do
    run 2 "--summary '$bad'" -- "$swish" render "$basket" -o "$tmp/v" --seconds 0.1 -q --summary "$bad"
    says "--summary $bad"; absent "$tmp/v"
    run 2 "--csv '$bad'" -- "$swish" simulate "$basket" --seconds 0.1 -q --csv "$bad" --trace energy
    says "--csv $bad"
  done
  run 2 "--trace without --csv" -- "$swish" simulate "$basket" --seconds 0.1 -q --trace energy
  says "--trace energy: needs --csv"
  run 2 "snapshot --baseline under a file" -- "$swish" snapshot "$basket" --baseline "$tmp/file/b" --update
  says "--baseline"
  run 2 "compare -o with another extension" -- "$swish" compare "$basket" --vary thrower.seed=1,2 -o "$tmp/c.avi"
  says "-o $tmp/c.avi: swish writes .mp4, .mkv, .webm, .mov, .gif"
  run 2 "compare -o .gif with --crf" -- "$swish" compare "$basket" --vary thrower.seed=1,2 -o "$tmp/c.gif" --crf 20
  says "--crf 20: GIF, a palette for each frame (.gif) takes no --crf"; absent "$tmp/c.gif"
  run 2 "compare --preset that is none" -- "$swish" compare "$basket" --vary thrower.seed=1,2 -o "$tmp/c.webm" --preset warp
  says "--preset warp: not a preset"; absent "$tmp/c.webm"
  mkdir -p "$tmp/keep"
  flock "$tmp/keep" sleep 10 &
  holder=$!
  sleep 0.3
  run 2 "compare into a --keep-frames folder another run holds" -- "$swish" compare "$basket" --vary thrower.seed=1,2 --seconds 0.1 -o "$tmp/c.mp4" --keep-frames "$tmp/keep"
  says "another swish run is writing into this folder"
  run 2 "render into a folder another run holds" -- "$swish" render "$basket" -o "$tmp/keep" --seconds 0.1
  says "-o $tmp/keep: another swish run"
  kill $holder 2>/dev/null; wait $holder 2>/dev/null
  run 2 "compare --dt-sized run" -- "$swish" compare "$basket" --vary simulation.dt_s=1e-3,1e-10 -o "$tmp/c.mp4"
  says "--vary simulation.dt_s=1e-3,1e-10"; absent "$tmp/c.mp4"
  run 2 "accuracy -o under a file" -- "$swish" accuracy "$basket" -o "$tmp/file/a" --seconds 0.1
  says "-o "
  no_part "$tmp"
  ;;

# Faults of the machine: a full disk, a file-size limit, ffmpeg missing or
# failing. Exit 3 (2 for what is known before the work), no temporary file
# left, the reason shown.
faults)
  run 2 "--video without ffmpeg on PATH" -- env PATH=/nonexistent "$swish" render "$basket" -o "$tmp/n" --seconds 0.1 --video "$tmp/n.mp4"
  says "needs the ffmpeg program"; absent "$tmp/n" "$tmp/n.mp4"
  # A file-size limit of 64 KB: a 1280 x 720 frame does not fit.
  run 3 "a frame cut by a file-size limit" -- bash -c "ulimit -f 64; exec '$swish' render '$basket' -o '$tmp/l' --seconds 0.1 -q"
  says "a file-size limit"; no_part "$tmp/l"; only_whole_frames "$tmp/l"
  run 3 "a CSV cut by a file-size limit" -- bash -c "ulimit -f 16; exec '$swish' simulate '$basket' --seconds 2 -q --csv '$tmp/l.csv' --trace energy --every 1"
  absent "$tmp/l.csv"; no_part "$tmp"
  # A full disk: a small tmpfs, when this runs as root and may mount.
  mkdir "$tmp/disk"
  if [ "$(id -u)" -eq 0 ] && mount -t tmpfs -o size=600k tmpfs "$tmp/disk" 2>/dev/null; then
    run 3 "frames onto a full disk" -- "$swish" render "$basket" -o "$tmp/disk/f" --seconds 1 -q
    says "the disk is full"; no_part "$tmp/disk"; only_whole_frames "$tmp/disk/f"
    rm -rf "$tmp/disk/f"
    run 3 "a CSV onto a full disk" -- "$swish" simulate "$basket" --seconds 6 -q --csv "$tmp/disk/t.csv" --trace energy \
      --trace particle:1 --trace particle:2 --trace particle:3 --every 1
    says "the disk is full"
    absent "$tmp/disk/t.csv"; no_part "$tmp/disk"
    run 0 "small frames onto the small disk" -- "$swish" render "$basket" -o "$tmp/disk/v" --seconds 0.3 --size 64x36 -q
    head -c 560k /dev/zero >"$tmp/disk/fill" 2>/dev/null
    run 3 "ffmpeg on a full disk says why" -- "$swish" render "$basket" -o "$tmp/v2" --seconds 3 --size 640x360 -q --video "$tmp/disk/v.mp4"
    says "ffmpeg failed"; says "No space left on device"; no_part "$tmp/disk"; absent "$tmp/disk/v.mp4"
    umount "$tmp/disk"
  else
    echo "skip: a full disk (needs root and mount)"
  fi
  ;;

# The scene loader: numbers, ranges, --set, and the inputs toml++ 3.3.0
# mishandles. Exit 2 with file:line:col or the --set.
loader)
  for kv in "world.ground_y_m=9007199254740993" "net.particle_mass_kg=18014398509481984" "world.gravity_m_s2=[0,-9223372036854775807,0]"; do
    run 2 "--set $kv" -- "$swish" check "$basket" --set "$kv" --probe 0
    says "--set $kv"; says "no exact floating-point value"
  done
  sed 's/^ground_y_m = -1.0 /ground_y_m = 9007199254740993/' "$basket" >"$tmp/int.toml"
  run 2 "a large integer in a file" -- "$swish" check "$tmp/int.toml" --probe 0
  says "int.toml:$(grep -n "^ground_y_m" "$basket" | cut -d: -f1):14: world.ground_y_m"
  run 0 "2^53 itself is exact" -- "$swish" check "$basket" --set world.ground_y_m=-9007199254740992 --probe 0
  for kv in "world.epsilon_m=1e301|at most 1e+300" "net.particle_mass_kg=-1|positive" "world.restitution=1.5|between 0 and 1" \
            "camera.fov_deg=200|between 1 and 170" "world.ground_y_m=-1e302|at least -1e+300"; do
    run 2 "range: ${kv%%|*}" -- "$swish" check "$basket" --set "${kv%%|*}" --probe 0
    says "must be ${kv#*|}"
  done
  run 2 "--set replacing [simulation]" -- "$swish" check "$basket" --set 'simulation={ dt_s = -1 }' --probe 0
  says "--set simulation={ dt_s = -1 }: would replace the whole [simulation] table"
  run 2 "--set net={}" -- "$swish" check "$basket" --set 'net={}' --probe 0
  says "--set net={}"
  run 2 "a bad value inside a --set array of tables" -- "$swish" check "$basket" --probe 0 \
    --set 'throws=[{time_s=-1,position_m=[0,1,0]}]'
  says "--set throws="; says "throws.0.time_s"
  # toml++'s two bugs, and others of their kinds, in files and in --set.
  for text in 'x = 2.\xc3\xa9' 'x = 1\xc2\xa1' 'x = true\xd2\x99' 'a = [1, 2]\xc3\xa9' '[a]\xc3\xa9' 'k\xc3\xa9 = 1'; do
    printf "$text\n" >"$tmp/u.toml"
    run 2 "non-ASCII outside a string: $(printf "$text")" -- "$swish" check "$tmp/u.toml"
    says "u.toml:1:"
  done
  { printf '# Ein Korb f\xc3\xbcr B\xc3\xa4lle \xe2\x80\x94 a comment\n'; cat "$basket"; printf '[render]\nknot_radius_m = 0.02 # \xc2\xb0\n'; } >"$tmp/ok.toml"
  run 0 "non-ASCII in comments is fine" -- "$swish" check "$tmp/ok.toml" --probe 0
  run 2 "non-ASCII in a string is read as text" -- "$swish" check "$basket" --probe 0 --set 'simulation.integrator="rk\u00e9"'
  says "is not one of"
  for text in 'a = 1\n[\nb]\n' 'a = 1\n[[\nb]]\n' '[a.\nb]\n' '[ # c\nb]\n'; do
    printf "$text" >"$tmp/h.toml"
    run 2 "a header across lines: $text" -- "$swish" check "$tmp/h.toml"
    says "h.toml:"
  done
  run 2 "--set with a non-ASCII number" -- "$swish" check "$basket" --set "world.ground_y_m=2.$(printf '\xc3\xa9')" --probe 0
  says "--set world.ground_y_m="
  ;;

# Broken scene files (these held before): exit 2 with file:line:col,
# nothing written.
files)
  : >"$tmp/empty.toml"
  run 2 "an empty file" -- "$swish" render "$tmp/empty.toml" -o "$tmp/r"
  says "empty.toml"; absent "$tmp/r"
  head -c 3000 /dev/urandom >"$tmp/binary.toml"
  run 2 "binary" -- "$swish" simulate "$tmp/binary.toml" --csv "$tmp/b.csv" --trace energy
  says "binary.toml"; absent "$tmp/b.csv"
  size=$(wc -c <"$basket")
  for cut in 17 101 555 1234 2000 $((size - 3)); do
    head -c "$cut" "$basket" >"$tmp/cut.toml"
    timeout 60 "$swish" check "$tmp/cut.toml" --probe 0 >/dev/null 2>"$tmp/err"
    rc=$?
    [ $rc -eq 0 ] || [ $rc -eq 2 ] || { echo "FAIL: basket cut at $cut: exit $rc"; cat "$tmp/err"; fail=1; }
    [ $rc -eq 0 ] || grep -q "cut.toml" "$tmp/err" || { echo "FAIL: basket cut at $cut: $(cat "$tmp/err")"; fail=1; }
  done
  echo "ok: the basket cut at six places"
  printf '[simulation]\nintegrator = "rk4\n' >"$tmp/unterminated.toml"
  run 2 "an unterminated string" -- "$swish" check "$tmp/unterminated.toml"
  says "unterminated.toml:2:"
  printf '[simulation]\ndt_s = 0.001\ndt_s = 0.002\n' >"$tmp/dup.toml"
  run 2 "a duplicate key" -- "$swish" check "$tmp/dup.toml"
  says "dup.toml:3:"
  printf '[simulation]\ndt_s = "fast"\n[net]\nshape = "flat"\npoints = [4, 4]\n' >"$tmp/type.toml"
  run 2 "a wrong type" -- "$swish" check "$tmp/type.toml"
  says "type.toml:2:8: simulation.dt_s: expected a number"
  ;;

# A --set is blamed for what it adds (a table, an entry of an array of
# tables, a key of either), never a line of the file, which holds none of
# it; in every command that reads a scene.
set_blame)
  for set in "bogus.x=1" "render.extra.depth=2" "net.structural.nonsense=2" "throws.0.time_s=1" \
             "throws.0.spin_rad_s=[0,0,1]" "camera.view=sideways" "world.wind=[1,0,0]" "effects.lift=true"; do
    for cmd in check simulate render; do
      extra=()
      [ $cmd = render ] && extra=(-o "$tmp/r")
      [ $cmd = simulate ] && extra=(-q)
      run 2 "$cmd --set $set" -- "$swish" $cmd "$basket" "${extra[@]}" --set "$set"
      says "swish: --set $set: "
      grep -q "basket.toml" "$tmp/err" && { echo "FAIL: the file is blamed for --set $set"; fail=1; }
      absent "$tmp/r"
    done
  done
  run 2 "snapshot --set bogus.y=1" -- "$swish" snapshot "$basket" --baseline "$tmp/b" --update --set bogus.y=1
  says "swish: --set bogus.y=1: unknown key \"bogus\""; absent "$tmp/b"
  ;;

# Every mistake of a file in one run, in the file's order, each at its
# place, then how many; nothing written by any command.
mistakes)
  sed -e 's/^stiffness_n_m = 1000.0/stiffness_n_m = -1000.0/' -e 's/^integrator = .*/integrator = "rk5"/' \
      -e 's/^mass_kg = 1.0 /mass_kgs = 1.0 /' -e 's/^restitution = 0.5  /restitution = 1.5  /' "$basket" >"$tmp/m.toml"
  printf '[render]\nball_texture = "textures/basketball.png"\ndraw_knots = "yes"\n' >>"$tmp/m.toml"
  for cmd in check simulate render; do
    extra=()
    [ $cmd = render ] && extra=(-o "$tmp/r")
    [ $cmd = simulate ] && extra=(-q --csv "$tmp/m.csv")
    want_lines=8 run 2 "$cmd: seven mistakes" -- "$swish" $cmd "$tmp/m.toml" "${extra[@]}"
    says "m.toml:$(grep -n '^integrator' "$tmp/m.toml" | cut -d: -f1):14: simulation.integrator: \"rk5\" is not one of"
    says "m.toml:$(grep -n '^stiffness_n_m = -1000' "$tmp/m.toml" | cut -d: -f1):17: net.shear.stiffness_n_m: must be at least 0"
    says "m.toml:$(grep -n '^mass_kgs' "$tmp/m.toml" | cut -d: -f1):1: unknown key \"mass_kgs\" in [balls]; did you mean \"mass_kg\"?"
    says "world.restitution: must be between 0 and 1, got 1.5"
    says "balls.restitution: must be between 0 and 1, got 1.5"
    says "render.ball_texture: $tmp/textures/basketball.png: no such file"
    says "render.draw_knots: expected true or false, found a string"
    says "swish: $tmp/m.toml: 7 mistakes; nothing was run"
    # In the file's order.
    grep -o 'm.toml:[0-9][0-9]*' "$tmp/err" | cut -d: -f2 >"$tmp/lines"
    sort -n -c "$tmp/lines" 2>/dev/null || { echo "FAIL: not in the file's order: $(tr '\n' ' ' <"$tmp/lines")"; fail=1; }
    absent "$tmp/r" "$tmp/m.csv"
  done
  # Past twenty, the rest counted.
  { cat "$basket"; for i in $(seq 30); do printf '[extra_%s]\nx = 1\n' "$i"; done; } >"$tmp/many.toml"
  want_lines=21 run 2 "thirty unknown tables" -- "$swish" check "$tmp/many.toml"
  says "30 mistakes (the first 20 shown); nothing was run"
  ;;

# Assets: a file the scene names that is missing, a folder, or not what it
# should be is said at its key's line (or its --set), in the same words for
# meshes and textures.
asset_places)
  mkdir -p "$tmp/s/folder.png"
  printf 'not a mesh at all\n' >"$tmp/s/bad.obj"
  head -c 300 /dev/urandom >"$tmp/s/bad.png"
  for key in ball_mesh frame_mesh ball_texture ground_texture; do
    for file in "missing/none.x" "folder.png" "bad.obj" "bad.png"; do
      case $key:$file in *mesh:bad.png | *texture:bad.obj) continue ;; esac
      { cat "$basket"; printf '[render]\n%s = "%s"\n' "$key" "$file"; } >"$tmp/s/a.toml"
      line=$(grep -n "^$key = " "$tmp/s/a.toml" | cut -d: -f1)
      col=$((${#key} + 4))
      for cmd in check render; do
        extra=()
        [ $cmd = render ] && extra=(-o "$tmp/r")
        run 2 "$cmd: render.$key = $file" -- "$swish" $cmd "$tmp/s/a.toml" "${extra[@]}"
        says "a.toml:$line:$col: render.$key: $tmp/s/$file: "
        case $file in
          missing/*) says ": no such file" ;;
          folder.png) says ": is a folder, not a file" ;;
        esac
        absent "$tmp/r"
      done
    done
    run 2 "--set render.$key to a missing file" -- "$swish" check "$basket" --set "render.$key=$tmp/gone"
    says "swish: --set render.$key=$tmp/gone: render.$key: $tmp/gone: no such file"
  done
  ;;

# Bodies that start inside what they hit: refused by check, simulate and
# render with the key's place and what would do; allowed where the contact
# is off or the scene says it means it.
starts)
  for pos in "[4,-2,0]" "[2,-0.9,2]" "[0,-1.29,0]" "[9,-50,9]"; do
    for cmd in check simulate render; do
      extra=()
      [ $cmd = render ] && extra=(-o "$tmp/r")
      [ $cmd = simulate ] && extra=(-q)
      run 2 "$cmd: a ball at $pos" -- "$swish" $cmd "$basket" "${extra[@]}" --set "throws.0.position_m=$pos"
      says "--set throws.0.position_m=$pos: throws.0.position_m: the ball starts"
      says "the ground at y = -1 m); its centre must be at least y = -0.7 m"
      absent "$tmp/r"
    done
  done
  { cat "$basket"; printf '[[throws]]\ntime_s = 0.5\nposition_m = [2.0, -3.0, 2.0]\n'; } >"$tmp/under.toml"
  run 2 "a ball under the ground in the file" -- "$swish" check "$tmp/under.toml"
  says "under.toml:$(grep -n 'position_m = \[2.0, -3.0' "$tmp/under.toml" | cut -d: -f1):14: throws.0.position_m: the ball starts under the ground"
  # The ground raised by a --set: the three balls and the net, each saying so.
  want_lines=5 run 2 "the thrower's balls under a raised ground" -- "$swish" check "$basket" --set world.ground_y_m=40
  says "thrower (its throw 1 of 3): the ball starts under the ground (its centre at y = 6 m, radius 0.3 m, the ground at y = 40 m by --set world.ground_y_m=40)"
  run 2 "the basket's knots under a raised ground" -- "$swish" check "$basket" --set world.ground_y_m=0 --set thrower.count=0
  says "net.origin_m: the net's lowest knots start"
  run 2 "two balls at once in one place" -- "$swish" check "$src/scenes/cloth.toml" --set "throws.0.position_m=[0,2,0]" \
    --set "throws.0.time_s=0" --set "throws.1.position_m=[0.1,2,0]" --set "throws.1.time_s=0"
  says "throws.1.position_m: the ball starts"
  run 0 "the ball contact off" -- "$swish" check "$basket" --probe 0 --set "throws.0.position_m=[4,-2,0]" --set effects.ball_ground=false
  run 0 "world.allow_start_overlaps" -- "$swish" check "$basket" --probe 0 --set "throws.0.position_m=[4,-2,0]" --set world.allow_start_overlaps=true
  run 0 "resting on the ground" -- "$swish" check "$basket" --probe 0 --set "throws.0.position_m=[4,-0.7,0]"
  ;;

# Nets from meshes and shapes, pins by selector, obstacles and shots: each
# bad one a located error in check, simulate and render, nothing written.
nets)
  printf '\x01\x02 not a mesh \xff\xfe' >"$tmp/garbage.obj"
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' >"$tmp/points.obj"
  printf 'v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n' >"$tmp/flat.obj"
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n' >"$tmp/fan.obj"
  printf 'v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nf 1 2 3 4\n' >"$tmp/square.obj"
  # mesh FILE [MORE...]: a scene whose net is that mesh, one throw.
  mesh() {
    local file=$1
    shift
    { printf '[net]\nshape = "mesh"\nmesh = "%s"\n' "$file"; printf '%s\n' "$@"
      printf '[[throws]]\nposition_m = [0.5, 2.0, 0.5]\nradius_m = 0.1\n'; } >"$tmp/mesh.toml"
  }
  for pair in "garbage.obj|holds no mesh: no vertices and no faces" "points.obj|the mesh has no faces" "flat.obj|has no area" \
    "fan.obj|non-manifold edge" "missing.obj|no such file"; do
    file=${pair%%|*}
    mesh "$tmp/$file"
    for cmd in check simulate render; do
      extra=()
      [ $cmd = render ] && extra=(-o "$tmp/r")
      [ $cmd = simulate ] && extra=(-q)
      run 2 "$cmd: a net from $file" -- "$swish" $cmd "$tmp/mesh.toml" "${extra[@]}"
      says "mesh.toml:3:8: net.mesh: $tmp/$file: "
      says "${pair#*|}"
      absent "$tmp/r"
    done
  done
  # Over the memory budget: refused from the file's size, before reading it.
  { cat "$tmp/square.obj"; for i in $(seq 2000); do echo "# a comment line of the mesh file, padding it out"; done; } \
    >"$tmp/big.obj"
  mesh "$tmp/big.obj"
  run 2 "a mesh past the memory budget" -- "$swish" check "$tmp/mesh.toml" --memory-budget 1M
  says "mesh.toml:3:8: net.mesh: $tmp/big.obj: reading this mesh needs about"
  # Selectors that take nothing, or knots the net lacks.
  mesh "$tmp/square.obj" '[[net.pin_boxes]]' 'min_m = [5.0, 5.0, 5.0]' 'max_m = [6.0, 6.0, 6.0]'
  run 2 "a pin box around nothing" -- "$swish" render "$tmp/mesh.toml" -o "$tmp/r"
  says "mesh.toml:5:9: net.pin_boxes.0.min_m: net.pin_boxes[0] selects no knots (the net's knots lie in x 0 to 1"
  absent "$tmp/r"
  mesh "$tmp/square.obj" 'pin_knots = [2, 40]'
  run 2 "a pinned knot past the net" -- "$swish" check "$tmp/mesh.toml"
  says "mesh.toml:4:13: net.pin_knots: knot 40: the net has knots 0 to 3"
  run 2 "a loop the mesh lacks" -- "$swish" check "$src/scenes/hoop.toml" --set 'net.pins=["loop_7"]'
  says "--set net.pins=[\"loop_7\"]: net.pins: this mesh has no \"loop_7\" (its open edges make 2 loops"
  run 2 "a cylinder of two knots around" -- "$swish" check "$basket" --set net.shape=\"cylinder\" --set 'net.points=[2,5]'
  says "net.points: a cylinder needs at least 3 knots around, got 2"
  # Shots that cannot be made.
  run 2 "a shot whose apex is below its target" -- "$swish" simulate "$src/scenes/hoop.toml" -q \
    --set 'throws.0.from_m=[-4,2,0]' --set 'throws.0.target_m=[0,3.05,0]' --set throws.0.apex_m=2.5
  says "--set throws.0.apex_m=2.5: throws.0.apex_m: apex_m 2.5 m is below the shot's target at y 3.05 m"
  # Obstacles of no size, or a plane with no normal.
  for pair in "obstacles.0.size_m=[1,0,1]|obstacles.0.size_m: must be positive" \
    "obstacles.0.radius_m=-1|obstacles.0.radius_m: must be positive" \
    "obstacles.0.normal=[0,0,0]|a plane's normal must not be zero"; do
    set_key=${pair%%|*}
    shape=box
    case $set_key in *radius*) shape=sphere ;; *normal*) shape=plane ;; esac
    run 2 "a $shape obstacle: $set_key" -- "$swish" render "$basket" -o "$tmp/r" --set obstacles.0.shape=\"$shape\" \
      --set 'obstacles.0.center_m=[9,0,9]' --set 'obstacles.0.point_m=[0,-1,0]' --set 'obstacles.0.size_m=[1,1,1]' \
      --set obstacles.0.radius_m=1 --set 'obstacles.0.normal=[0,1,0]' --set "$set_key"
    says "${pair#*|}"
    absent "$tmp/r"
  done
  # A ball or knot that starts inside an obstacle: a warning, and the run.
  run 0 "a ball inside a sphere obstacle" -- "$swish" check "$src/scenes/cloth.toml" --probe 0 \
    --set obstacles.0.shape=\"sphere\" --set 'obstacles.0.center_m=[0,2,0]' --set obstacles.0.radius_m=0.5 \
    --set 'throws.0.position_m=[0,2,0]' --set throws.0.time_s=0
  says "ball 0 starts at (0, 2, 0), its centre inside obstacles.0 (the contact pushes it out)"
  ;;

# kill -9 (and SIGSEGV, which no handler catches) of a command while its
# children work: ffmpeg and the variants' renders end with it, and nothing
# is left under a name: not the video, not compare's frames folder beside
# it, not a temporary folder or progress file ($TMPDIR is watched).
kills)
  export TMPDIR=$tmp/tmpdir
  mkdir -p "$TMPDIR"
  # children_of PID: its children's pids (ffmpeg, swish render, ...).
  children_of() { pgrep -P "$1" | tr '\n' ' '; }
  # killed_leaves_nothing SIG WAIT_FOR DESCRIPTION -- command...: starts it,
  # waits until a child whose command line matches WAIT_FOR runs, sends SIG,
  # then expects its children gone within 2 s and nothing new in $tmp/k or
  # $TMPDIR.
  killed_leaves_nothing() {
    local sig=$1 match=$2 what=$3
    shift 4
    rm -rf "$tmp/k" && mkdir -p "$tmp/k"
    "$@" >"$tmp/out" 2>"$tmp/err" &
    local pid=$! kids="" found=0
    for _ in $(seq 600); do
      for c in $(pgrep -P "$pid"); do
        { tr '\0' ' ' <"/proc/$c/cmdline"; } 2>/dev/null | grep -q -- "$match" && found=1
      done
      [ $found -eq 1 ] && break
      sleep 0.05
    done
    [ $found -eq 1 ] || { echo "FAIL: $what: no child matching $match ran"; fail=1; }
    sleep 0.3
    kids=$(children_of "$pid")
    kill -"$sig" "$pid"
    wait "$pid" 2>/dev/null
    local left=""
    for _ in $(seq 40); do
      left=""
      for k in $kids; do
        [ -d "/proc/$k" ] && ! grep -q '^State:.*Z' "/proc/$k/status" 2>/dev/null && left="$left $k"
      done
      [ -z "$left" ] && [ -z "$(ls -A "$tmp/k")" ] && [ -z "$(ls -A "$TMPDIR")" ] && break
      sleep 0.1
    done
    [ -z "$left" ] || { echo "FAIL: $what: children left running:$left"; ps -o pid,args -p "${left# }"; fail=1; }
    [ -z "$(ls -A "$tmp/k")" ] || { echo "FAIL: $what: left in the output folder: $(ls -A "$tmp/k")"; fail=1; }
    [ -z "$(ls -A "$TMPDIR")" ] || { echo "FAIL: $what: left in \$TMPDIR: $(ls -A "$TMPDIR")"; fail=1; }
    rm -rf "${TMPDIR:?}"/* "${TMPDIR:?}"/.[!.]* 2>/dev/null
    echo "ok: $what: SIG$sig leaves no child and no file"
  }
  long=(--seconds 30 --size 640x360)
  killed_leaves_nothing KILL ffmpeg "render --video while ffmpeg encodes" -- "$swish" render "$basket" "${long[@]}" --video "$tmp/k/v.mp4" -q
  killed_leaves_nothing SEGV ffmpeg "render --video, a crash" -- "$swish" render "$basket" "${long[@]}" --video "$tmp/k/v.webm" -q
  killed_leaves_nothing KILL " render " "compare while the variants render" -- "$swish" compare "$basket" --vary thrower.seed=1,2 "${long[@]}" -o "$tmp/k/c.mp4" -q
  killed_leaves_nothing KILL "filter_complex" "compare --gif while ffmpeg tiles" -- "$swish" compare "$basket" --vary thrower.seed=1,2,3,4 --seconds 3 --size 320x180 -o "$tmp/k/c.mp4" --gif "$tmp/k/c.gif" -q
  killed_leaves_nothing SEGV " render " "compare to a GIF, a crash" -- "$swish" compare "$basket" --vary net.structural.damper_n_s_m=40,60 "${long[@]}" -o "$tmp/k/c.gif" -q
  unset TMPDIR
  ;;

# The command line itself.
cli)
  for pair in "rendr|render" "simulat|simulate" "chek|check" "snapshots|snapshot"; do
    run 2 "swish ${pair%%|*}" -- "$swish" "${pair%%|*}" "$basket"
    says "unknown subcommand \"${pair%%|*}\"; did you mean \"${pair#*|}\"?"
  done
  run 2 "swish frobnicate" -- "$swish" frobnicate
  says "unknown subcommand \"frobnicate\""
  for pair in "render|--sise|--size" "simulate|--secnds|--seconds" "check|--prob|--probe"; do
    IFS='|' read -r cmd opt near <<<"$pair"
    out=()
    [ "$cmd" = render ] && out=(-o "$tmp/r")
    run 2 "$cmd $opt" -- "$swish" "$cmd" "$basket" "${out[@]}" "$opt" 1
    says "did you mean $near?"
  done
  run 2 "--fps 0" -- "$swish" render "$basket" -o "$tmp/r" --fps 0
  absent "$tmp/r"
  ;;

*)
  echo "unknown class $class"; exit 2 ;;
esac
exit $fail
