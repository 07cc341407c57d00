#!/usr/bin/env bash
# hotspot study map (the paper's Fig. 4, issue 16) on a coarse 3 x 2 grid:
# its outputs, whole; the physics it must show (at every diameter the
# collapse is faster behind the stronger shock; at the weak shock the
# large pore collapses faster than the small one, the size effect of the
# paper's region A to C); the convergence runs at twice the cells; the
# Re = 1 viscosity of the transition, a0 sqrt(rho P) at the transition
# diameter, recomputed from map.csv; bad options are one-line errors.
#   tests/test_study_map.sh HOTSPOT SOURCE_ROOT
set -u
here=$(cd "$(dirname "$0")" && pwd)
exe=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
source "$here/check.sh"
EXPECT_TIMEOUT=120

timeout 300 "$exe" study map -o map --diameters 3 --ups 400,2000 --cells 8 run.threads=1 > map.out 2>&1 &&
  ok || bad "study map ran: $(tail -3 map.out)"
for f in map.csv map.png convergence.csv map.json; do
  [ -s "map/$f" ] && ok || bad "study map wrote $f"
done
python3 - map/map.csv map/convergence.csv map/map.json <<'PY' && ok || bad "study map: its figures"
import csv, json, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 6, len(rows)
rate = {(float(r["diameter_m"]), float(r["up_m_s"])): float(r["rate"]) for r in rows}
ds = sorted({d for d, _ in rate}); ups = sorted({u for _, u in rate})
assert abs(ds[0] - 1e-8) < 1e-15 and abs(ds[-1] - 1e-5) < 1e-12, ds
for d in ds:
    assert rate[(d, ups[1])] > rate[(d, ups[0])], (d, rate)
assert rate[(ds[-1], ups[0])] > rate[(ds[0], ups[0])] + 0.05, rate
for r in rows:  # the Hugoniot jump from rest: p = rho0 Us up, rho = rho0 Us / (Us - up)
    us, up = float(r["us_m_s"]), float(r["up_m_s"])
    assert abs(float(r["pressure_Pa"]) - 1744 * us * up) <= 1e-6 * float(r["pressure_Pa"])
    assert abs(float(r["density_kg_m3"]) - 1744 * us / (us - up)) <= 1e-6 * 1744
conv = list(csv.DictReader(open(sys.argv[2])))
assert len(conv) == 3 and "rate_16_cells" in conv[0], conv
m = json.load(open(sys.argv[3]))
worst = max(abs(float(c["difference"])) for c in conv)
assert abs(m["convergence_max_rate_difference"] - worst) <= 1e-7, (m, worst)
for t in m["transition"]:
    if t["diameter_m"] is not None:
        row = next(r for r in rows if float(r["up_m_s"]) == t["up_m_s"])
        mu = 0.5 * t["diameter_m"] * math.sqrt(float(row["density_kg_m3"]) * float(row["pressure_Pa"]))
        assert abs(mu - t["viscosity_Pa_s"]) <= 1e-6 * mu, (mu, t)
        assert ds[0] <= t["diameter_m"] <= ds[-1], t
PY
expect 2 "--d-range 5e-6,1e-6: expected LO,HI in m with LO < HI" -- "$exe" study map -o bad --d-range 5e-6,1e-6
expect 2 "--cells 2: expected up to 1 numbers in 4..400" -- "$exe" study map -o bad --cells 2
expect 2 "is not a whole number of cells" -- "$exe" study map -o bad --cells 7.3
[ ! -e bad ] && ok || bad "a bad study map wrote its folder"

check_report test_study_map
