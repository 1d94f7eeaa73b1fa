#!/usr/bin/env bash
# cmake --install into a temporary prefix, then the installed swish used as
# a user would: an installed example rendered from another folder, the
# prefix moved and used again, SWISH_DATA_DIR pointing elsewhere (a clear
# error, exit 3, nothing written) and at a copy of the data.
#
#   install_test.sh CMAKE BUILD
set -uo pipefail
cmake=$1 build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$cmake" --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "cmake --install"; }
for f in bin/swish share/swish/assets/ball.obj share/swish/assets/ball.png share/swish/assets/cylinder.obj \
  share/swish/assets/ground.png share/swish/scenes/basket.toml share/swish/scenes/hard/pile.toml \
  share/doc/swish/README.md share/doc/swish/LICENSE share/man/man1/swish.1 share/cmake/swish/swishConfig.cmake \
  share/cmake/swish/swishConfigVersion.cmake share/cmake/swish/SwishSnapshot.cmake; do
  [ -f "$tmp/prefix/$f" ] || fail "not installed: $f"
done
grep -q "Apache License" "$tmp/prefix/share/doc/swish/LICENSE" || fail "LICENSE is not Apache-2.0"

# swish(1) is made from the options --help shows: every subcommand and every
# long option of each is in it.
man="$tmp/prefix/share/man/man1/swish.1"
head -1 "$man" | grep -q '^\.TH SWISH 1 ' || fail "swish.1 does not start with .TH SWISH 1"
text=$(sed 's/\\-/-/g' "$man")
for sub in check simulate render snapshot accuracy compare; do
  grep -q "^\.SS $sub$" <<<"$text" || fail "swish.1 has no section for $sub"
  for opt in $("$tmp/prefix/bin/swish" "$sub" --help | grep -oE -- '--[a-z][a-z-]*' | sort -u); do
    [ "$opt" = --help ] && continue
    grep -q -- "$opt" <<<"$text" || fail "swish.1 lacks $sub's $opt"
  done
done

# From a folder that is neither the prefix nor the source tree.
mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere" || fail "cd $tmp/elsewhere"
render() {  # render BIN SCENE OUT [env...]
  local bin=$1 scene=$2 out=$3
  shift 3
  env "$@" "$bin" render "$scene" -o "$out" --seconds 0.1 --size 64x36 >"$tmp/out.log" 2>"$tmp/err.log"
}
render "$tmp/prefix/bin/swish" "$tmp/prefix/share/swish/scenes/basket.toml" frames ||
  { cat "$tmp/err.log"; fail "the installed basket does not render"; }
[ -s frames/frame_00003.png ] || fail "no frames from the installed binary"
head -c 8 frames/frame_00000.png | od -An -c | grep -q "P   N   G" || fail "frame_00000.png is not a PNG"

# The prefix moved: the binary finds its data beside itself, not where it was installed.
mv "$tmp/prefix" "$tmp/moved"
render "$tmp/moved/bin/swish" "$tmp/moved/share/swish/scenes/goal_net.toml" moved ||
  { cat "$tmp/err.log"; fail "a moved install does not render"; }

"$tmp/moved/bin/swish" check "$tmp/moved/share/swish/scenes/basket.toml" --probe 0 >"$tmp/check.log" 2>&1 ||
  fail "check on the moved install"
grep -q "^assets .*data folder $tmp/moved/share/swish (beside the binary)" "$tmp/check.log" ||
  { cat "$tmp/check.log"; fail "the moved binary does not take its data from beside itself"; }

# SWISH_DATA_DIR wins, and a wrong one says so: exit 3, naming it, nothing written.
render "$tmp/moved/bin/swish" "$tmp/moved/share/swish/scenes/basket.toml" wrong SWISH_DATA_DIR="$tmp/nowhere"
rc=$?
[ $rc -eq 3 ] || fail "SWISH_DATA_DIR=nowhere: exit $rc, expected 3"
grep -q "SWISH_DATA_DIR=$tmp/nowhere" "$tmp/err.log" || { cat "$tmp/err.log"; fail "the message does not name SWISH_DATA_DIR"; }
grep -q "ball.obj" "$tmp/err.log" || fail "the message does not name the missing file"
[ ! -e wrong ] || fail "a failed run left its output folder"
cp -r "$tmp/moved/share/swish" "$tmp/data copy"
render "$tmp/moved/bin/swish" "$tmp/moved/share/swish/scenes/basket.toml" copy SWISH_DATA_DIR="$tmp/data copy" ||
  { cat "$tmp/err.log"; fail "SWISH_DATA_DIR with a copy of the data does not render"; }
SWISH_DATA_DIR="$tmp/data copy" "$tmp/moved/bin/swish" check "$tmp/moved/share/swish/scenes/basket.toml" --probe 0 \
  >"$tmp/check.log" 2>&1 || fail "check with SWISH_DATA_DIR"
grep -q "data folder $tmp/data copy (SWISH_DATA_DIR=" "$tmp/check.log" || { cat "$tmp/check.log"; fail "check does not show SWISH_DATA_DIR's folder"; }
echo "install: ok"
