#!/usr/bin/env bash
# Ensembles (issue 16, DESIGN §14): bad plans are one-line errors before
# anything is written; one rank and `mpirun -np 2` give the same members
# (h5diff, no tolerance) and byte-identical aggregates; an mpirun ensemble
# killed with SIGKILL mid-way (its process group, then every process of
# it) and rerun with the same command ends with the aggregate of one never
# killed; a finished ensemble reruns nothing; a plan changed under the same
# folder is refused; a member that fails is recorded and the ensemble goes
# on; the statistics are the t-based ones; the Sobol sample is GSL's; the
# Slurm script runs the member its array task names, and --gather
# aggregates what finished.
#   tests/test_ensemble.sh HOTSPOT SOURCE_ROOT
set -u
here=$(cd "$(dirname "$0")" && pwd)
exe=$1
src=$2
work=$(mktemp -d)
trap 'pkill -9 -f "$work" 2> /dev/null; rm -rf "$work"' EXIT
cd "$work" || exit 1
source "$here/check.sh"
EXPECT_TIMEOUT=120
# CI runs as root, on 2 cores: OpenMPI needs both to be allowed
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
# shared-memory single copy (CMA) needs ptrace rights that containers often
# withhold; the ranks' messages are a few bytes
export OMPI_MCA_btl_vader_single_copy_mechanism=none
# Under the sanitizer tier, OpenMPI's own start-up leaks (in plugins that
# it has unloaded by exit, so that no suppression can name them): the
# ranks of mpirun, and their members, run without the leak check; the
# one-rank ensembles below, which run the same plan, member and aggregate
# code, keep it.
mpi=(mpirun)
[ -n "${ASAN_OPTIONS:-}" ] && mpi=(env "ASAN_OPTIONS=$ASAN_OPTIONS:detect_leaks=0" mpirun)
if ! command -v mpirun > /dev/null; then
  echo "test_ensemble: mpirun not found (.ci/install-deps installs openmpi-bin)"
  exit 1
fi

cat > small.ini <<INI
[slab]
width = 1.2 um
height = 1.6 um
[pores]
distribution = $src/distributions/hns-damm.ini
[run]
threads = 1
INI

# 1. bad plans: exit 2, one line naming the plan's line, no folder
badplan() {
  printf "$3" > "$1.ini"
  expect 2 "$2" -- "$exe" ensemble "$1.ini" -o "out_$1"
  [ ! -e "out_$1" ] && ok || bad "$1: a bad plan wrote out_$1"
}
badplan unknown "unknown.ini:4: [vary] impact.upp = 1 km/s: [impact] upp: unknown key" \
  "[ensemble]\nbase = small.ini\n[vary]\nimpact.upp = 1, 2 km/s\n"
badplan unit "unit.ini:4: [vary] impact.up = 1 um: [impact] up: '1 um' is a length, expected a velocity" \
  "[ensemble]\nbase = small.ini\n[vary]\nimpact.up = 1, 2 um\n"
badplan range_unit "range_unit.ini:5: [range] material.cv = 800 km/s" \
  "[ensemble]\nbase = small.ini\nsample = sobol 4\n[range]\nmaterial.cv = 800..1200 km/s\n"
badplan empty_range "empty_range.ini:5: [range] material.cv = 1200..800: an empty range" \
  "[ensemble]\nbase = small.ini\nsample = sobol 4\n[range]\nmaterial.cv = 1200..800\n"
badplan no_sample "[range] needs [ensemble] sample" \
  "[ensemble]\nbase = small.ini\n[range]\nmaterial.cv = 800..1200\n"
badplan seeds "seeds.ini:3: [ensemble] seeds: '3..1' is not a seed or a range" \
  "[ensemble]\nbase = small.ini\nseeds = 3..1\n"
badplan section "section.ini:4: [varry]: unknown section" "[ensemble]\nbase = small.ini\n[varry]\na.b = 1\n"
badplan strength "[vary] run.strength: a slab member runs both hydro and sgl" \
  "[ensemble]\nbase = small.ini\n[vary]\nrun.strength = hydro, sgl\n"
