#!/usr/bin/env bash
# Checkpoint and restart (issue 15, DESIGN §15): a run killed with SIGKILL
# (twice) or stopped with SIGTERM or SIGINT, then restarted with --restart,
# ends with the same snapshots and history, bitwise (h5diff, no
# tolerance), as a run never stopped; a stop exits 3 with one line and
# leaves only the checkpoint; a restart from another configuration, or
# without a checkpoint, is bad input; hotspot slab --restart keeps the
# completed run and continues the stopped one.
#   tests/test_checkpoint.sh HOTSPOT SOURCE_ROOT
set -u
here=$(cd "$(dirname "$0")" && pwd)
exe=$1
src=$2
work=$(mktemp -d)
trap 'kill -9 $(jobs -p) 2> /dev/null; rm -rf "$work"' EXIT
cd "$work" || exit 1
source "$here/check.sh"
EXPECT_TIMEOUT=300

cat > s.ini <<INI
[slab]
width = 4 um
height = 6 um
[pores]
distribution = $src/distributions/hns-damm.ini
porosity = 0.05
[mesh]
cell = 40 nm
[run]
strength = sgl
threads = 1
INI

# wait_for FILE PID: until FILE exists (true) or the process is gone (false)
wait_for() {
  while ! [ -e "$1" ]; do
    kill -0 "$2" 2> /dev/null || return 1
    sleep 0.05
  done
}

# same REF RUN LABEL: the snapshots and the history identical, bitwise
same() {
  if h5diff -q "$1" "$2" /snapshots /snapshots && h5diff -q "$1" "$2" /history /history; then
    ok
  else
    bad "$3: $2 differs from $1: $(h5diff "$1" "$2" /snapshots /snapshots | head -3)"
  fi
}

# leftovers LABEL: no temporary file and no checkpoint left
leftovers() {
  local left
  left=$(ls | grep -E '\.part[0-9]+$|\.old[0-9]+$|\.checkpoint$')
  [ -z "$left" ] && ok || bad "$1: left behind: $left"
}

timeout 300 "$exe" run s.ini -o ref.h5 > /dev/null || bad "the reference run failed"

# 1. SIGKILL after a checkpoint, twice (the second time during a restart),
# then a restart to the end.
"$exe" run s.ini -o k.h5 run.checkpoint=0.1s > /dev/null 2>&1 &
pid=$!
if wait_for k.h5.checkpoint $pid; then
  kill -9 $pid
  wait $pid 2> /dev/null
  step1=$(h5dump -a /state/step k.h5.checkpoint | grep -o '(0): [0-9.e+]*')
  "$exe" run s.ini -o k.h5 run.checkpoint=0.1s --restart > /dev/null 2>&1 &
  pid=$!
  # the next checkpoint is a later one than the first: wait until it is
  while kill -0 $pid 2> /dev/null &&
    [ "$(h5dump -a /state/step k.h5.checkpoint 2> /dev/null | grep -o '(0): [0-9.e+]*')" = "$step1" ]; do
    sleep 0.05
  done
  kill -9 $pid 2> /dev/null
  wait $pid 2> /dev/null
  [ -e k.h5.part$pid ] && ok || bad "SIGKILL: the killed restart left no part file (it ended first?)"
  expect 0 "" -- "$exe" run s.ini -o k.h5 --restart
  same ref.h5 k.h5 "SIGKILL twice, restart"
  leftovers "SIGKILL, restart"
else
  bad "SIGKILL: the run ended before its first checkpoint"
fi

# 2. SIGTERM: stop at the end of the step, exit 3, one line, only the
# checkpoint left; the restart on two threads.
"$exe" run s.ini -o t.h5 > t.out 2> t.err &
pid=$!
sleep 0.5
kill -TERM $pid
wait $pid
rc=$?
[ $rc -eq 3 ] && ok || bad "SIGTERM: exit $rc, expected 3 ($(cat t.err))"
grep -q "stopped by SIGTERM at step [0-9]*, t = .* ns; checkpoint t.h5.checkpoint written" t.err &&
  [ "$(grep -c . t.err)" -eq 1 ] && ok || bad "SIGTERM: message '$(cat t.err)'"
