#!/usr/bin/env bash
# cpack -G DEB from the build: a .deb that names the Debian packages swish
# needs (the libraries it links, found by dpkg-shlibdeps, and the programs
# it runs), whose files, unpacked anywhere, are a working swish: the binary
# finds its data beside itself. Prints the package's size.
#
#   deb_test.sh CPACK BUILD
set -uo pipefail
cpack=$1 build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$cpack" -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/pkg" >"$tmp/cpack.log" 2>&1 ||
  { cat "$tmp/cpack.log"; fail "cpack -G DEB"; }
debs=("$tmp"/pkg/swish_*.deb)
deb=${debs[0]}
[ -f "$deb" ] || deb=""
[ -n "$deb" ] || { cat "$tmp/cpack.log"; fail "no swish_*.deb"; }
depends=$(dpkg-deb -f "$deb" Depends)
for p in ffmpeg parallel gnuplot libegl1 libegl-mesa0 libgl1-mesa-dri libassimp5 libmeshoptimizer2d libpng16-16 libcholmod3 libstdc++6; do
  [[ ",$depends," == *"$p"* ]] || fail "Depends lacks $p: $depends"
done
# OSMesa is loaded at run time: recommended, not a dependency.
[[ "$depends" != *libosmesa* ]] || fail "Depends names OSMesa, which swish loads only when it is there: $depends"
[ "$(dpkg-deb -f "$deb" Recommends)" = libosmesa6 ] || fail "Recommends is not libosmesa6"
files=$(dpkg-deb -c "$deb")
grep -q "\./usr/bin/swish$" <<<"$files" || fail "no /usr/bin/swish in the package"
grep -q "\./usr/share/swish/assets/ball.obj$" <<<"$files" || fail "no assets in the package"
grep -q "\./usr/share/doc/swish/LICENSE$" <<<"$files" || fail "no LICENSE in the package"
grep -q "\./usr/share/cmake/swish/swishConfig.cmake$" <<<"$files" || fail "no CMake package (find_package(swish)) in the package"
dpkg-deb -x "$deb" "$tmp/root"
"$tmp/root/usr/bin/swish" check "$tmp/root/usr/share/swish/scenes/hammock.toml" --probe 0 >"$tmp/check.log" 2>&1 ||
  { cat "$tmp/check.log"; fail "the unpacked binary's check"; }
grep -q "data folder $tmp/root/usr/share/swish (beside the binary)" "$tmp/check.log" ||
  { cat "$tmp/check.log"; fail "the unpacked binary does not find its data beside itself"; }
(cd "$tmp" && "$tmp/root/usr/bin/swish" render "$tmp/root/usr/share/swish/scenes/hammock.toml" -o frames \
  --seconds 0.05 --size 64x36 >/dev/null 2>"$tmp/err.log") || { cat "$tmp/err.log"; fail "the unpacked binary's render"; }
[ -s "$tmp/frames/frame_00001.png" ] || fail "no frames from the unpacked binary"
echo "deb: $(basename "$deb"), $(stat -c %s "$deb") bytes; Depends: $depends"
