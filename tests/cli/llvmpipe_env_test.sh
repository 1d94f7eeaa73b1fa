#!/usr/bin/env bash
# llvmpipe's settings from the environment: Mesa 22.3's on-disk shader
# cache does not key on LP_NATIVE_VECTOR_WIDTH, so shaders cached at the
# default width and loaded at another corrupted the heap ("double free or
# corruption"); swish gives such a run a cache folder of its own. Widths
# llvmpipe cannot draw at are refused before any work, exit 2. Every run
# here starts from a shader cache primed at the default width, OSMesa and
# EGL, with Mesa's cache in XDG_CACHE_HOME or in a MESA_SHADER_CACHE_DIR
# the user gave.
#
#   llvmpipe_env_test.sh SWISH SOURCE_DIR
set -uo pipefail
swish=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
bad() { echo "FAIL: $*"; failed=1; }
scene=$src/scenes/basket.toml
export XDG_CACHE_HOME=$tmp/cache
unset MESA_SHADER_CACHE_DIR MESA_SHADER_CACHE_DISABLE LP_NATIVE_VECTOR_WIDTH GALLIVM_PERF
# render NAME ARGS...: one frame of the basket into $tmp/NAME, exit code in $rc.
render() {
  local name=$1
  shift
  timeout 120 "$swish" render "$scene" --frames 0,20 --size 320x180 -q -o "$tmp/$name" "$@" >"$tmp/$name.log" 2>&1
  rc=$?
}

for gl in osmesa egl; do
  render "prime-$gl" --gl "$gl"
  [ "$rc" -eq 0 ] || { bad "the default width ($gl): exit $rc"; cat "$tmp/prime-$gl.log"; }
  for setting in LP_NATIVE_VECTOR_WIDTH=128 LP_NATIVE_VECTOR_WIDTH=0x80 LP_NATIVE_VECTOR_WIDTH=256 \
                 GALLIVM_PERF=no_filter_hacks "LP_NATIVE_VECTOR_WIDTH=128 GALLIVM_PERF=no_quad_lod"; do
    for pass in cold warm; do
      name="$gl-${setting//[ =]/_}-$pass"
      # shellcheck disable=SC2086
      env $setting timeout 120 "$swish" render "$scene" --frames 0,20 --size 320x180 -q -o "$tmp/$name" --gl "$gl" \
        >"$tmp/$name.log" 2>&1
      rc=$?
      [ "$rc" -eq 0 ] || { bad "$gl, $setting ($pass cache): exit $rc"; tail -3 "$tmp/$name.log"; continue; }
      for f in frame_00000.png frame_00020.png; do
        ffprobe -v error "$tmp/$name/$f" >/dev/null 2>&1 || bad "$gl, $setting: $f is not a PNG"
      done
    done
    echo "ok: $gl, $setting, from a cache primed at the default width"
  done
done
grep -q "128 bits" "$tmp/osmesa-LP_NATIVE_VECTOR_WIDTH_128-cold.log" || bad "the 128-bit run did not draw at 128 bits"
[ -d "$XDG_CACHE_HOME/mesa_shader_cache/swish-LP_NATIVE_VECTOR_WIDTH=128" ] || bad "no cache folder of its own for 128 bits"

# A cache folder the user chose: the setting's folder is made inside it.
mkdir -p "$tmp/mine"
MESA_SHADER_CACHE_DIR=$tmp/mine render mine-default
MESA_SHADER_CACHE_DIR=$tmp/mine LP_NATIVE_VECTOR_WIDTH=128 render mine-128
[ "$rc" -eq 0 ] || { bad "MESA_SHADER_CACHE_DIR and 128 bits: exit $rc"; cat "$tmp/mine-128.log"; }
[ -d "$tmp/mine/swish-LP_NATIVE_VECTOR_WIDTH=128" ] || bad "no 128-bit folder in MESA_SHADER_CACHE_DIR"
# The cache turned off: left off.
MESA_SHADER_CACHE_DISABLE=true LP_NATIVE_VECTOR_WIDTH=128 render off-128
[ "$rc" -eq 0 ] || bad "MESA_SHADER_CACHE_DISABLE and 128 bits: exit $rc"
echo "ok: MESA_SHADER_CACHE_DIR and MESA_SHADER_CACHE_DISABLE"

# Widths that crash llvmpipe: refused, nothing written, in every command that draws.
for w in 32 64 100 512 1024 0 -5 0x200; do
  LP_NATIVE_VECTOR_WIDTH=$w render "w$w"
  [ "$rc" -eq 2 ] || { bad "LP_NATIVE_VECTOR_WIDTH=$w: exit $rc, expected 2"; cat "$tmp/w$w.log"; }
  grep -qF "swish: LP_NATIVE_VECTOR_WIDTH=$w: llvmpipe draws at 128 or 256 bits only" "$tmp/w$w.log" ||
    { bad "LP_NATIVE_VECTOR_WIDTH=$w: $(cat "$tmp/w$w.log")"; }
  [ ! -e "$tmp/w$w" ] || bad "LP_NATIVE_VECTOR_WIDTH=$w: the output folder was made"
done
LP_NATIVE_VECTOR_WIDTH=512 timeout 60 "$swish" snapshot "$scene" --baseline "$tmp/b" --update >"$tmp/s.log" 2>&1
[ $? -eq 2 ] && [ ! -e "$tmp/b" ] || { bad "snapshot at 512 bits"; cat "$tmp/s.log"; }
LP_NATIVE_VECTOR_WIDTH=64 timeout 60 "$swish" compare "$scene" --vary thrower.seed=1,2 -o "$tmp/c.mp4" >"$tmp/c.log" 2>&1
[ $? -eq 2 ] && [ ! -e "$tmp/c.mp4" ] || { bad "compare at 64 bits"; cat "$tmp/c.log"; }
# Text that is no number is ignored, as Mesa ignores it.
LP_NATIVE_VECTOR_WIDTH=wide render text
[ "$rc" -eq 0 ] || bad "LP_NATIVE_VECTOR_WIDTH=wide: exit $rc"
echo "ok: widths llvmpipe cannot draw at are refused"
exit $failed
