#!/usr/bin/env bash
# The command line as a script sees it: exit codes, messages, files.
set -u
swish=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect() {  # expect CODE DESCRIPTION -- command...
  local want=$1 what=$2
  shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"; cat "$tmp/err"; fail=1
  else
    echo "ok: $what (exit $got)"
  fi
}
interrupt() {  # interrupt COMMAND...: runs it, sends Ctrl-C after 2 s, sets $rc
  "$@" >"$tmp/out" 2>"$tmp/err" &
  local pid=$!
  sleep 2
  kill -INT $pid
  wait $pid
  rc=$?
}
contains() {  # contains FILE TEXT
  grep -qF -- "$2" "$tmp/$1" || { echo "FAIL: $1 lacks: $2"; cat "$tmp/$1"; fail=1; }
}

expect 0 "help" -- "$swish" --help
contains out "simulate"
expect 0 "check the basket" -- "$swish" check "$src/scenes/basket.toml"
contains out "604 (92 pinned"
contains out "explicit_euler"
# local_global: check gives its convergence and how far the settling net
# strays from a converged solve, and warns where that is more than a tenth of
# its motion (the peer net at 1/60 s with 3 or 10 iterations), not where the
# iterations are enough (the basket at its 1 ms; the peer net with 60).
expect 0 "check local_global, enough iterations" -- "$swish" check "$src/scenes/basket.toml" --probe 0 --set simulation.integrator=local_global
contains out "local_global      any dt   <- this scene"
contains out "iterations  10 a step"
contains out "the net settling from rest, 0.2 s without balls: knots"
grep -q "too few to converge" "$tmp/err" && { echo "FAIL: warned with enough iterations"; cat "$tmp/err"; fail=1; }
for its in 3 10; do
  expect 0 "check local_global, $its iterations at 1/60 s" -- "$swish" check "$src/scenes/peer_net.toml" --probe 0 --set simulation.integrator=local_global --set simulation.dt_s=0.016666666666666666 --set simulation.iterations=$its
  contains err "warning: local_global's $its iterations at dt 0.01667 s are too few to converge: settling from rest, the net strays up to"
  contains err "raise simulation.iterations or lower simulation.dt_s"
done
expect 0 "check local_global, 60 iterations at 1/60 s" -- "$swish" check "$src/scenes/peer_net.toml" --probe 0 --set simulation.integrator=local_global --set simulation.dt_s=0.016666666666666666 --set simulation.iterations=60
grep -q "too few to converge" "$tmp/err" && { echo "FAIL: warned with 60 iterations"; cat "$tmp/err"; fail=1; }
expect 0 "simulate the basket briefly" -- "$swish" simulate "$src/scenes/basket.toml" --seconds 0.2 -q
contains out "hash"
contains out "simulated   0.200 s in 200 steps"

# The CSV is written whole, and only on success.
expect 0 "simulate with a CSV" -- "$swish" simulate "$src/scenes/basket.toml" --seconds 0.1 -q --csv "$tmp/t.csv" --trace ball:0 --trace particle:3
[ "$(head -1 "$tmp/t.csv")" = "t_s,ball0_x_m,ball0_y_m,ball0_z_m,ball0_vx_m_s,ball0_vy_m_s,ball0_vz_m_s,ball0_wx_rad_s,ball0_wy_rad_s,ball0_wz_rad_s,ball0_qw,ball0_qx,ball0_qy,ball0_qz,particle3_x_m,particle3_y_m,particle3_z_m,particle3_vx_m_s,particle3_vy_m_s,particle3_vz_m_s" ] || { echo "FAIL: CSV header"; fail=1; }
[ "$(wc -l < "$tmp/t.csv")" -eq 12 ] || { echo "FAIL: CSV rows"; fail=1; }
cp "$tmp/t.csv" "$tmp/good.csv"
expect 1 "an unstable run exits 1" -- "$swish" simulate "$src/scenes/basket.toml" --set net.structural.damper_n_s_m=150 -q --csv "$tmp/t.csv" --trace ball:0
contains err "Likely cause: explicit_euler"
cmp -s "$tmp/t.csv" "$tmp/good.csv" || { echo "FAIL: a failed run replaced the CSV"; fail=1; }
[ ! -e "$tmp/t.csv.part" ] || { echo "FAIL: a partial CSV was left"; fail=1; }

