#!/usr/bin/env bash
# One cell of the SPHysics reference matrix (tests/reference/sphysics2d-matrix/CELL): the
# generator must reproduce the original's INDAT and IPART byte for byte, and the solver must
# agree with the original's stored snapshots within 1e-4 of the box, with the step count
# within 1 % and the same deactivated particles (intusph-post compare-sphysics --check).
# usage: sphysics_matrix.sh CELL_DIR BIN_DIR WORK_DIR
set -euo pipefail
cell=$1 bin=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
"$bin/intusph-gen" --from-sphysics "$cell/answers.txt" -o "$work/run" --format sphysics > /dev/null
cmp "$cell/INDAT" "$work/run/INDAT"
gzip -dc "$cell/IPART.gz" | cmp - "$work/run/IPART"
OMP_NUM_THREADS=1 "$bin/intusph-sph" "$work/run" --sphysics-output --no-vtu --quiet
"$bin/intusph-post" compare-sphysics "$work/run" "$cell" --check -o "$work/post"
rm -rf "$work"
