#!/bin/bash
# Whether a change of the solver leaves its results bitwise the same: runs
# a set of scenes with a reference binary (2 threads) and with a new one
# (1 and 2 threads) and compares every snapshot and the history with
# h5diff (no tolerance). Not part of the test suite (a few minutes); run
# it before keeping a change of the time step.
#   tests/dev/bitwise.sh REF_HOTSPOT NEW_HOTSPOT [WORKDIR]
set -u
ref=$1 new=$2 work=${3:-$(mktemp -d)}
here=$(cd "$(dirname "$0")/../.." && pwd)
ex=$here/examples
cases=(
  "pore-sgl|$ex/single-pore.ini|run.strength=sgl"
  "pore-hydro|$ex/single-pore.ini|run.strength=hydro"
  "slab-sgl|$ex/subgrid-dilute.ini|mesh.cell=20nm run.strength=sgl run.end=0.6ns"
  "slab-none-donor|$ex/subgrid-dilute.ini|mesh.cell=20nm run.strength=none run.remap=donor run.end=0.6ns"
  "slab-none-noplic|$ex/subgrid-dilute.ini|mesh.cell=20nm run.strength=none run.interfaces=none run.end=0.6ns"
  "paper-pore|$ex/paper-pore.ini|mesh.cell=4nm run.end=0.1ns"
  "spall|$ex/spall.ini|"
)
fail=0
for c in "${cases[@]}"; do
  IFS='|' read -r name cfg over <<<"$c"
  mkdir -p "$work/$name"
  # shellcheck disable=SC2086
  OMP_NUM_THREADS=2 "$ref" run "$cfg" -o "$work/$name/ref.h5" $over >/dev/null 2>"$work/$name/ref.err" ||
    { echo "$name: the reference run failed ($work/$name/ref.err)"; fail=1; continue; }
  for t in 1 2; do
    # shellcheck disable=SC2086
    OMP_NUM_THREADS=$t "$new" run "$cfg" -o "$work/$name/new$t.h5" $over >/dev/null 2>"$work/$name/new$t.err" ||
      { echo "$name: the new run failed on $t threads ($work/$name/new$t.err)"; fail=1; continue; }
    if h5diff "$work/$name/ref.h5" "$work/$name/new$t.h5" /snapshots /snapshots >/dev/null 2>&1 &&
       h5diff "$work/$name/ref.h5" "$work/$name/new$t.h5" /history /history >/dev/null 2>&1; then
      echo "$name, $t threads: bitwise the same"
    else
      echo "$name, $t threads: DIFFERS (h5diff $work/$name/ref.h5 $work/$name/new$t.h5)"; fail=1
    fi
  done
done
exit $fail