# Bad input: exit 2, one clear line, nothing written.
printf '[simulation]\ndt_s = -0.001\n' > "$tmp/bad.toml"
expect 2 "negative dt" -- "$swish" simulate "$tmp/bad.toml" --csv "$tmp/bad.csv" --trace particle:0
contains err "bad.toml:2:8: simulation.dt_s: must be positive"
[ ! -e "$tmp/bad.csv" ] || { echo "FAIL: bad input produced a CSV"; fail=1; }
expect 2 "missing scene" -- "$swish" check "$tmp/none.toml"
contains err "cannot open the scene file"
expect 2 "unknown --set key" -- "$swish" check "$src/scenes/basket.toml" --set net.stifness=1
contains err "--set net.stifness=1: unknown key"
expect 2 "unknown option" -- "$swish" simulate "$src/scenes/basket.toml" --bogus
expect 2 "no subcommand" -- "$swish"
expect 2 "bad trace" -- "$swish" simulate "$src/scenes/basket.toml" --csv "$tmp/x.csv" --trace ball:99
# Rendering: whole frames, a refused folder, clear asset errors, video, Ctrl-C.
basket="$src/scenes/basket.toml"
expect 0 "render 7 small frames" -- "$swish" render "$basket" -o "$tmp/frames" --seconds 0.2 --size 64x36 -q
[ "$(ls "$tmp/frames" | grep -c '^frame_0000[0-6].png$')" -eq 7 ] || { echo "FAIL: expected frame_00000..6"; ls "$tmp/frames"; fail=1; }
[ -z "$(ls "$tmp/frames" | grep -v '^frame_.*png$')" ] || { echo "FAIL: stray files in the frames folder"; fail=1; }
expect 2 "refuse a non-empty folder" -- "$swish" render "$basket" -o "$tmp/frames" --seconds 0.1 --size 64x36 -q
contains err "not empty (use --force"
expect 0 "--force writes into it" -- "$swish" render "$basket" -o "$tmp/frames" --seconds 0.1 --size 64x36 -q --force
expect 2 "a missing asset names the file and the key" -- "$swish" render "$basket" -o "$tmp/f2" --size 64x36 --set render.ball_mesh=nope.obj
contains err "render.ball_mesh"
contains err "nope.obj"
[ ! -e "$tmp/f2" ] || { echo "FAIL: bad input created the output folder"; fail=1; }
expect 2 "bad size" -- "$swish" render "$basket" -o "$tmp/f3" --size 64by36
contains err "expected WIDTHxHEIGHT"
expect 2 "bad frame range" -- "$swish" render "$basket" -o "$tmp/f3" --seconds 0.1 --frames 2:99
expect 0 "render a video" -- "$swish" render "$basket" -o "$tmp/fv" --seconds 0.2 --size 66x38 -q --video "$tmp/v.mp4"
n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height,pix_fmt -of csv=p=0 "$tmp/v.mp4")
[ "$n" = "66,38,yuv420p,7" ] || { echo "FAIL: video stream is '$n', expected 66,38,yuv420p,7"; fail=1; }
expect 2 "--video without ffmpeg is a clear error before any work" -- env PATH=/nonexistent "$swish" render "$basket" -o "$tmp/fnf" --size 64x36 --video "$tmp/nf.mp4"
contains err "needs the ffmpeg program"
[ ! -e "$tmp/fnf" ] || { echo "FAIL: the output folder was made before the ffmpeg check"; fail=1; }
expect 1 "an unstable render stops at the last good state" -- "$swish" render "$basket" -o "$tmp/fu" --size 64x36 -q --set net.structural.damper_n_s_m=150
contains err "up to the last good state"
contains err "Likely cause"
[ -z "$(ls "$tmp/fu" | grep part)" ] || { echo "FAIL: half frames left"; fail=1; }
# The run's summary, for scripts: how it ended and what it cost.
expect 0 "render with a summary" -- "$swish" render "$basket" -o "$tmp/fs" --seconds 0.1 --size 64x36 -q --summary "$tmp/s.json"
contains s.json '"status": "ok"'
contains s.json '"frames_written": 4'
contains s.json '"steps": 100'
expect 1 "an unstable render's summary says so" -- "$swish" render "$basket" -o "$tmp/fsu" --size 64x36 -q --set net.structural.damper_n_s_m=150 --summary "$tmp/su.json"
contains su.json '"status": "unstable"'
contains su.json 'Likely cause'
# swish compare: bad --vary input is a clear error before any work (exit 2,
# nothing written); the comparison itself is tests/cli/compare_end_to_end_test.cpp.
for bad in "net.structural.dampr_n_s_m=1,2|unknown key \"dampr_n_s_m\"" \
           "net.structural.damper_n_s_m=abc,2|the value abc: net.structural.damper_n_s_m: expected a number" \
           "net.structural.damper_n_s_m=|no values to vary over" \
           "net.structural.damper_n_s_m=1,,2|an empty value" \
           "simulation.integrator=rk4,rk5|\"rk5\" is not one of" \
           "net.structural.damper_n_s_m|expected key.path=value1,value2"; do
  expect 2 "compare --vary ${bad%%|*}" -- "$swish" compare "$basket" --vary "${bad%%|*}" -o "$tmp/c.mp4" --keep-frames "$tmp/ck"
  contains err "--vary ${bad%%|*}: "
  contains err "${bad#*|}"
  [ ! -e "$tmp/c.mp4" ] && [ ! -e "$tmp/ck" ] || { echo "FAIL: bad --vary wrote output"; fail=1; }
