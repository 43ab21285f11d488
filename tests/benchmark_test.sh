#!/usr/bin/env bash
# tests/benchmark_test.sh BINDIR: cases/benchmark --quick (and cases/benchmark-mpi --quick,
# cases/benchmark-thermal --quick)
# run end to end; the first prints one row
# per case and precision, with a bytes-per-particle number for the matched 3-D case. Nothing
# about its timings is asserted.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$(bash "$root/cases/benchmark" --quick --threads 1 --repeats 2 --bin "$1")
echo "$out"
rows=$(echo "$out" | grep -cE '^\| [A-Za-z0-9_]+ \| [0-9]+ \| (double|float) \|')
[ "$rows" -eq 8 ] || { echo "expected 8 rows, got $rows" >&2; exit 1; }
for precision in double float; do
  echo "$out" | grep -qE "^\| dambreak_3d_dualsphysics \| 221017 \| $precision \| .* \| [0-9]+ \| 1 \|" ||
    { echo "no bytes per particle for the matched 3-D case in $precision" >&2; exit 1; }
done

# cases/benchmark --contended: the two dam breaks in both precisions, 1 thread against 2, beside
# a busy loop that is gone afterwards.
out=$(bash "$root/cases/benchmark" --quick --contended --threads 2 --repeats 1 --bin "$1")
echo "$out"
rows=$(echo "$out" | grep -cE '^\| dambreak_[23]d_dualsphysics \| [0-9]+ \| (double|float) \| [0-9.e+]+, [0-9.e+]+ \| [0-9.e+]+, [0-9.e+]+ \| [0-9.e+]+, [0-9.e+]+ \| [0-9.]+ \|')
[ "$rows" -eq 4 ] || { echo "expected 4 contended rows, got $rows" >&2; exit 1; }
busy=$(echo "$out" | sed -n 's/.*(pid \([0-9]*\)).*/\1/p')
sleep 0.2
if [ -n "$busy" ] && kill -0 "$busy" 2> /dev/null; then
  echo "the busy loop (pid $busy) outlived cases/benchmark --contended" >&2
  kill "$busy"
  exit 1
fi

# cases/benchmark-mpi --quick: the two layouts, each with a speed, and the halo of the ranks.
out=$(bash "$root/cases/benchmark-mpi" --quick --steps 2 --repeats 1 --bin "$1")
echo "$out"
echo "$out" | grep -qE '^\| 1 rank x 2 threads \| [0-9.e+]+ \|' || { echo "no 1-rank row" >&2; exit 1; }
echo "$out" | grep -qE '^\| 2 ranks x 1 thread \| [0-9.e+]+ \| .* \| 0\.[0-9]+ \| [0-9.e+]+ \|$' ||
  { echo "no 2-rank row with its halo and bytes" >&2; exit 1; }

# cases/benchmark-thermal --quick: the three dam-break rows with their costs and the two melt
# rows with the implicit-against-explicit ratio.
out=$(bash "$root/cases/benchmark-thermal" --quick --threads 1 --bin "$1")
echo "$out"
for variant in "thermal off" "thermal on, conduction every step" "thermal on, rates held <= 10 steps"; do
  echo "$out" | grep -qE "^\| dambreak_3d_dualsphysics \| 221017 \| $variant \|" ||
    { echo "benchmark-thermal: no row '$variant'" >&2; exit 1; }
done
echo "$out" | grep -qE '^thermal terms on the matched 3-D dam break, rates held .*: [+-][0-9.]+ % wall time$' ||
  { echo "benchmark-thermal: no cost line" >&2; exit 1; }
echo "$out" | grep -qE '^implicit against explicit at 1e6 Pa s: [0-9.e+]+ times less wall time per simulated second$' ||
  { echo "benchmark-thermal: no implicit/explicit ratio" >&2; exit 1; }