badplan base "base.ini:2: [ensemble] base: " "[ensemble]\nbase = nothere.ini\n"
badplan cross "cross.ini:4: [vary] mesh.cell = 2 um: [mesh] cell: 2e-06 m is larger than the slab" \
  "[ensemble]\nbase = small.ini\n[vary]\nmesh.cell = 20 nm, 2 um\n"
badplan too_many "104000 members" \
  "[ensemble]\nbase = small.ini\nseeds = 1..4000\n[vary]\nimpact.up = 1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25,26 km/s\n"
badplan spaced "spaced.ini:4: [vary] scale.diameter = 1e-5..1e-8 m log 3: needs LO < HI" \
  "[ensemble]\nbase = small.ini\n[vary]\nscale.diameter = 1e-5..1e-8 m log 3\n"
badplan spaced_n "expected V1, V2, ... [unit] or LO..HI [unit] log N or lin N" \
  "[ensemble]\nbase = small.ini\n[vary]\nimpact.up = 0.4..0.8 km/s log 1\n"
badplan models "[ensemble] models: only for job = collapse" \
  "[ensemble]\nbase = small.ini\nmodels = sgl\n"
badplan models_name "[ensemble] models = sgl,elastic: 'elastic' is not one of none|hydro|sgl" \
  "[ensemble]\nbase = small.ini\njob = collapse\nmodels = sgl,elastic\n"
badplan scale "[scale] diameter: needs a [region.*] circle of material = void" \
  "[ensemble]\nbase = small.ini\njob = collapse\n[vary]\nscale.diameter = 0.1, 1 um\n"
printf "[slab]\nwidth = 1.2 um\nheight = 1.6 um\nbc_bottom = transmissive\n" > open.ini
badplan no_piston "the base needs [run] end = shock, [impact] up > 0 and [slab] bc_bottom = wall" \
  "[ensemble]\nbase = open.ini\n"

# 2. the same members and aggregate on one rank and on two
cat > plan.ini <<INI
[ensemble]
base = small.ini
job = slab
seeds = 1..3
[vary]
impact.up = 0.5, 0.7 km/s
INI
timeout 300 "$exe" ensemble plan.ini -o one > one.out 2>&1 && ok || bad "one rank: $(tail -3 one.out)"
grep -q "6 members (2 points x 3 seeds), 6 to run, 1 rank x" one.out && ok || bad "one rank: header: $(head -1 one.out)"
[ "$(grep -c '^member .* ok on rank 0' one.out)" = 6 ] && ok || bad "one rank: six members ok: $(cat one.out)"
[ "$(wc -l < one/ensemble.csv)" = 7 ] && ok || bad "ensemble.csv: a header and six rows"
[ -z "$(ls one/members | grep -v '^0000[0-5]$')" ] && ok || bad "members left under temporary names: $(ls one/members)"
for f in histograms-ci-00000.png histograms-ci-00001.png potency_ratio-vs-impact.up.png; do
  [ -s "one/figures/$f" ] && ok || bad "figure $f"
done
timeout 300 "${mpi[@]}" -np 2 "$exe" ensemble plan.ini -o two > two.out 2>&1 && ok || bad "mpirun -np 2: $(tail -5 two.out)"
grep -q "6 to run, 2 ranks x 1 thread" two.out && ok || bad "two ranks: header: $(grep members two.out)"
grep -q "ok on rank 1" two.out && ok || bad "rank 1 ran no member: $(cat two.out)"
for f in ensemble.csv ensemble.json; do
  cmp -s one/$f two/$f && ok || bad "one rank and two: $f differs"
done
for m in 00000 00005; do
  for r in hydro sgl; do
    h5diff -q one/members/$m/out/$r.h5 two/members/$m/out/$r.h5 /snapshots /snapshots && ok ||
      bad "member $m $r.h5: one rank and two differ"
  done
done

