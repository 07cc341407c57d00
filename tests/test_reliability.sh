#!/usr/bin/env bash
# Issue 15's defects, each as a user would meet it: bad input is one line,
# exit 2 and nothing written, never a hang, a crash or a silently different
# answer. Every command runs under a timeout, so a hang fails the test.
set -u
here=$(cd "$(dirname "$0")" && pwd)
exe=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
source "$here/check.sh"
EXPECT_TIMEOUT=60
T="timeout 60"
nothing_written() {  # DIR LABEL
  [ -z "$(ls -A "$1")" ] && ok || bad "$2: something was written: $(ls -A "$1")"
}

cat > small.ini <<INI
[slab]
width = 1 um
height = 1.2 um
[pores]
distribution = $src/distributions/hns-damm.ini
porosity = 0.05
[mesh]
cell = 20 nm
INI
mkdir out

# 1. Empty, non-finite and overflowing values: one line naming file, line, key.
for key in width height; do
  sed "s/^$key = .*/$key =/" small.ini > empty_$key.ini
  expect 2 "empty_$key.ini:$(grep -n "^$key =" empty_$key.ini | cut -d: -f1): [slab] $key: empty value" -- "$exe" pack empty_$key.ini -o out/m.h5
done
sed "s/^porosity = .*/porosity =/" small.ini > empty_por.ini
expect 2 "empty_por.ini:6: [pores] porosity: empty value" -- "$exe" pack empty_por.ini -o out/m.h5
for kv in slab.width= pores.porosity= pores.d_min= run.cfl= impact.up= run.strength= pores.list= mesh.cell=' '; do
  expect 2 "command line: [${kv%%.*}] $(cut -d. -f2 <<<"${kv%%=*}"): empty value" -- "$exe" pack small.ini -o out/m.h5 "$kv"
done
expect 2 "overflows" -- "$exe" pack small.ini -o out/m.h5 impact.up='1e308 km/s'
expect 2 "not a number" -- "$exe" pack small.ini -o out/m.h5 impact.up=inf
expect 2 "not a number" -- "$exe" pack small.ini -o out/m.h5 slab.width=nan
expect 2 "[run] cfl: empty value" -- "$exe" run "$src/examples/single-pore.ini" -o out/r.h5 run.cfl=
expect 2 "[region.pore] r: empty value" -- "$exe" run "$src/examples/single-pore.ini" -o out/r.h5 region.pore.r=
expect 2 "[region.pore] cx: empty value" -- "$exe" run "$src/examples/single-pore.ini" -o out/r.h5 region.pore.cx=
nothing_written out "empty values"
# a distribution file's empty value
printf '[distribution]\ntype = lognormal\nmedian =\nsigma_ln = 0.5\n' > empty.dist.ini
expect 2 "empty.dist.ini:3: [distribution] median: empty value" -- "$exe" sample empty.dist.ini -n 5

# The echoed configuration keeps unset keys as comments, and reads back.
$T "$exe" pack small.ini -o m.h5 > /dev/null && ok || bad "pack small.ini"
grep -q "^; d_min (unset)" m.config.ini && ok || bad "unset key echoed as a comment: $(grep d_min m.config.ini)"
grep -q "= *$" m.config.ini && bad "empty value echoed: $(grep '= *$' m.config.ini)" || ok
$T "$exe" pack m.config.ini -o again.h5 > /dev/null && ok || bad "pack reads its own echo"
cmp -s m.pores.csv again.pores.csv && ok || bad "the echo packs the same pores"

