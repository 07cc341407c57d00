#!/usr/bin/env bash
# The hotspot program as a user meets it: help, exit codes (0 ok, 1 run
# failure, 2 bad input), one-line errors naming file, line and key, and
# nothing written when the input is bad.
set -u
here=$(cd "$(dirname "$0")" && pwd)
exe=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
source "$here/check.sh"

expect 0 "" -- "$exe" --help
expect 0 "" -- "$exe" pack --help
expect 0 "" -- "$exe" sample --help
expect 2 "unknown command" -- "$exe" frobnicate
expect 2 "x.h5: not an HDF5 file" -- "$exe" reduce x.h5
expect 2 "cannot open" -- "$exe" run x.ini
expect 2 "unknown case 'foo'" -- "$exe" bench solver --case flat,foo
expect 2 "unknown model 'elastic'" -- "$exe" bench solver --model elastic
expect 2 "--threads 0" -- "$exe" bench solver --threads 0

# bench solver: one step of the flat case prints the grind time, the bytes
# per cell and every stage
"$exe" bench solver --case flat --model none --threads 1 -s 1 --stages > bench.txt 2>&1 && ok || bad "bench solver ran: $(cat bench.txt)"
grep -q "^flat     none .* ns (1) .* B/cell allocated" bench.txt && ok || bad "bench grind line: $(cat bench.txt)"
grep -q "stages (ns per cell-step): eos+q+dt .* predictor .* remap momentum .* guard" bench.txt && ok || bad "bench stages: $(cat bench.txt)"

# sample: CSV with a unit header, N rows, deterministic for a seed
"$exe" sample "$src/distributions/hns-damm.ini" -n 50 --seed 3 > s1.csv && ok || bad "sample ran"
"$exe" sample "$src/distributions/hns-damm.ini" -n 50 --seed 3 > s2.csv
[ "$(head -1 s1.csv)" = "d_m" ] && ok || bad "sample header"
[ "$(wc -l < s1.csv)" -eq 51 ] && ok || bad "sample count"
cmp -s s1.csv s2.csv && ok || bad "sample deterministic"
expect 2 "-n 'x'" -- "$exe" sample "$src/distributions/hns-damm.ini" -n x
expect 2 "cannot open" -- "$exe" sample missing.ini

# A small slab to pack.
cat > small.ini <<INI
[slab]
width = 2 um
height = 3 um
[pores]
distribution = $src/distributions/hns-damm.ini
porosity = 0.05
[mesh]
cell = 20 nm
INI
"$exe" pack small.ini -o micro.h5 > pack.out && ok || bad "pack ran: $(cat pack.out)"
for f in micro.h5 micro.xdmf micro.pores.csv micro.sizes.csv micro.slab.png micro.sizes.png micro.config.ini; do
  [ -s "$f" ] && ok || bad "pack wrote $f"
done
grep -q "no overlap" pack.out && ok || bad "pack report proves non-overlap"
ls *.part* >/dev/null 2>&1 && bad "temporary files left" || ok
# Same config, same seed: same pore list.
"$exe" pack small.ini -o again.h5 > /dev/null && cmp -s micro.pores.csv again.pores.csv && ok || bad "pack deterministic"

# Bad input: exit 2, one line naming file:line and key, nothing written.
rm -rf out && mkdir out
badcase() {  # NAME NEEDLE INI-TEXT
  printf '%s\n' "$3" > "$1.ini"
  expect 2 "$2" -- "$exe" pack "$1.ini" -o "out/$1.h5"
  [ -z "$(ls out)" ] && ok || bad "$1: something was written: $(ls out)"
}
badcase unknown_key "unknown_key.ini:2: [pores] porsity: unknown key" "[pores]
porsity = 0.05"
badcase unknown_section "unknown_section.ini:2: [pore]: unknown section" "[pore]
porosity = 0.05"
badcase malformed "malformed.ini:2: malformed line" "[slab]
width"
badcase negative_size "negative_size.ini:2: [slab] width: -1 um is out of range; accepted width > 0 m" "[slab]
width = -1 um"
badcase zero_cell "[mesh] cell" "[mesh]
cell = 0 nm"
badcase wrong_unit "is a velocity, expected a length" "[slab]
width = 3 km/s"
badcase dmin_dmax "dmin_dmax.ini:3: [pores] d_min" "[pores]
d_max = 0.1 um
d_min = 1 um"
badcase porosity_zero "[pores] porosity: 0 is out of range; accepted 0 < porosity <= 0.9069" "[pores]
porosity = 0"
badcase porosity_high "jammed" "[slab]
width = 1 um
height = 1 um
[pores]
distribution = $src/distributions/monodisperse-100nm.ini
porosity = 0.8
[mesh]
cell = 20 nm"
badcase missing_dist "missing_dist.ini:2: [pores] distribution" "[pores]
distribution = nowhere.ini"
badcase big_cell "big_cell.ini:2: [mesh] cell: 3e-05 m is larger than the slab" "[mesh]
cell = 30 um"
badcase odd_cell "not a whole number" "[mesh]
cell = 7 nm"

