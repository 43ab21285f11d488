#!/usr/bin/env bash
# The distributed run against the one-process run (issue 17, item 6): the 2-D dam break,
# a 3-D static drop, a 2-D bubble growing by gas insertion (with shifting and surface
# tension; also in float), and the periodic Taylor-Green vortex, on 2 or 3 ranks, must end
# bit-for-bit the one-process run; so must a
# run checkpointed on 2 ranks and restarted on 3, and one checkpointed on 3 and restarted
# in one process; and the SPHysics files of a 2-rank run. Then the merge to the one-file layout, and the bad-input cases: more
# ranks than cell layers, and a checkpoint with a piece missing (one line, exit 2, no hang);
# 300 damaged copies of a 2-rank run merged (the PVTU/merge fuzzer, fixed seed);
# a breakdown in the middle of a step (exit 3, last_good.vtu and summary.json on ranks too).
# Usage: mpi_test.sh BIN_DIR SOURCE_DIR
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
compare() { "$py" "$src/tests/mpi/compare_runs.py" "$1" "$2"; }

case_run() { # NAME CASE_YAML SETTINGS...
  local name=$1 yaml=$2
  shift 2
  local sets=()
  for s in "$@"; do sets+=(--set "$s"); done
  "$bin/intusph-gen" "$yaml" -o "$work/$name" "${sets[@]}" >/dev/null
}

check() { # NAME RANKS: the run on RANKS ranks against the one-process run NAME
  local name=$1 ranks=$2
  rm -rf "$work/$name.$ranks"
  cp -r "$work/$name" "$work/$name.$ranks"
  rm -rf "$work/$name.$ranks/output" "$work/$name.$ranks/checkpoint"
  "${mpi[@]}" -np "$ranks" "$bin/intusph-sph" "$work/$name.$ranks" --quiet >"$work/log" 2>&1 ||
    { cat "$work/log"; exit 1; }
  echo "$name, $ranks ranks against 1:"
  grep "^mpi:" "$work/log" || true
  compare "$work/$name" "$work/$name.$ranks"
}

case_run dambreak "$src/cases/dambreak_2d_dualsphysics/case.yaml" spacing=0.03 time.end=0.03
case_run drop "$src/cases/static_drop_water_water_3d_dxR025/case.yaml" time.end=0.002
case_run bubble "$src/cases/bubble_growth_2d_dxR020/case.yaml" time.end=0.006
case_run periodic "$src/cases/taylor_green_2d/case.yaml" time.end=0.02
case_run float "$src/cases/bubble_growth_2d_dxR020/case.yaml" time.end=0.003 precision=float
for name in dambreak drop bubble periodic float; do
  "$bin/intusph-sph" "$work/$name" --quiet >/dev/null
done
check dambreak 2
check dambreak 3
check drop 2
check bubble 3
check periodic 3 # periodic in x and z: the halo wraps across the seam
check float 2
cmp "$work/bubble/bubble.csv" "$work/bubble.3/bubble.csv"
echo "bubble.csv: identical"

