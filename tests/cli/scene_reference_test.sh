#!/usr/bin/env bash
# docs/scene-reference.md is what `swish keys --markdown` prints from the key
# table: a key added, renamed or given another default without the document
# fails here, with the command that brings it up to date.
#
#   scene_reference_test.sh SWISH SOURCE_DIR
set -uo pipefail
swish=$1 src=$2
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
"$swish" keys --markdown >"$tmp" || { echo "FAIL: swish keys --markdown" >&2; exit 1; }
if ! diff -u "$src/docs/scene-reference.md" "$tmp"; then
  echo "FAIL: docs/scene-reference.md is stale; regenerate it with: build/swish keys --markdown > docs/scene-reference.md" >&2
  exit 1
fi
echo "docs/scene-reference.md: $(grep -c '^| `' "$tmp") keys, up to date"