# 2. Long lines parse whole or are refused; line numbers stay right.
long=$(printf 'x%.0s' $(seq 1 300))
{ echo "[pores]"; echo "; $long seed = 9"; echo "seed = 3 ; $long seed = 7"; } > long.ini
cat small.ini long.ini > long2.ini
$T "$exe" pack long2.ini -o long.h5 > /dev/null && ok || bad "pack with long comments"
grep -q "^seed = 3$" long.config.ini && ok || bad "long comments set nothing: $(grep '^seed' long.config.ini)"
{ cat small.ini; echo "; $long"; echo "; $long"; echo "bogus line"; } > badline.ini
expect 2 "badline.ini:11: malformed line" -- "$exe" pack badline.ini -o out/m.h5
{ cat small.ini; echo "seed = 3 $long"; } > toolong.ini
expect 2 "toolong.ini:9: line longer than" -- "$exe" pack toolong.ini -o out/m.h5
# a pore list: a long comment line must not add a pore
{ echo "x_um,y_um,d_um"; echo "0.5,0.5,0.2"; echo "# $long $long,0.2,0.2,0.1"; } > pores.csv
$T "$exe" pack small.ini pores.list=pores.csv -o list.h5 > /dev/null && ok || bad "pack a pore list with a long comment"
[ "$(tail -n +2 list.pores.csv | wc -l)" -eq 1 ] && ok || bad "long comment added pores: $(cat list.pores.csv)"
{ echo "x_um,y_um,d_um"; echo "0.5,0.5,0.2 junk"; } > junk.csv
expect 2 "junk.csv:2: expected x,y,d" -- "$exe" pack small.ini pores.list=junk.csv -o out/m.h5
{ echo "x_um,y_um,d_um"; echo "0.5,0.5,0.2"; printf '0.5,0.5,%08000d\n' 1; } > huge.csv
expect 2 "huge.csv:3: line longer than" -- "$exe" pack small.ini pores.list=huge.csv -o out/m.h5
nothing_written out "long lines"

# 3. A mixture with a monodisperse part samples (GSL aborted the program).
printf '[distribution]\ntype = mixture\nparts = %s, %s\nweights = 0.3, 0.7\n' \
  "$src/distributions/monodisperse-100nm.ini" "$src/distributions/parts/fine-50nm.ini" > atom.ini
$T "$exe" sample atom.ini -n 2000 --seed 2 > atom.csv 2> atom.err && ok || bad "sample an atom mixture: $(cat atom.err)"
n_atom=$(grep -c '^1.0000000000000001e-07$\|^1e-07$' atom.csv)
[ "$n_atom" -gt 500 ] && [ "$n_atom" -lt 700 ] && ok || bad "atom drawn $n_atom of 2000 (expected ~600): $(head -3 atom.csv)"
# a weight with trailing junk is refused, naming the key
printf '[distribution]\ntype = mixture\nparts = %s, %s\nweights = 0.3, 0.7x\n' \
  "$src/distributions/monodisperse-100nm.ini" "$src/distributions/parts/fine-50nm.ini" > wjunk.ini
expect 2 "wjunk.ini:4: [distribution] weights" -- "$exe" sample wjunk.ini -n 2

# 4. Outputs are all or nothing.
# a file-size limit (SIGXFSZ ignored: writes fail with EFBIG): exit 1, nothing
# moved into place, no temporary file left, whatever the limit
for L in 8 32 64; do
  rm -rf lim && mkdir lim
  (ulimit -f $L; trap '' XFSZ; $T "$exe" pack small.ini -o lim/m.h5 > /dev/null 2> lim.err; echo $? > lim.rc)
  rc=$(cat lim.rc)
  if [ "$rc" -eq 0 ]; then
    for f in m.h5 m.xdmf m.pores.csv m.sizes.csv m.config.ini m.slab.png m.sizes.png; do
      [ -s "lim/$f" ] || bad "limit $L: exit 0 without lim/$f"
    done
    ok
  else
    [ "$rc" -eq 1 ] && ok || bad "limit $L: exit $rc ($(cat lim.err))"
    nothing_written lim "file-size limit $L KiB"
  fi
