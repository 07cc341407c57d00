#!/usr/bin/env bash
# Fuzz the parsers with libFuzzer (clang, AddressSanitizer and UBSan):
#   tests/fuzz/run.sh [SECONDS per target, default 30] [WORKDIR]
# Builds each target from the sources it reaches, runs it from the seed
# corpus in tests/fuzz/corpus/TARGET (copied: the tree's corpus stays as it
# is), and prints one line per target: executions and crashes. Exits 1 if
# any target crashed (its reproducer is kept in WORKDIR). CI runs it short;
# run it longer on demand (e.g. 600).
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
seconds=${1:-30}
work=${2:-$(mktemp -d)}
mkdir -p "$work"
work=$(cd "$work" && pwd)  # absolute: each target runs from its own crash folder
cc=${CLANG:-clang}
srcs="$root/src/core/error.c $root/src/core/units.c $root/src/core/keys.c $root/src/core/config.c
      $root/src/core/textfile.c $root/src/core/gsl_errors.c $root/src/core/rng.c $root/src/core/mesh.c
      $root/src/micro/distribution.c $root/src/micro/distribution_file.c $root/src/micro/pore_list.c"
flags="-g -O1 -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -DHOTSPOT_DATADIR=\"$root\"
       -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -I$root/include
       -I/usr/include/cjson"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=0
# The HDF5 readers' target reaches the solver (a checkpoint's state) and
# the microstructure's reader, whose file also holds the packing: the
# packing's C++ adapters are never called from it and are not built in
# (their symbols stay unresolved, which a non-PIE link allows).
h5_srcs="$(ls "$root"/src/core/*.c "$root"/src/micro/*.c "$root"/src/physics/*.c "$root"/src/solver/*.c)
         $root/src/io/h5.c $root/src/io/micro_h5.c $root/src/io/run_h5.c $root/src/io/run_read.c
         $root/src/io/checkpoint_h5.c $root/src/io/xdmf.c $root/src/run/memory.c"
h5_flags="-Wno-unknown-pragmas -fno-pie -no-pie -DHOTSPOT_VERSION=\"$(sed -n "s/.*version *: *'\([^']*\)'.*/\1/p" "$root/meson.build" | head -1)\"
          $(pkg-config --cflags hdf5 2> /dev/null || echo -I/usr/include/hdf5/serial)"
h5_libs="-Wl,--unresolved-symbols=ignore-in-object-files
         $(pkg-config --libs hdf5 2> /dev/null || echo -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5) -lz"
for target in config distribution table pore_list h5_readers; do
  exe="$work/fuzz_$target"
  if [ "$target" = h5_readers ]; then
    t_srcs=$h5_srcs t_flags=$h5_flags t_libs=$h5_libs
  else
    t_srcs=$srcs t_flags="" t_libs=""
  fi
  if ! $cc $flags $t_flags "$here/fuzz_$target.c" $t_srcs -o "$exe" $t_libs -lgsl -lgslcblas -linih -lm \
       > "$work/$target.build.log" 2>&1; then
    echo "fuzz $target: build failed ($(head -3 "$work/$target.build.log" | tr '\n' ' '))"
    failed=1
    continue
  fi
  mkdir -p "$work/corpus-$target" "$work/crash-$target"
  cp "$here/corpus/$target"/* "$work/corpus-$target/" 2> /dev/null  # h5_readers: none (bytes drive a writer)
  (cd "$work/crash-$target" && "$exe" -max_total_time="$seconds" -max_len=4096 -rss_limit_mb=2048 \
     -timeout=10 -print_final_stats=1 "$work/corpus-$target" > "$work/$target.log" 2>&1)
  rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$target.log" | grep -o '[0-9]*$')
  crashes=$(ls "$work/crash-$target" | grep -c '^\(crash\|leak\|timeout\|oom\)-')
  echo "fuzz $target: ${execs:-0} executions in ${seconds} s, $crashes crashes (exit $rc)"
  if [ "$rc" -ne 0 ] || [ "$crashes" -ne 0 ]; then
    failed=1
    grep -m 5 -E 'ERROR|SUMMARY|runtime error' "$work/$target.log"
  fi
done
exit $failed
