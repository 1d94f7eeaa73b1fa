#!/usr/bin/env bash
# --gl auto where OSMesa is gone (as from Mesa 25.1 on): with the OSMesa
# library made unavailable (SWISH_OSMESA_LIBRARY names one that does not
# exist), auto renders on EGL and says why, --gl osmesa fails with a clear
# message, and the frames are the same bytes as OSMesa's. The binary does not
# link OSMesa at all.
#
#   gl_auto_test.sh SWISH SOURCE_DIR
set -uo pipefail
swish=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
scene=$src/scenes/hammock.toml
run() { "$swish" render "$scene" --seconds 0.5 --fps 10 --size 96x54 -q "$@"; }

if ldd "$swish" | grep -qi osmesa; then fail "swish links OSMesa: $(ldd "$swish" | grep -i osmesa)"; fi

run -o "$tmp/default" >"$tmp/default.log" 2>&1 || { cat "$tmp/default.log"; fail "render with the default --gl"; }
grep -q "^gl  *osmesa: " "$tmp/default.log" || { cat "$tmp/default.log"; fail "the default (auto) did not take OSMesa where it is installed"; }
run -o "$tmp/egl" --gl egl >"$tmp/egl.log" 2>&1 || { cat "$tmp/egl.log"; fail "render --gl egl"; }
grep -q "^gl  *egl: " "$tmp/egl.log" || { cat "$tmp/egl.log"; fail "--gl egl does not say egl"; }

export SWISH_OSMESA_LIBRARY=libswish-no-such-osmesa.so.8
run -o "$tmp/auto" --gl auto >"$tmp/auto.log" 2>&1 || { cat "$tmp/auto.log"; fail "render --gl auto without OSMesa"; }
grep -q "^gl  *egl: .*(auto: OSMesa is not available (libswish-no-such-osmesa.so.8" "$tmp/auto.log" ||
  { cat "$tmp/auto.log"; fail "auto without OSMesa does not say it fell back to EGL and why"; }
run -o "$tmp/osmesa" --gl osmesa >"$tmp/osmesa.log" 2>&1
rc=$?
[ "$rc" -eq 3 ] || { cat "$tmp/osmesa.log"; fail "--gl osmesa without OSMesa: exit $rc, not 3"; }
grep -q "OSMesa is not available .*apt install libosmesa6, or use --gl auto or egl" "$tmp/osmesa.log" ||
  { cat "$tmp/osmesa.log"; fail "--gl osmesa without OSMesa does not say what is missing"; }
[ ! -e "$tmp/osmesa/frame_00000.png" ] || fail "--gl osmesa without OSMesa wrote frames"
unset SWISH_OSMESA_LIBRARY

n=0
for f in "$tmp"/default/frame_*.png; do
  b=$(basename "$f")
  cmp -s "$f" "$tmp/auto/$b" || fail "$b: EGL (auto without OSMesa) differs from OSMesa"
  cmp -s "$f" "$tmp/egl/$b" || fail "$b: --gl egl differs from OSMesa"
  n=$((n + 1))
done
[ "$n" -eq 6 ] || fail "expected 6 frames, found $n"
echo "gl auto: OSMesa by default, EGL without it, $n frames identical"