# hotspot run: a small single-pore scene, and its bad input.
cat > pore.ini <<INI
[slab]
width = 0.2 um
height = 0.3 um
[pores]
distribution = none
[mesh]
cell = 10 nm
[run]
end = shock
snapshots = 3
[region.pore]
shape = circle
cx = 0.1 um
cy = 0.12 um
r = 25 nm
material = void
INI
"$exe" run pore.ini -o pore.h5 > run.out && ok || bad "run ran: $(cat run.out)"
for f in pore.h5 pore.xdmf pore.config.ini; do [ -s "$f" ] && ok || bad "run wrote $f"; done
grep -q "shock reached the free surface" run.out && ok || bad "run detected the shock arrival"
runbad() {  # NAME NEEDLE OVERRIDE...
  local name=$1 needle=$2
  shift 2
  expect 2 "$needle" -- "$exe" run pore.ini -o "out/$name.h5" "$@"
  [ -z "$(ls out)" ] && ok || bad "$name: something was written: $(ls out)"
}
runbad cfl0 "[run] cfl: 0 is out of range; accepted 0 < cfl <= 1" run.cfl=0
runbad cfl_big "[run] cfl" run.cfl=1.5
runbad strength_gas "[run] strength: a gas has no strength" run.strength=sgl material.name=ideal-gas
runbad G0 "[material] G0" material.G0=-1GPa
runbad Y_A "[material] Y_A" material.Y_A=-1MPa
runbad Y_P "[material] Y_P" material.Y_P=-5MPa
runbad C1 "[material] C1" material.C1=0
runbad C2 "[material] C2" material.C2=-1
runbad U_K "[material] U_K" material.U_K=-3K
runbad T_m0 "[material] T_m0" material.T_m0=0K
runbad strength_name "[run] strength: 'plastic' is not one of none|hydro|sgl" run.strength=plastic
runbad eos_name "[material] name: 'water' is not one of hns|ideal-gas" material.name=water
runbad rho0 "[material] rho0" material.rho0=0
runbad c0 "[material] c0" material.c0=-1
runbad s_neg "[material] s" material.s=-0.5
runbad outside "reaches outside the slab" region.pore.cx=1um
runbad coarse "needs at least [mesh] resolve" mesh.cell=20nm
runbad no_impact "end = shock needs [impact] up > 0" impact.up=0
runbad no_piston "and [slab] bc_bottom = wall (a piston" slab.bc_bottom=transmissive

# hotspot reduce and compare on that run (and one with sgl), and their bad input.
"$exe" reduce pore.h5 -o red > red.out && ok || bad "reduce ran: $(cat red.out)"
for f in red/histogram.csv red/metrics.json red/hotspots.csv; do [ -s "$f" ] && ok || bad "reduce wrote $f"; done
head -1 red/histogram.csv | grep -qx "T_lo_K,T_hi_K,area_m2,mass_kg" && ok || bad "histogram.csv header"
python3 - red/metrics.json red/histogram.csv <<'PY' && ok || bad "metrics.json: keys, and the histogram totals the shocked area"
import csv, json, sys
m = json.load(open(sys.argv[1]))
for k in ("bulk_temperature_K", "threshold_K", "hot_area_m2", "potency_K_m2", "excess_potency_K_m2",
          "bands", "excess_heat", "hotspots", "budget", "run"):
    assert k in m, k
