#!/usr/bin/env bash
# tests/benchmark_test.sh BINDIR: cases/benchmark --quick runs end to end and prints one row
# per case and precision, with a bytes-per-particle number for the matched 3-D case. Nothing
# about its timings is asserted.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$(bash "$root/cases/benchmark" --quick --threads 1 --bin "$1")
echo "$out"
rows=$(echo "$out" | grep -cE '^\| [A-Za-z0-9_]+ \| [0-9]+ \| (double|float) \|')
[ "$rows" -eq 8 ] || { echo "expected 8 rows, got $rows" >&2; exit 1; }
for precision in double float; do
  echo "$out" | grep -qE "^\| dambreak_3d_dualsphysics \| 221017 \| $precision \| .* \| [0-9]+ \| 1 \|" ||
    { echo "no bytes per particle for the matched 3-D case in $precision" >&2; exit 1; }
done