# 3. the statistics: per point over its three seeds, mean, sd and the
# t-based 95% interval (for 2 degrees of freedom the t quantile has the
# closed form (2p - 1) / sqrt(2 p (1 - p)), here at p = 0.975)
python3 - one/ensemble.csv one/ensemble.json <<'PY' && ok || bad "statistics of ensemble.json"
import csv, json, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
agg = json.load(open(sys.argv[2]))
assert agg["done"] == 6 and agg["failed"] == 0 and agg["missing"] == 0, agg
for pt in agg["points"]:
    up = pt["values"]["impact.up"]
    for name in ("potency_ratio", "sgl_potency_K_m2", "sgl_minus_hydro_potency_K_m2"):
        x = [float(r[name]) for r in rows if r["impact.up"] == up]
        assert len(x) == 3, (up, x)
        m = sum(x) / 3
        sd = math.sqrt(sum((v - m) ** 2 for v in x) / 2)
        h = (2 * 0.975 - 1) / math.sqrt(2 * 0.975 * 0.025) * sd / math.sqrt(3)
        s = pt["metrics"][name]
        for got, want in ((s["mean"], m), (s["sd"], sd), (s["ci95_lo"], m - h), (s["ci95_hi"], m + h)):
            assert abs(got - want) <= 1e-12 * max(abs(want), 1e-300), (name, got, want)
    # paired: the difference's mean is the difference of the means
    d = pt["metrics"]["sgl_minus_hydro_potency_K_m2"]["mean"]
    a = pt["metrics"]["hydro_potency_K_m2"]["mean"]; b = pt["metrics"]["sgl_potency_K_m2"]["mean"]
    assert abs(d - (b - a)) <= 1e-9 * abs(b), (d, a, b)
PY

# 4. SIGKILL mid-way, rerun with the same command: the same aggregate
killed() { # killed DIR HOW: start mpirun, kill once member 00001 is done
  setsid "${mpi[@]}" -np 2 "$exe" ensemble plan.ini -o "$1" > "$1.out" 2>&1 &
  local pid=$!
  for _ in $(seq 600); do [ -d "$1/members/00001" ] && break; sleep 0.05; done
  sleep 0.3
  # group: mpirun's process group (the ranks, whose launcher is gone,
  # stop their members with a checkpoint); all: every process, members too
  if [ "$2" = group ]; then kill -9 -- -"$pid"; else pkill -9 -f "$1"; fi
  wait "$pid" 2> /dev/null
  for _ in $(seq 200); do pgrep -f "$1/members" > /dev/null || break; sleep 0.05; done
}
for how in group all; do
  killed "k_$how" "$how"
  [ ! -e "k_$how/ensemble.csv" ] && [ -d "k_$how/members/00001" ] && ok ||
    bad "$how: killed mid-way: $(ls k_$how/members | tr '\n' ' ')"
  # the rerun runs exactly the members that had not finished when killed
  # (which ones depends on timing: under sanitizers member 00000 may not be)
  left=$((6 - $(find "k_$how/members" -maxdepth 1 -name '0000?' -type d | wc -l)))
  timeout 300 "${mpi[@]}" -np 2 "$exe" ensemble plan.ini -o "k_$how" > "k_$how.rerun" 2>&1 && ok ||
    bad "$how: rerun: $(tail -3 k_$how.rerun)"
  [ "$left" -le 5 ] && grep -q "6 members (2 points x 3 seeds), $left to run" "k_$how.rerun" && ok ||
    bad "$how: the rerun should run $left members: $(head -1 k_$how.rerun)"
  for f in ensemble.csv ensemble.json; do
    cmp -s one/$f "k_$how/$f" && ok || bad "$how: killed and resumed: $f differs from one run's"
  done
  for m in 00002 00003; do
    h5diff -q one/members/$m/out/sgl.h5 "k_$how/members/$m/out/sgl.h5" /snapshots /snapshots && ok ||
      bad "$how: member $m resumed differs"
  done
done

# 5. a finished ensemble reruns nothing; a changed plan in its folder is refused
timeout 120 "$exe" ensemble plan.ini -o one > again.out 2>&1 && grep -q ", 0 to run" again.out && ok ||
  bad "rerun of a finished ensemble: $(head -1 again.out)"
cmp -s one/ensemble.csv two/ensemble.csv && ok || bad "the rerun changed ensemble.csv"
sed 's/0.5, 0.7 km\/s/0.5, 0.8 km\/s/' plan.ini > changed.ini
expect 2 "one/members/00003 was written by another configuration" -- "$exe" ensemble changed.ini -o one

