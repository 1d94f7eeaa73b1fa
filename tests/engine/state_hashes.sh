#!/usr/bin/env bash
# The state-hash table: every shipped scene under every integrator, 0.2 s,
# its state hash (or "unstable"). A refactor must leave the table as it is;
# a change of the physics updates it on purpose:
#   tests/engine/state_hashes.sh build/swish --update
# Usage: state_hashes.sh SWISH [--update]
# SWISH_HASH_SECONDS=2 checks the longer table (state_hashes_2s.txt), where
# every ball has reached the net: run by hand before a refactor lands (3 min).
set -uo pipefail
swish=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
seconds=${SWISH_HASH_SECONDS:-0.2}
table=$here/tests/engine/state_hashes.txt
[ "$seconds" = 0.2 ] || table=$here/tests/engine/state_hashes_${seconds}s.txt
integrators="explicit_euler symplectic_euler midpoint rk4 implicit_euler local_global"
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for scene in "$here"/scenes/*.toml "$here"/scenes/hard/*.toml; do
  name=${scene#"$here"/}
  for integ in $integrators; do
    result=$("$swish" simulate "$scene" --seconds "$seconds" -q --set simulation.integrator="$integ" 2>/dev/null)
    code=$?
    case $code in
      0) hash=$(sed -n 's/^hash *//p' <<<"$result") ;;
      1) hash=unstable ;;
      *) echo "FAIL: $name $integ: swish simulate exit $code" >&2; exit 1 ;;
    esac
    printf '%-28s %-17s %s\n' "$name" "$integ" "$hash" >>"$out"
  done
done
if [ "${2:-}" = "--update" ]; then
  cp "$out" "$table"
  echo "state hashes written to $table"
  exit 0
fi
if ! diff -u "$table" "$out"; then
  echo "FAIL: the state hashes differ from $table (above: - the table, + this build)" >&2
  exit 1
fi
echo "all $(wc -l <"$out") state hashes match"