assert m["run"]["snapshot"] == 2, m["run"]  # the arrival snapshot (3 even ones, the last at arrival)
assert abs(m["threshold_K"] - m["bulk_temperature_K"] - 50) < 1e-9
area = sum(float(r["area_m2"]) for r in csv.DictReader(open(sys.argv[2])))
assert abs(area / m["shocked_area_m2"] - 1) < 1e-12, (area, m["shocked_area_m2"])
assert 400 < m["bulk_temperature_K"] < 460, m["bulk_temperature_K"]
PY
"$exe" compare pore.h5 pore.h5 -o self --labels x,y > self.out && ok || bad "compare ran: $(cat self.out)"
for f in compare.json histograms.png histograms-log.png temperature-maps.png hotspot-sizes.png histograms-maps.png x/metrics.json y/metrics.json; do
  [ -s "self/$f" ] && ok || bad "compare wrote $f"
done
python3 -c "
import json; c = json.load(open('self/compare.json'))
assert c['wasserstein1_K'] == 0 and c['potency_ratio'] == 1, c
assert all(b['b_minus_a_m2'] == 0 for b in c['band_area_difference'])" && ok || bad "a run compared with itself: distance 0, ratio 1"
"$exe" run pore.ini -o pore_sgl.h5 run.strength=sgl > /dev/null && ok || bad "sgl run"
"$exe" compare pore.h5 pore_sgl.h5 -o two --labels Hydro,SGL > two.out && ok || bad "compare of two runs: $(cat two.out)"
python3 -c "
import json; c = json.load(open('two/compare.json'))
assert c['wasserstein1_K'] > 0 and c['potency_ratio'] != 1, c" && ok || bad "two different runs differ"
printf 'not hdf5\n' > junk.h5
expect 2 "junk.h5: not an HDF5 file" -- "$exe" reduce junk.h5 -o out/r1
expect 2 "micro.h5: no /snapshots group" -- "$exe" reduce micro.h5 -o out/r2
head -c 20000 pore.h5 > cut.h5
expect 2 "cut.h5" -- "$exe" reduce cut.h5 -o out/r3
expect 2 "--snapshot 7 does not exist; accepted 0..2" -- "$exe" reduce pore.h5 --snapshot 7 -o out/r4
expect 2 "overlaps or precedes" -- "$exe" reduce pore.h5 --bands 400:600,500:900 -o out/r5
expect 2 "band 1 of 1 [600, 400) K" -- "$exe" reduce pore.h5 --bands 600:400 -o out/r6
expect 2 "--bin 0" -- "$exe" reduce pore.h5 --bin 0 -o out/r7
expect 2 "junk.h5" -- "$exe" compare pore.h5 junk.h5 -o out/c1
[ -z "$(ls out)" ] && ok || bad "refused reductions wrote nothing: $(ls out)"

# The main job on a small slab: every stage's outputs and the summary.
"$exe" slab -o small_slab slab.width=1.2um slab.height=1.6um > slab.out && ok || bad "slab ran: $(cat slab.out)"
for f in micro.h5 hydro.h5 sgl.h5 hydro.xdmf sgl.xdmf Hydro/metrics.json SGL/histogram.csv SGL/hotspots.csv \
         compare.json histograms.png histograms-log.png temperature-maps.png hotspot-sizes.png histograms-maps.png; do
  [ -s "small_slab/$f" ] && ok || bad "slab wrote $f"
done
for needle in "stage 1/4 microstructure" "stage 2/4 hydro" "stage 3/4 sgl" "potency ratio SGL/Hydro" "bulk T (K)" "wall time:"; do
  grep -qF "$needle" slab.out && ok || bad "slab summary has '$needle'"
done
# the sub-grid model is on by default (the shipped table fits the HNS slab)
for needle in "sub-grid table  $src/distributions/subgrid/hns-slab.h5 (shipped" "sub-grid pores (shocked)" "hot area resolved/sub-grid"; do
  grep -qF "$needle" slab.out && ok || bad "slab summary has '$needle'"