# 6. a member that fails is recorded, the others run
cat > fail.ini <<INI
[ensemble]
base = small.ini
seeds = 1, 2
[vary]
run.max_steps = 20, 100000
INI
timeout 300 "$exe" ensemble fail.ini -o fail > fail.out 2>&1 && ok || bad "an ensemble with failing members exits 0: $(tail -3 fail.out)"
python3 - fail/ensemble.json <<'PY' && ok || bad "failures recorded: $(cat fail/ensemble.json | head -30)"
import json, sys
a = json.load(open(sys.argv[1]))
assert a["done"] == 2 and a["failed"] == 2, a
assert all("max_steps reached" in f["error"] for f in a["failures"]), a["failures"]
assert [f["member"] for f in a["failures"]] == [0, 1]
PY
grep -q '^0,0,20,1,failed,.*max_steps reached' fail/ensemble.csv && ok || bad "ensemble.csv: the failed row: $(sed -n 2p fail/ensemble.csv | cut -c1-200)"

# 7. a Sobol sample over two ranges (job run): GSL's points, 1/2, 3/4, 1/4, 3/8 in each
cat > sobol.ini <<INI
[ensemble]
base = small.ini
job = run
sample = sobol 4
[range]
impact.up = 0.4..0.8 km/s
material.cv = 800..1200
INI
timeout 300 "$exe" ensemble sobol.ini -o sobol > sobol.out 2>&1 && ok || bad "sobol ensemble: $(tail -3 sobol.out)"
[ "$(cut -d, -f3,4 sobol/ensemble.csv | tail -n +2 | tr '\n' ' ')" = "0.6 km/s,1000 0.7 km/s,900 0.5 km/s,1100 0.55 km/s,950 " ] &&
  ok || bad "sobol points: $(cut -d, -f3,4 sobol/ensemble.csv | tr '\n' ' ')"
grep -q "potency_K_m2" sobol/ensemble.csv && [ -s sobol/members/00002/out/reduce/metrics.json ] && ok ||
  bad "job run: reduced metrics"

# 8. Slurm: the script runs the member its array task names; --gather
expect 0 "" -- "$exe" ensemble plan.ini -o slurm --slurm
grep -q '^#SBATCH --array=0-5$' slurm/ensemble.sbatch && ok || bad "sbatch array: $(grep array slurm/ensemble.sbatch)"
SLURM_ARRAY_TASK_ID=4 SLURM_CPUS_PER_TASK=1 timeout 120 bash slurm/ensemble.sbatch > task.out 2>&1 && ok ||
  bad "array task 4: $(cat task.out)"
[ "$(ls slurm/members)" = "00004" ] && grep -qE '"status":\s*"ok"' slurm/members/00004/member.json && ok ||
  bad "array task 4 ran member 4 only: $(ls slurm/members)"
"$exe" ensemble slurm --gather > gather.out 2>&1 && grep -q "1 done, 0 failed, 5 not finished" gather.out && ok ||
  bad "--gather: $(cat gather.out)"
grep -q '^4,1,0.7 km/s,2,ok,' slurm/ensemble.csv && grep -q '^0,0,0.5 km/s,1,missing,' slurm/ensemble.csv && ok ||
  bad "gathered csv: $(cut -c1-40 slurm/ensemble.csv)"
[ "$(grep '^4,' slurm/ensemble.csv)" = "$(grep '^4,' one/ensemble.csv)" ] && ok ||
  bad "member 4 under Slurm differs from the ensemble's"
"$exe" ensemble plan.ini -o slurm --member 4 > again4.out 2>&1 && grep -q "already finished" again4.out && ok ||
  bad "--member of a finished member: $(cat again4.out)"
"$exe" ensemble plan.ini -o slurm --slurm > /dev/null 2>&1 && grep -q '^#SBATCH --array=0-3,5$' slurm/ensemble.sbatch && ok ||
  bad "a second --slurm leaves out the finished: $(grep array slurm/ensemble.sbatch)"