# --sphysics-output on 2 ranks (gathered on rank 0): every file byte for byte the same.
for r in 1 2; do
  rm -rf "$work/sphysics.$r" && cp -r "$work/dambreak" "$work/sphysics.$r"
  rm -rf "$work/sphysics.$r/output" "$work/sphysics.$r/checkpoint" "$work/sphysics.$r"/*.csv
  "${mpi[@]}" -np "$r" "$bin/intusph-sph" "$work/sphysics.$r" --sphysics-output --quiet >/dev/null
done
diff -r "$work/sphysics.1/sphysics" "$work/sphysics.2/sphysics"
echo "--sphysics-output on 2 ranks: $(ls "$work/sphysics.1/sphysics" | wc -l) files, identical"

# Checkpoint on 2 ranks, restart on 3; checkpoint on 3, restart in one process.
rm -rf "$work/restart" && cp -r "$work/bubble" "$work/restart"
rm -rf "$work/restart/output" "$work/restart/checkpoint" "$work/restart"/*.csv
"${mpi[@]}" -np 2 "$bin/intusph-sph" "$work/restart" --quiet --steps 120 >/dev/null
"${mpi[@]}" -np 3 "$bin/intusph-sph" "$work/restart" --quiet --restart --steps 120 >/dev/null
cp -r "$work/restart" "$work/pieces" # a 3-piece checkpoint, for the missing-piece case
"$bin/intusph-sph" "$work/restart" --quiet --restart >/dev/null
echo "bubble, restarted 2 -> 3 -> 1 ranks, against 1:"
compare "$work/bubble" "$work/restart"
cmp "$work/bubble/bubble.csv" "$work/restart/bubble.csv"

# A piece copied under another snapshot's name: the merge refuses with one line, writes nothing.
cp -r "$work/dambreak.3" "$work/swapped"
last=$(ls "$work/swapped/output/pieces" | sort | tail -n 1)
first=$(ls "$work/swapped/output/pieces" | sort | grep -v "^${last%_r*}_" | tail -n 1)
cp "$work/swapped/output/pieces/$first" "$work/swapped/output/pieces/${last%_r*}_r${first##*_r}"
set +e
"$bin/intusph-post" merge "$work/swapped" 2> "$work/swapped.err"
status=$?
set -e
[ "$status" -eq 2 ] && grep -q "a piece of another snapshot" "$work/swapped.err" &&
  ! ls "$work/swapped/output"/PART_*.vtu >/dev/null 2>&1 ||
  { echo "merge of a swapped piece: exit $status, $(cat "$work/swapped.err")"; exit 1; }
echo "merge: a piece of another snapshot refused, nothing written"

# The one-file layout: merge writes PART_nnnn.vtu with the same particles.
"$bin/intusph-post" merge "$work/dambreak.3"
ls "$work/dambreak.3/output"/PART_*.vtu >/dev/null
grep -q 'PART_0000.vtu' "$work/dambreak.3/output/particles.pvd"
compare "$work/dambreak" "$work/dambreak.3" >/dev/null
echo "merge: one-file layout matches"

# The PVTU/merge fuzzer, a short fixed-seed run on the 2-rank dam break's snapshots (damaged
# pieces, .pvtu and .pvd files): every outcome within the error policy (tests/fuzz/merge_fuzz.py).
"$py" "$src/tests/fuzz/merge_fuzz.py" "$work/dambreak.2" 60 --seed 1 --max-runs 300 \
  --findings "$work/merge-findings" --work "$work/merge-work"

# Bad input: more ranks than cell layers along the cut; a piece missing.
case_run tiny "$src/cases/bubble_growth_2d_dxR020/case.yaml" spacing=0.01 time.end=0.001
set +e
timeout 120 "${mpi[@]}" -np 6 "$bin/intusph-sph" "$work/tiny" --quiet >"$work/out" 2>&1
status=$?
set -e
cat "$work/out"
[ "$status" -eq 2 ] || { echo "too many ranks: exit $status, expected 2"; exit 1; }
[ "$(grep -c "error:" "$work/out")" -eq 1 ] || { echo "expected one error line"; exit 1; }
grep -q "ranks" "$work/out"
rm "$work/pieces/checkpoint/state.r0002.bin"
set +e
timeout 120 "${mpi[@]}" -np 2 "$bin/intusph-sph" "$work/pieces" --restart --quiet >"$work/out" 2>&1
status=$?
set -e
cat "$work/out"
[ "$status" -eq 2 ] || { echo "missing piece: exit $status, expected 2"; exit 1; }
grep -q "state.r0002.bin: missing" "$work/out"
# A breakdown in the middle of a step on ranks (a particle thrown out at 1e200 m/s: the next
# pass's grid would not fit): exit 3 on every rank with one line, last_good.vtu and
# summary.json written, as in one process; no MPI_Abort.
case_run thrown "$src/cases/hydrostatic_tank_2d/case.yaml"
"$py" - "$work/thrown/particles.vtu" <<'PY'
import sys, vtk
from vtk.util import numpy_support as ns
r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(sys.argv[1]); r.Update()
g = r.GetOutput(); kind = ns.vtk_to_numpy(g.GetPointData().GetArray("kind"))
k = max(i for i in range(len(kind)) if kind[i] == 0)  # the last fluid particle
g.GetPointData().GetArray("velocity").SetTuple3(k, 1e200, 0, 0)
w = vtk.vtkXMLUnstructuredGridWriter(); w.SetFileName(sys.argv[1]); w.SetInputData(g)
w.SetCompressorTypeToNone(); w.SetDataModeToAppended(); w.EncodeAppendedDataOff(); w.Write()
PY
set +e
timeout 120 "${mpi[@]}" -np 2 "$bin/intusph-sph" "$work/thrown" --steps 5 --quiet >"$work/out" 2>&1
status=$?
set -e
[ "$status" -eq 3 ] && [ "$(grep -c "run stopped: cell grid too large" "$work/out")" -eq 1 ] &&
  ! grep -q "MPI_ABORT" "$work/out" && [ -f "$work/thrown/output/last_good.vtu" ] &&
  grep -q '"exit_reason": "broke down"' "$work/thrown/summary.json" ||
  { cat "$work/out"; echo "thrown-out particle on 2 ranks: exit $status"; exit 1; }
echo "breakdown mid-step on 2 ranks: exit 3, one line, last_good.vtu and summary.json"
set +e
timeout 120 "${mpi[@]}" -np 3 "$bin/intusph-sph" --no-such-option >"$work/out" 2>&1
status=$?
set -e
[ "$status" -ne 0 ] && [ "$(grep -c "error:" "$work/out")" -eq 1 ] ||
  { cat "$work/out"; echo "a bad option: expected one error line from rank 0"; exit 1; }
echo "bad input: one line from rank 0, exit 2"
echo "mpi_test: all passed"