[ "$(ls t.*)" = "t.err
t.h5.checkpoint
t.out" ] && ok || bad "SIGTERM: left $(ls t.*)"
expect 0 "" -- "$exe" run s.ini -o t.h5 --restart run.threads=2
same ref.h5 t.h5 "SIGTERM, restart on 2 threads"
leftovers "SIGTERM, restart"

# 3. SIGINT, strength none (another state: no deviatoric stress history).
timeout 300 "$exe" run s.ini -o refn.h5 run.strength=none > /dev/null || bad "the run without strength failed"
"$exe" run s.ini -o i.h5 run.strength=none > /dev/null 2> i.err &
pid=$!
sleep 0.5
kill -INT $pid
wait $pid
rc=$?
[ $rc -eq 3 ] && grep -q "stopped by SIGINT" i.err && ok || bad "SIGINT: exit $rc, '$(cat i.err)'"

# 4. Bad restarts: another configuration, no checkpoint; nothing written,
# the checkpoint kept.
expect 2 "i.h5.checkpoint: written by another configuration (the checkpoint's [run] 'strength = none' against [run] 'strength = sgl' this run's)" -- "$exe" run s.ini -o i.h5 --restart
expect 2 "i.h5.checkpoint: written by another configuration" -- "$exe" run s.ini -o i.h5 --restart run.strength=none run.cfl=0.3
expect 2 "nothing.h5.checkpoint: no checkpoint to restart from" -- "$exe" run s.ini -o nothing.h5 --restart
[ "$(ls i.* nothing.* 2> /dev/null)" = "i.err
i.h5.checkpoint" ] && ok || bad "bad restarts: left $(ls i.* nothing.* 2> /dev/null)"
expect 0 "" -- "$exe" run s.ini -o i.h5 --restart run.strength=none run.checkpoint=10min
same refn.h5 i.h5 "SIGINT, restart"
leftovers "SIGINT, restart"

# 5. The interval: a time, over zero.
expect 2 "[run] checkpoint" -- "$exe" run s.ini -o x.h5 run.checkpoint=0s
expect 2 "[run] checkpoint" -- "$exe" run s.ini -o x.h5 run.checkpoint=5km
expect 2 "[run] checkpoint: empty value" -- "$exe" run s.ini -o x.h5 run.checkpoint=

# 6. A fresh run over a stale checkpoint says so, runs afresh and removes it.
cp t.h5 f.h5.checkpoint 2> /dev/null
"$exe" run s.ini -o f.h5 > /dev/null 2> f.err
rc=$?
[ $rc -eq 0 ] && grep -q "f.h5.checkpoint is there: this run starts afresh" f.err && ok ||
  bad "fresh run over a checkpoint: exit $rc, '$(cat f.err)'"
leftovers "fresh run over a checkpoint"
# A checkpoint's part file of a process that died while writing it (a
# SIGKILL at that moment): the next run removes it, with or without
# checkpoints of its own.
dead=$(sh -c 'echo $$')
echo junk > g.h5.checkpoint.part$dead
expect 0 "" -- "$exe" run s.ini -o g.h5 run.end=0.05ns
leftovers "a dead process's checkpoint part file"

# 7. hotspot slab --restart: stopped during its sgl run, it keeps hydro.h5
# and continues sgl from the checkpoint, to the uninterrupted job's answer.
slab_args=(s.ini --subgrid off run.threads=1)
timeout 300 "$exe" slab "${slab_args[@]}" -o slab-ref > /dev/null || bad "the reference slab failed"
"$exe" slab "${slab_args[@]}" -o slab > /dev/null 2> slab.err &
pid=$!
if wait_for slab/hydro.h5 $pid; then
  sleep 0.5
  kill -TERM $pid
fi
wait $pid
rc=$?
[ $rc -eq 3 ] && [ -e slab/sgl.h5.checkpoint ] && ok || bad "slab SIGTERM: exit $rc, '$(cat slab.err)'"
timeout 300 "$exe" slab "${slab_args[@]}" -o slab --restart > slab.out 2>&1 || bad "slab --restart failed: $(tail -2 slab.out)"
grep -q "slab/hydro.h5 kept (complete, same configuration)" slab.out && ok || bad "slab --restart did not keep hydro.h5: $(cat slab.out)"
same slab-ref/sgl.h5 slab/sgl.h5 "slab --restart"
# the same answer: compare.json alike but for the file names in it
diff <(grep -v '"file":' slab-ref/compare.json) <(grep -v '"file":' slab/compare.json) > /dev/null &&
  ok || bad "slab --restart: compare.json differs"
[ -z "$(ls slab | grep -E 'part[0-9]+$|checkpoint$')" ] && ok || bad "slab --restart: left $(ls slab)"

check_report test_checkpoint
