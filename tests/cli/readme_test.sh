#!/usr/bin/env bash
# The README's commands, run as a user would type them: every ```sh block, in
# order, in a fresh folder where build/swish is this build and scenes/ the
# project's. Each block must exit 0 (its last command) and write what its -o
# and --video name. Three changes keep it short and inside this build, said
# here so the test is not mistaken for the README:
#   - "tools/setup.sh && " is dropped (this build is set up; CI runs it);
#   - the block that runs ctest is skipped (it is the suite this test is in);
#   - every render and compare of a scene simulates 0.2 s
#     (--set simulation.duration_s=0.2 after the scene), not the scene's 6 s;
#   - the install block installs from this build into a temporary prefix
#     (not ~/.local), the package block packs this build into a temporary
#     folder, and the installed binary must then render an installed scene.
# A ```text block that holds "$ command" lines is a transcript: its commands
# run in order in one shell, and each one's output must be the lines after
# it (spaces and line breaks aside: the README wraps them). Other ```text
# blocks (a diagram) are not commands.
#
#   tests/cli/readme_test.sh SWISH SOURCE_DIR [PAGE]
# PAGE (default README.md) is another page of the docs whose commands run so
# (docs/nets.md).
set -u
swish=$1
src=$2
page=$src/${3:-README.md}
real_build=$(cd "$(dirname "$swish")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/build"
ln -s "$swish" "$tmp/build/swish"
ln -s "$src/scenes" "$tmp/scenes"
ln -s "$src/assets" "$tmp/assets"

# The blocks, one script each (bash reads their continuation lines).
awk -v dir="$tmp" '
  /^```sh[ \t]*$/ { n++; f = dir "/block" sprintf("%02d", n) ".sh"; inside = 1; next }
  /^```/ { inside = 0; next }
  inside { print > f }
' "$page"

fail=0 ran=0
for block in "$tmp"/block*.sh; do
  [ -e "$block" ] || { echo "FAIL: no sh blocks in $page"; exit 1; }
  name=$(basename "$block" .sh)
  if grep -q "ctest" "$block"; then
    echo "skip: $name runs the test suite itself"
    continue
  fi
  sed -i -e 's#tools/setup\.sh && ##' \
    -e 's#\(build/swish \(render\|compare\) [^ ]*\.toml\)#\1 --set simulation.duration_s=0.2#' \
    -e "s#cmake --install build --prefix ~/.local#cmake --install '$real_build' --prefix '$tmp/prefix'#" \
    -e "s#(cd build \&\& cpack -G DEB)#(cd '$real_build' \&\& cpack -G DEB -B '$tmp/pkg')#" "$block"
  echo "== $name"
  sed 's/^/   /' "$block"
  # A block's status is its last command's: within one, a command may fail
  # as the README says it does (GNU parallel counting an unstable variant).
  if ! (cd "$tmp" && bash "$block") >"$tmp/$name.out" 2>&1; then
    echo "FAIL: $name exited non-zero"
    sed 's/^/   /' "$tmp/$name.out" | tail -20
    fail=1
    continue
  fi
  # What each command's -o or --video names must exist, a file with
  # something in it or a folder.
  for out in $(tr '\n' ' ' <"$block" | grep -oE -- '(-o|--video) [^ ]+' | sed 's/^[^ ]* //'); do
    if [ -s "$tmp/$out" ] || [ -d "$tmp/$out" ]; then
      echo "ok: $name wrote $out"
    else
      echo "FAIL: $name did not write $out"
      fail=1
    fi
  done
  ran=$((ran + 1))
done
# The install block's binary renders an installed scene from elsewhere.
if [ -x "$tmp/prefix/bin/swish" ]; then
  if (cd "$tmp" && "$tmp/prefix/bin/swish" render "$tmp/prefix/share/swish/scenes/basket.toml" -o installed \
    --seconds 0.1 --size 64x36 >/dev/null 2>&1) && [ -s "$tmp/installed/frame_00000.png" ]; then
    echo "ok: the installed swish renders"
  else
    echo "FAIL: the installed swish does not render"
    fail=1
  fi
fi
# The transcripts.
if ! python3 - "$page" "$tmp" <<'PY'; then
import re, subprocess, sys
readme, tmp = sys.argv[1], sys.argv[2]
blocks = re.findall(r"^```text\n(.*?)^```", open(readme).read(), re.S | re.M)
bad = 0
for n, block in enumerate(blocks):
    steps = []  # (command, expected output)
    for line in block.splitlines():
        if line.startswith("$ "):
            steps.append([line[2:], []])
        elif steps:
            steps[-1][1].append(line)
    if not steps:
        continue
    script = "".join(f"{c} 2>&1; rc=$?; printf '\\n@@step@@\\n'; (exit $rc)\n" for c, _ in steps)
    out = subprocess.run(["bash", "-c", script], cwd=tmp, capture_output=True, text=True).stdout
    got = out.split("\n@@step@@\n")
    for (cmd, want), have in zip(steps, got):
        norm = lambda t: " ".join(t.split())
        if norm(have) != norm("\n".join(want)):
            print(f"FAIL: transcript {n}: $ {cmd}\n  README: {norm(chr(10).join(want))}\n  got:    {norm(have)}")
            bad = 1
        else:
            print(f"ok: transcript {n}: $ {cmd}")
sys.exit(bad)
PY
  fail=1
fi
[ "$ran" -gt 0 ] || { echo "FAIL: no block of $page ran"; fail=1; }
exit $fail