done
# adiabatic (the paper's model), the slab takes the shipped adiabatic table
"$exe" slab -o small_adiabatic --micro small_slab/micro.h5 slab.width=1.2um slab.height=1.6um material.conductivity=0 > slab0.out && ok || bad "adiabatic slab ran: $(tail -3 slab0.out)"
grep -qF "sub-grid table  $src/distributions/subgrid/hns-slab-adiabatic.h5 (shipped" slab0.out && ok || bad "adiabatic slab took the adiabatic table: $(grep sub-grid slab0.out)"
! cmp -s small_slab/SGL/metrics.json small_adiabatic/SGL/metrics.json && ok || bad "conduction changes the answer"
python3 -c "
import json, csv
m = json.load(open('small_slab/SGL/metrics.json'))
g = m['subgrid']
assert g['shocked_pores'] > 0 and g['unresolved_pores'] >= g['shocked_pores'], g
assert g['heat_placed_J_per_m'] <= g['heat_table_J_per_m'] * (1 + 1e-12), g
rows = list(csv.DictReader(open('small_slab/SGL/hotspots.csv')))
assert any(r['subgrid'] == '1' for r in rows) and any(r['subgrid'] == '0' for r in rows)
h = list(csv.DictReader(open('small_slab/SGL/histogram.csv')))
assert abs(sum(float(r['area_subgrid_m2']) for r in h) - g['subgrid']['shocked_area_m2']) <= 1e-9 * g['subgrid']['shocked_area_m2']
" && ok || bad "slab: sub-grid parts in metrics.json, flagged rows in hotspots.csv, shares in histogram.csv"
"$exe" reduce small_slab/sgl.h5 -o red_off > red_off.out && ok || bad "reduce without the table ran"
python3 -c "
import json; assert 'subgrid' not in json.load(open('red_off/metrics.json'))" && ok || bad "reduce without --subgrid: no subgrid key"
"$exe" reduce small_slab/sgl.h5 -o red_all --subgrid "$src/distributions/subgrid/hns-slab.h5" --resolve 1000 > /dev/null && ok || bad "reduce --resolve 1000 ran"
python3 -c "
import json
d = json.load(open('small_slab/SGL/metrics.json'))['subgrid']
a = json.load(open('red_all/metrics.json'))['subgrid']
assert a['resolve_cells'] == 1000 and a['unresolved_pores'] > d['unresolved_pores'] and d['resolve_cells'] == 4, (a, d)
" && ok || bad "reduce --resolve 1000: the model takes more pores than at the run's resolve 4"
expect 2 "--resolve 0: expected cells across, 0 < N <= 1000" -- "$exe" reduce small_slab/sgl.h5 --subgrid "$src/distributions/subgrid/hns-slab.h5" --resolve 0 -o out/r0
"$exe" study subgrid -o other.h5 --diameters 1 --d-min 40nm --d-max 40nm --up 600 --models hydro --cells 8 material.rho0=1800kg/m3 > sub.out && ok || bad "study subgrid ran: $(cat sub.out)"
grep -q "^hydro   40.00       600" sub.out && ok || bad "study subgrid printed its entry"
expect 2 "other.h5: the table's material is not the run's" -- "$exe" reduce small_slab/hydro.h5 --subgrid other.h5 -o out/sg1
"$exe" study subgrid -o hydro_only.h5 --diameters 1 --d-min 40nm --d-max 40nm --up 600 --models hydro --cells 8 > /dev/null && ok || bad "study subgrid (hydro only) ran"
expect 2 "hydro_only.h5: the table has no entries for strength sgl" -- "$exe" reduce small_slab/sgl.h5 --subgrid hydro_only.h5 -o out/sg2
expect 2 "junk.h5: not an HDF5 file" -- "$exe" reduce small_slab/hydro.h5 --subgrid junk.h5 -o out/sg3
expect 2 "porosity" -- "$exe" slab -o out/s3 --subgrid "$src/distributions/subgrid/hns-slab.h5" slab.width=1.2um slab.height=1.6um pores.porosity=0.04
# another porosity: the shipped table does not fit, the slab builds one into DIR and reuses it
"$exe" slab -o porous4 slab.width=0.8um slab.height=1.2um pores.porosity=0.04 > p4.out && ok || bad "slab with its own table ran: $(tail -3 p4.out)"
grep -qF "sub-grid table  porous4/subgrid.h5 (built" p4.out && [ -s porous4/subgrid.h5 ] && ok || bad "slab built its table: $(grep sub-grid p4.out)"
"$exe" slab -o porous4 slab.width=0.8um slab.height=1.2um pores.porosity=0.04 > p4b.out && ok || bad "slab rerun ran"
grep -qF "sub-grid table  porous4/subgrid.h5 (cached" p4b.out && ok || bad "slab reused its table: $(grep sub-grid p4b.out)"
cmp -s <(sed -n '/^summary/,/potency ratio/p' p4.out) <(sed -n '/^summary/,/potency ratio/p' p4b.out) && ok || bad "the rerun with the cached table gives the same summary"
expect 2 "--cells 2: accepted 4..200" -- "$exe" study subgrid -o out/t.h5 --cells 2
expect 2 "--models hydro,none" -- "$exe" study subgrid -o out/t.h5 --models hydro,none
expect 2 "[run] end: slab runs until the shock reaches the free surface" -- "$exe" slab -o out/s1 run.end=1ns
expect 2 "--micro small_slab/micro.h5: its mesh" -- "$exe" slab -o out/s2 --micro small_slab/micro.h5 slab.width=1.2um slab.height=1.6um mesh.cell=10nm
[ -z "$(ls out)" ] && ok || bad "refused slabs wrote nothing: $(ls out)"