expect 2 "--member 6: the plan has members 0..5" -- "$exe" ensemble plan.ini -o slurm --member 6
# a member running in one process is not run by another at the same time
"$exe" ensemble plan.ini -o lockt --member 0 > lock1.out 2>&1 &
first=$!
for _ in $(seq 400); do [ -e lockt/members/00000.tmp/config.hash ] && break; sleep 0.02; done
expect 1 "the member is still running in another process" -- "$exe" ensemble plan.ini -o lockt --member 0
wait "$first" && grep -q "member 00000 ok" lock1.out && ok || bad "the first --member 0: $(cat lock1.out)"
expect 2 "not an ensemble's folder" -- "$exe" ensemble "$work" --gather

# 9. the paper's Fig. 4 as an ensemble: [scale] diameter x [impact] up
# (log-spaced diameters) x [scale] cells_across, SGL only, on two ranks; its
# map is drawn at 16 cells across with all six 8 -> 16 pairs as its
# convergence, and its rates are bitwise those of hotspot study map (one
# process: the same 8-cell map, and 16-cell convergence runs at 400 m/s)
cat > mapplan.ini <<INI
[ensemble]
base = $src/examples/map.ini
job = collapse
models = sgl
threads = 1
[vary]
scale.diameter = 1e-8..1e-5 m log 3
impact.up = 400, 2000 m/s
scale.cells_across = 8, 16
INI
timeout 300 "${mpi[@]}" -np 2 "$exe" ensemble mapplan.ini -o emap > emap.out 2>&1 && ok ||
  bad "map ensemble: $(tail -3 emap.out)"
grep -q "map: emap/map.png, map.csv, convergence.csv, map.json (3 diameters x 2 velocities, 16 cells across)" emap.out &&
  grep -q "convergence 8 -> 16 cells across (6 points)" emap.out && ok || bad "map ensemble: its summary: $(grep -A4 '^map' emap.out)"
timeout 300 "$exe" study map -o smap --diameters 3 --ups 400,2000 --cells 8 run.threads=1 > smap.out 2>&1 && ok ||
  bad "study map: $(tail -3 smap.out)"
[ "$(grep ',400,' emap/convergence.csv)" = "$(tail -n +2 smap/convergence.csv)" ] && ok ||
  bad "map ensemble: the 8 and 16 cell rates at 400 m/s differ from study map's: $(cat emap/convergence.csv smap/convergence.csv)"
python3 - emap/map.csv emap/convergence.csv emap/map.json smap/map.csv <<'PY' && ok || bad "map ensemble: map.csv and map.json"
import csv, json, math, sys
em = list(csv.DictReader(open(sys.argv[1]))); conv = list(csv.DictReader(open(sys.argv[2])))
j = json.load(open(sys.argv[3])); sm = list(csv.DictReader(open(sys.argv[4])))
assert len(em) == 6 and "wall_s" not in em[0] and all(r["cells_across"] == "16" for r in em), em[0]
# the 8-cell rates of the ensemble are study map's, digit for digit
coarse = {(c["diameter_m"], c["up_m_s"]): c["rate_8_cells"] for c in conv}
assert len(coarse) == 6
for r in sm:
    assert coarse[(r["diameter_m"], r["up_m_s"])] == r["rate"], (r, coarse)
# the 16-cell map is the convergence file's fine column
for r in em:
    assert next(c for c in conv if (c["diameter_m"], c["up_m_s"]) == (r["diameter_m"], r["up_m_s"]))["rate_16_cells"] == r["rate"]
worst = max(abs(float(c["difference"])) for c in conv)
assert abs(j["convergence_max_rate_difference"] - worst) <= 1e-7 and j["convergence_points"] == 6, j
# each velocity's rise is held against its own pairs' largest change
for t in j["transition"]:
    own = max(abs(float(c["difference"])) for c in conv if float(c["up_m_s"]) == t["up_m_s"])
    assert abs(t["convergence_rate_change"] - own) <= 1e-7, (t, own)
PY
"$exe" ensemble mapplan.ini -o pmap --slurm > /dev/null 2>&1 && "$exe" ensemble mapplan.ini -o pmap --member 0 > pmap.out 2>&1 &&
  "$exe" ensemble pmap --gather > pgather.out 2>&1 &&
  grep -q "map: not drawn: 11 of its 12 members have not finished, or failed" pgather.out &&
  [ ! -e pmap/map.csv ] && ok || bad "a map ensemble's partial gather: $(cat pgather.out)"

check_report test_ensemble
