#!/bin/bash
# Assembles the stability suite's cells (written by swish_hard_cases_tests)
# into the README's hard-case table and checks that the README has it.
#   tools/hard_cases_table.sh CELLS_DIR README.md           check
#   tools/hard_cases_table.sh CELLS_DIR README.md --update  rewrite the README's table
set -euo pipefail
cells=$1 readme=$2 mode=${3:-check}
integrators=(explicit_euler symplectic_euler midpoint rk4 implicit_euler local_global)
scenes=(stiff heavy_damping large_step fast_ball pile long_rest heavy_ball degenerate hoop_shots)
table=$(mktemp)
trap 'rm -f "$table" "$table.readme"' EXIT
{
  echo "| hard case | explicit Euler | symplectic Euler | midpoint | RK4 | implicit Euler | local-global |"
  echo "| --- | --- | --- | --- | --- | --- | --- |"
  for s in "${scenes[@]}"; do
    row="| \`$s\`"
    for i in "${integrators[@]}"; do
      f="$cells/$s.$i.cell"
      [[ -f $f ]] || { echo "hard_cases_table: no result for $s under $i in $cells (run the suite first)" >&2; exit 3; }
      row+=" | $(cat "$f")"
    done
    echo "$row |"
  done
} > "$table"
begin='<!-- hard-cases table: produced by the stability suite, tools/hard_cases_table.sh -->'
end='<!-- end of hard-cases table -->'
grep -qF -- "$begin" "$readme" || { echo "hard_cases_table: $readme has no line '$begin'" >&2; exit 2; }
awk -v b="$begin" -v e="$end" 'index($0,b){skip=1; next} index($0,e){skip=0; next} skip' "$readme" > "$table.readme"
if [[ $mode == --update ]]; then
  awk -v b="$begin" -v e="$end" -v t="$table" '
    index($0,b){print; while ((getline line < t) > 0) print line; skip=1; next}
    index($0,e){skip=0} !skip' "$readme" > "$readme.tmp" && mv "$readme.tmp" "$readme"
  echo "hard_cases_table: $readme updated"
elif ! diff -u "$table.readme" "$table"; then
  echo "hard_cases_table: the README's table (above, -) differs from the suite's results (+);" \
       "rerun with --update" >&2
  exit 1
fi