# The single-pore collapse study, coarse.
"$exe" study collapse -o col --up 750 --models none,sgl mesh.cell=10nm > col.out && ok || bad "study collapse ran: $(cat col.out)"
for f in col/collapse.csv col/slopes.csv col/collapse.png; do [ -s "$f" ] && ok || bad "study wrote $f"; done
[ "$(grep -c . col/slopes.csv)" -eq 3 ] && ok || bad "two runs in slopes.csv"
grep -q "^sgl,750," col/slopes.csv && ok || bad "sgl row in slopes.csv"
expect 2 "--models none,plastic: 'plastic' is not one of none|hydro|sgl" -- "$exe" study collapse -o col_bad --models none,plastic
expect 2 "--up" -- "$exe" study collapse -o col_bad --up 0
[ ! -e col_bad ] && ok || bad "a refused study wrote nothing"

# The convergence study, two rungs.
"$exe" study convergence -o conv --cells 20,40 --variants vanleer-plic,sgl > conv.out && ok || bad "study convergence ran: $(cat conv.out)"
for f in conv/convergence.csv conv/orders.csv conv/pareto.png conv/pareto-w1.png; do [ -s "$f" ] && ok || bad "convergence wrote $f"; done
[ "$(grep -c . conv/convergence.csv)" -eq 5 ] && ok || bad "four runs in convergence.csv"
# ... and on the shipped small porous slab (a packing voxelized per rung)
"$exe" study convergence "$src/examples/convergence-slab.ini" -o convslab --cells 20,28 \
    --variants vanleer-plic > convslab.out && ok || bad "slab convergence ran: $(cat convslab.out)"
awk -F, 'NR > 1 && $15 != "1" { bad = 1 } END { exit bad }' convslab/convergence.csv && ok ||
    bad "slab convergence runs all ok"
expect 2 "--variants vanleer-plic,fast: 'fast' is not one of" -- "$exe" study convergence -o out/cv1 --variants vanleer-plic,fast
expect 2 "--cells 40,20: expected increasing counts" -- "$exe" study convergence -o out/cv2 --cells 40,20
expect 2 "needs at least [mesh] resolve" -- "$exe" study convergence -o out/cv3 --cells 8,16
[ -z "$(ls out)" ] && ok || bad "refused studies wrote nothing: $(ls out)"

# Overrides on the command line, and their errors.
"$exe" pack small.ini -o over.h5 pores.seed=9 > /dev/null && ok || bad "override accepted"
grep -q "^seed = 9" over.config.ini && ok || bad "override echoed in the resolved config"
expect 2 "command line: [pores] sed: unknown key" -- "$exe" pack small.ini -o x.h5 pores.sed=9

# A failing write keeps the last good output.
cp micro.pores.csv keep.csv
chmod -w . 2>/dev/null
if [ "$(id -u)" -ne 0 ]; then
  expect 1 "" -- "$exe" pack small.ini -o micro.h5 pores.seed=5
  cmp -s micro.pores.csv keep.csv && ok || bad "last good output kept"
fi
chmod +w .

check_report cli
