#!/usr/bin/env bash
# examples/snapshot-project as a user's project uses swish: swish installed
# into a prefix, the project (a copy, so that its baselines are never
# written) configured against it with find_package(swish), its snapshot
# tests run by CTest and passing with their JUnit files; a changed scene
# fails them, saying the simulation differs, with a report;
# SWISH_UPDATE_SNAPSHOTS=1 accepts it and they pass again; a swish too old
# for the project is refused at configure time.
#
#   example_project_test.sh CMAKE CTEST BUILD SOURCE_DIR
set -uo pipefail
unset SWISH_UPDATE_SNAPSHOTS
cmake=$1 ctest=$2 build=$3 src=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$cmake" --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "cmake --install"; }
[ -f "$tmp/prefix/share/cmake/swish/swishConfig.cmake" ] || fail "no installed swishConfig.cmake"
cp -r "$src/examples/snapshot-project" "$tmp/project"
cd "$tmp" || fail "cd $tmp"
# No swish on PATH: the project finds the installed one through CMake alone.
export PATH=/usr/bin:/bin
"$cmake" -S project -B pb -DCMAKE_PREFIX_PATH="$tmp/prefix" >configure.log 2>&1 || { cat configure.log; fail "configure"; }
grep -q "$tmp/prefix/bin/swish" pb/CTestTestfile.cmake || fail "the tests do not run the installed swish"

"$ctest" --test-dir pb --output-on-failure >check.log 2>&1 || { cat check.log; fail "the example's snapshot tests fail"; }
grep -q "100% tests passed, 0 tests failed out of 2" check.log || { cat check.log; fail "not two tests passing"; }
python3 - <<'PY' || fail "JUnit"
import xml.etree.ElementTree as ET
for name, frames in (("trampoline.falling", 2), ("trampoline.caught", 4)):
    suite = ET.parse("pb/%s.junit.xml" % name).getroot().find("testsuite")
    assert int(suite.get("tests")) == frames and suite.get("failures") == "0", (name, suite.attrib)
PY
[ ! -e pb/trampoline.falling.report ] || fail "a passing test left its report"

# A stiffer structural damper: both tests fail on the simulation, with reports.
sed -i '0,/^damper_n_s_m = 5.0 /s//damper_n_s_m = 7.0 /' project/scenes/trampoline.toml
"$ctest" --test-dir pb --output-on-failure >changed.log 2>&1 && { cat changed.log; fail "a changed damper passed"; }
grep -q "simulation differs from frame" changed.log || { cat changed.log; fail "no physics diagnosis"; }
grep -q "note: the scene file differs from the baseline's" changed.log || fail "no note that the scene changed"
ls pb/trampoline.caught.report/frame_000*.png >/dev/null 2>&1 || fail "no report images"
grep -q "<failure" pb/trampoline.caught.junit.xml || fail "no failure in the JUnit file"

# Accepted with SWISH_UPDATE_SNAPSHOTS=1, then passing.
SWISH_UPDATE_SNAPSHOTS=1 "$ctest" --test-dir pb >update.log 2>&1 || { cat update.log; fail "the update"; }
"$ctest" --test-dir pb >again.log 2>&1 || { cat again.log; fail "the updated baselines do not pass"; }
grep -q '"hash": "' project/snapshots/caught/manifest.json || fail "the update wrote no manifest"

# A project asking for a swish newer than the installed one is told so.
sed -i 's/find_package(swish 0.1 REQUIRED)/find_package(swish 9.0 REQUIRED)/' project/CMakeLists.txt
"$cmake" -S project -B pb9 -DCMAKE_PREFIX_PATH="$tmp/prefix" >old.log 2>&1 && fail "swish 9.0 was found"
grep -q "not compatible\|version" old.log || { cat old.log; fail "no version message"; }
echo "example snapshot project: all ok"