done
# an output's final name is a folder: nothing moves, the old outputs stay
rm -rf keep && mkdir keep
$T "$exe" pack small.ini -o keep/m.h5 > /dev/null && ok || bad "pack into keep/"
cp keep/m.pores.csv old.pores.csv
rm keep/m.sizes.png && mkdir keep/m.sizes.png
expect 1 "keep/m.sizes.png: is a folder" -- "$exe" pack small.ini -o keep/m.h5 pores.seed=7
cmp -s keep/m.pores.csv old.pores.csv && ok || bad "a refused commit replaced m.pores.csv"
ls keep | grep -q part && bad "temporary files left in keep/: $(ls keep)" || ok
# SIGTERM and SIGINT stop a run at the end of its step: exit 3, one line,
# the temporary files removed and only the checkpoint left
# (test_checkpoint.sh restarts from it)
for sig in TERM INT; do
  rm -rf sig && mkdir sig
  $T "$exe" run "$src/examples/single-pore.ini" -o sig/r.h5 run.end=2ns > /dev/null 2> sig.err &
  pid=$!
  for _ in $(seq 1 100); do ls sig | grep -q part && break; sleep 0.1; done
  ls sig | grep -q part && ok || bad "SIG$sig: no temporary file appeared"
  kill -s $sig $pid
  wait $pid
  rc=$?
  [ "$rc" -eq 3 ] && [ "$(grep -c . sig.err)" -eq 1 ] && grep -q "stopped by SIG$sig" sig.err && ok ||
    bad "SIG$sig: exit $rc, expected 3 ($(cat sig.err))"
  [ "$(ls sig)" = "r.h5.checkpoint" ] && ok || bad "SIG$sig: left $(ls sig)"
done
# the same signal twice within a second (as timeout(1), which runs every
# command here, delivers it: to the child, then to its process group) is
# one stop
rm -rf sig && mkdir sig
# (the default slab on one thread: a step takes longer than the gap; run
# without timeout(1), which would relay the signals itself)
"$exe" run "$src/examples/hns-slab.ini" -o sig/r.h5 run.threads=1 > /dev/null 2> sig.err &
pid=$!
for _ in $(seq 1 100); do ls sig | grep -q part && break; sleep 0.1; done
kill -s TERM $pid
sleep 0.05
kill -s TERM $pid
wait $pid
rc=$?
[ "$rc" -eq 3 ] && [ "$(ls sig)" = "r.h5.checkpoint" ] && ok ||
  bad "SIGTERM twice within 50 ms: exit $rc, left $(ls sig), expected 3 and the checkpoint ($(cat sig.err))"
# a second signal before the step ends: the program ends at once, by the
# signal handled second (the kernel may deliver the pending two in either
# order; if the first won the race, exit 3 as above), and removes its
# temporary files
rm -rf sig && mkdir sig
$T "$exe" run "$src/examples/single-pore.ini" -o sig/r.h5 run.end=2ns > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 100); do ls sig | grep -q part && break; sleep 0.1; done
kill -s TERM $pid
kill -s INT $pid
wait $pid
rc=$?
{ [ "$rc" -eq 130 ] || [ "$rc" -eq 143 ] || [ "$rc" -eq 3 ]; } && ok ||
  bad "SIGTERM then SIGINT: exit $rc, expected 130 or 143 (or 3)"
ls sig | grep -q part && bad "SIGTERM then SIGINT: temporary files left: $(ls sig)" || ok
# SIGKILL leaves a temporary file; the next command writing there removes it
rm -rf sig && mkdir sig
"$exe" run "$src/examples/single-pore.ini" -o sig/r.h5 run.end=2ns > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 100); do ls sig | grep -q part && break; sleep 0.1; done
kill -KILL $pid
wait $pid 2> /dev/null
ls sig/r.h5.part$pid > /dev/null 2>&1 && ok || bad "SIGKILL left no temporary file to clean (test broken)"
$T "$exe" run "$src/examples/single-pore.ini" -o sig/r.h5 run.end=5ps > /dev/null 2>&1 && ok || bad "run after SIGKILL"
ls sig | grep -q part && bad "stale temporary files: $(ls sig)" || ok