done
expect 2 "compare needs a --vary" -- "$swish" compare "$basket" -o "$tmp/c.mp4"
expect 2 "compare --plan needs --keep-frames" -- "$swish" compare "$basket" --vary thrower.seed=1,2 -o "$tmp/c.mp4" --plan
expect 2 "compare --assemble needs variant folders" -- "$swish" compare --assemble "$tmp" -o "$tmp/c.mp4"
contains err "no summary.json"
# Ctrl-C stops every variant, writes no video and leaves no temporary folder.
mkdir -p "$tmp/ci"
interrupt "$swish" compare "$basket" --vary thrower.seed=1,2,3 --seconds 30 --size 320x180 -o "$tmp/ci/c.mp4"
[ $rc -eq 130 ] || { echo "FAIL: compare Ctrl-C exit $rc, expected 130"; cat "$tmp/err"; fail=1; }
contains err "interrupted; no video written"
[ -z "$(ls -A "$tmp/ci")" ] || { echo "FAIL: an interrupted compare left files"; ls -A "$tmp/ci"; fail=1; }
sleep 0.5
! pgrep -f "render $basket --set thrower.seed" >/dev/null || { echo "FAIL: variants still running after Ctrl-C"; fail=1; }
echo "ok: compare Ctrl-C"
expect 0 "compare makes the video's folder" -- "$swish" compare "$basket" --vary simulation.integrator=rk4 --vary thrower.seed=1,2 --seconds 0.1 --size 64x36 -q -o "$tmp/cn/sub/c.mp4"
contains out "| RK4, seed 2 | stable |"
[ -s "$tmp/cn/sub/c.mp4" ] && [ -s "$tmp/cn/sub/c.csv" ] && [ -s "$tmp/cn/sub/c.md" ] || { echo "FAIL: compare's outputs"; ls -R "$tmp/cn"; fail=1; }
[ "$(ls -A "$tmp/cn/sub" | wc -l)" -eq 3 ] || { echo "FAIL: compare left more than its three files"; ls -A "$tmp/cn/sub"; fail=1; }
expect 2 "compare -o a folder" -- "$swish" compare "$basket" --vary thrower.seed=1,2 -o "$tmp/cn"
contains err "is a folder"
expect 0 "compare --help" -- "$swish" compare --help
contains out "--vary"
contains out "--assemble"

interrupt "$swish" render "$basket" -o "$tmp/fi" --seconds 30 --size 320x180 -q
[ $rc -eq 130 ] || { echo "FAIL: Ctrl-C exit $rc, expected 130"; cat "$tmp/err"; fail=1; }
contains err "interrupted; wrote"
[ -z "$(ls "$tmp/fi" | grep part)" ] || { echo "FAIL: Ctrl-C left half frames"; fail=1; }
echo "ok: Ctrl-C after $(ls "$tmp/fi" | wc -l) whole frames"
exit $fail
