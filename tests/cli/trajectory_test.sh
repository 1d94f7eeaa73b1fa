#!/usr/bin/env bash
# Trajectories as a Python user reads them: swish simulate --csv - piped into
# Python's csv module (pandas is not needed). A ball thrown clear of the swing
# (rk4, gravity alone) against the closed form of free flight: position
# x0 + v0 t + g t^2 / 2, velocity v0 + g t, constant spin, and its
# orientation turning about the spin axis, q = (cos(w t / 2), 0, sin(w t / 2), 0).
# Every column name carries its unit, the times are exact (t = k * every *
# dt, printed as such), the pinned knots of --trace particles stay still,
# and a file written with --csv FILE is the same bytes as standard output.
#
#   trajectory_test.sh SWISH SOURCE_DIR
set -uo pipefail
swish=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
args=("$src/scenes/swing.toml" --seconds 0.5 --every 20 -q --set 'throws.0.position_m=[6,2,0]'
  --set 'throws.0.velocity_m_s=[1.5,4,-0.5]' --set 'throws.0.spin_rad_s=[0,3,0]' --trace balls --trace particles
  --trace energy)
"$swish" simulate "${args[@]}" --csv - 2>"$tmp/summary.txt" >"$tmp/stdout.csv" || { cat "$tmp/summary.txt"; fail "simulate --csv -"; }
grep -q "^hash " "$tmp/summary.txt" || fail "with --csv -, the summary does not go to standard error"
"$swish" simulate "${args[@]}" --csv "$tmp/file.csv" >/dev/null || fail "simulate --csv FILE"
cmp -s "$tmp/stdout.csv" "$tmp/file.csv" || fail "--csv - and --csv FILE differ"
python3 - "$tmp/stdout.csv" <<'PY' || fail "the CSV does not match the closed form"
import csv, math, re, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
names = rows[0].keys()
unitless = {"t_s"} | {n for n in names if re.fullmatch(r"ball\d+_q[wxyz]", n)}
for n in names:
    assert n in unitless or re.search(r"_(m|m_s|rad_s|j)$", n), f"column {n} has no unit"
dt, every, g = 0.001, 20, -9.8
x0, v0, w = (6.0, 2.0, 0.0), (1.5, 4.0, -0.5), 3.0
worst = 0.0
for k, r in enumerate(rows):
    assert r["t_s"] == repr(round(k * every * dt, 10)).rstrip("0").rstrip(".") or float(r["t_s"]) == 0.0, r["t_s"]
    t = float(r["t_s"])
    if r["ball0_x_m"] == "":  # thrown at the first step
        continue
    for i, a in enumerate("xyz"):
        gi = g if a == "y" else 0.0
        worst = max(worst, abs(float(r[f"ball0_{a}_m"]) - (x0[i] + v0[i] * t + 0.5 * gi * t * t)))
        worst = max(worst, abs(float(r[f"ball0_v{a}_m_s"]) - (v0[i] + gi * t)))
    assert float(r["ball0_wy_rad_s"]) == w and float(r["ball0_wx_rad_s"]) == 0.0
    q = [float(r[f"ball0_q{c}"]) for c in "wxyz"]
    want = [math.cos(w * t / 2), 0.0, math.sin(w * t / 2), 0.0]
    worst_q = max(abs(a - b) for a, b in zip(q, want))
    assert worst_q < 1e-6, (t, q, want)
    # knot 0 is on the pinned edge x-: still
    assert all(float(r[f"particle0_v{a}_m_s"]) == 0.0 for a in "xyz"), r
    assert float(r["total_j"]) > 0
assert worst < 1e-9, worst
print(f"{len(rows)} rows, {len(names)} columns; ball 0 within {worst:.2e} m, m/s of free flight")
PY
"$swish" simulate "${args[@]}" --trace nothing --csv - >/dev/null 2>"$tmp/bad.txt"
[ $? -eq 2 ] || fail "--trace nothing: not exit 2"
echo "trajectory: CSV read by Python matches free flight"