# a commit killed part-way leaves FINAL.old<PID> (the previous file): the next
# command writing FINAL removes it, or puts it back when FINAL is missing
rm -rf stale && mkdir stale
$T "$exe" pack small.ini -o stale/m.h5 > /dev/null && ok || bad "pack into stale/"
cp stale/m.pores.csv stale/m.pores.csv.old99999999
mv stale/m.xdmf stale/m.xdmf.old99999999
touch stale/m.h5.part99999999
$T "$exe" pack small.ini -o stale/m.h5 > /dev/null && ok || bad "pack over stale files"
ls stale | grep -q 'old\|part' && bad "stale files left: $(ls stale)" || ok
[ -s stale/m.xdmf ] && ok || bad "m.xdmf missing"

# 5. A run that did not finish says so when reduced (the damaged files:
# test_run_file).
$T "$exe" run "$src/examples/single-pore.ini" -o failed.h5 run.max_steps=3 > /dev/null 2>&1
[ $? -eq 1 ] && ok || bad "a run stopped by max_steps exits 1"
$T "$exe" reduce failed.h5 -o failed-reduce > /dev/null 2> failed.err && ok || bad "reduce a failed run: $(cat failed.err)"
grep -q "warning: failed.h5: the run did not finish (failed: .*max_steps" failed.err && ok || bad "reduce warns of the failed run: $(cat failed.err)"
grep -Eq '"complete":[[:space:]]*false' failed-reduce/metrics.json && ok || bad "metrics.json says complete false"

# 6. Memory is estimated before work starts, and a job over the limit is
# refused before any sampling (it ran 94 s to 4.2 GB before this check; the
# timeout of expect catches a relapse).
expect 2 "the microstructure needs about" -- "$exe" pack small.ini -o out/m.h5 slab.width=1cm slab.height=1m mesh.cell=10um
expect 2 "[slab] width and height, [mesh] cell" -- "$exe" pack small.ini -o out/m.h5 slab.width=1cm slab.height=1m mesh.cell=2.5mm
expect 2 "more than [run] memory_limit = 0.001 GB" -- "$exe" run "$src/examples/single-pore.ini" -o out/r.h5 run.memory_limit=1MB
expect 2 "unknown unit 'parsec'" -- "$exe" pack small.ini -o out/m.h5 run.memory_limit='1 parsec'
nothing_written out "memory limits"
$T "$exe" pack small.ini -o mem.h5 run.memory_limit=1GB > /dev/null && ok || bad "a job under the limit runs"

# 7. Folders, devices and self-overwriting outputs.
expect 2 "is a folder" -- "$exe" pack /tmp -o out/m.h5
expect 2 "not a regular file" -- "$exe" pack small.ini pores.distribution=/dev/urandom -o out/m.h5
expect 2 "not a regular file" -- "$exe" sample /dev/zero -n 3
expect 2 "empty output name" -- "$exe" pack small.ini -o ""
expect 2 "names a folder" -- "$exe" pack small.ini -o out/
nothing_written out "folders and devices"
cp m.config.ini X.config.ini
expect 2 "would replace X.config.ini" -- "$exe" run X.config.ini -o X.h5 run.end=1ps
expect 2 "would replace X.config.ini" -- "$exe" pack X.config.ini -o X.h5
cmp -s X.config.ini m.config.ini && ok || bad "the input was overwritten"
[ ! -e X.h5 ] && ok || bad "X.h5 written"

# --version: the version, the revision and each library, the ones with a
# pkg-config file at the version pkg-config reports
"$exe" --version > version.out 2>&1 && head -1 version.out | grep -Eq '^hotspot [0-9]+\.[0-9]+\.[0-9]+ \(revision [^)]+\), built for ' &&
  ok || bad "--version: $(cat version.out)"
for lib in GSL HDF5 CGAL OpenVDB inih PLplot cJSON OpenMP "Open MPI"; do
  grep -q "$lib [r0-9v]" version.out && ok || bad "--version lacks $lib: $(cat version.out)"
done
for pair in "GSL gsl" "PLplot plplot" "cJSON libcjson" "inih inih"; do
  set -- $pair
  v=$(pkg-config --modversion "$2" 2> /dev/null) || continue
  grep -Eq "$1 r?$v[,) ]" version.out && ok || bad "--version: $1 is not pkg-config's $v: $(cat version.out)"
done

check_report reliability
