#!/usr/bin/env bash
# The distributed option matrix (issue 31): every option of the schema that changes a
# neighbour pass, run on 2 and on 3 ranks, must end bit-for-bit the one-process run
# (diagnostics.csv byte for byte, and every field of the last snapshot). A small pairwise
# design over small 2-D cases, as the SPHysics reference matrix covers the original's options:
#
#   cell             base                       options
#   shepard_xsph     dam break (Wendland)       cubic kernel, Shepard every 10, XSPH 0.5, fixed dt
#   mls_kgc          dam break                  quadratic kernel, MLS every 7, kernel gradient
#                                               correction, DBC every 5 steps
#   gaussian_bcc     dam break                  Gaussian kernel, BCC lattice, predictor-corrector,
#                                               Shepard every 15
#   shift_sum_wu     bubble growth (insertion)  shifting (sum form), Wu's surface stress,
#                                               no-penetration, MLS every 10
#   shift_reservoir  bubble growth              shifting (difference form), cubic kernel, fixed dt,
#                                               a gas reservoir in place of the insertion
#   periodic_filter  Taylor-Green (periodic x,z) quadratic kernel, Shepard every 5, XSPH 0.3
#   periodic_kgc     Taylor-Green               Gaussian kernel, kernel gradient correction,
#                                               density summation (5.30)
#   sphysics_case1   SPHysics Case 1 (default)  the SPHysics clock, MLS every 30, cubic, DBC 1
#   sphysics_leaky   SPHysics matrix c13        check_limits and deactivation (6 particles out by
#                                               step 500, the stretch run here)
#
# Usage: option_matrix.sh BIN_DIR SOURCE_DIR
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"

dambreak="$src/cases/dambreak_2d_dualsphysics/case.yaml"
bubble="$src/cases/bubble_growth_2d_dxR020/case.yaml"
vortex="$src/cases/taylor_green_2d/case.yaml"
matrix="$src/tests/reference/sphysics2d-matrix"

cells=()
from_case() { # NAME CASE_YAML SETTINGS...
  local name=$1 yaml=$2
  shift 2
  local sets=()
  for s in "$@"; do sets+=(--set "$s"); done
  "$bin/intusph-gen" "$yaml" -o "$work/$name" "${sets[@]}" >/dev/null
  cells+=("$name")
}
from_answers() { # NAME ANSWER_FILE
  "$bin/intusph-gen" --from-sphysics "$2" -o "$work/$1" --format sphysics >/dev/null
  cells+=("$1")
}

from_case shepard_xsph "$dambreak" spacing=0.03 time.end=0.08 kernel=cubic \
  density_filter.type=shepard density_filter.interval=10 xsph_epsilon=0.5 time.variable_dt=false \
  time.dt_initial=5e-5
from_case mls_kgc "$dambreak" spacing=0.03 time.end=0.08 kernel=quadratic density_filter.type=mls \
  density_filter.interval=7 kernel_correction=gradient boundary.density_update_interval=5
from_case gaussian_bcc "$dambreak" spacing=0.03 time.end=0.08 kernel=gaussian lattice=bcc \
  time.scheme=predictor_corrector density_filter.type=shepard \
  density_filter.interval=15
from_case shift_sum_wu "$bubble" spacing=0.0025 time.end=0.004 shifting.concentration_gradient=sum \
  surface_tension_model=wu no_penetration.xi=1e-7 density_filter.type=mls density_filter.interval=10
from_case shift_reservoir "$bubble" spacing=0.0025 time.end=0.004 kernel=cubic time.variable_dt=false \
  time.dt_initial=2e-5 'insertion=[]' phases.1.reservoir_pressure=200
from_case periodic_filter "$vortex" time.end=0.02 kernel=quadratic density_filter.type=shepard \
  density_filter.interval=5 xsph_epsilon=0.3
from_case periodic_kgc "$vortex" time.end=0.02 kernel=gaussian kernel_correction=gradient \
  continuity=summation
from_answers sphysics_case1 "$src/cases/dambreak_2d/Case1.txt"
from_answers sphysics_leaky "$matrix/c13_leakytank_wendland_none_pc_art_bcc/answers.txt"

failed=0
for name in "${cells[@]}"; do
  steps=()
  # The SPHysics cells run a stretch of their run: Case 1 past its 6th filter pass, c13 past
  # its first deactivations.
  case $name in
  sphysics_case1) steps=(--steps 200) ;;
  sphysics_leaky) steps=(--steps 500) ;;
  esac
  "$bin/intusph-sph" "$work/$name" --quiet "${steps[@]}" >/dev/null
  for ranks in 2 3; do
    run="$work/$name.$ranks"
    rm -rf "$run" && cp -r "$work/$name" "$run"
    rm -rf "$run/output" "$run/checkpoint" "$run"/*.csv "$run/summary.json"
    if ! "${mpi[@]}" -np "$ranks" "$bin/intusph-sph" "$run" --quiet "${steps[@]}" >"$work/log" 2>&1; then
      echo "$name on $ranks ranks: the run failed"
      tail -3 "$work/log"
      failed=1
      continue
    fi
    if cmp -s "$work/$name/diagnostics.csv" "$run/diagnostics.csv" &&
      "$py" "$src/tests/mpi/compare_runs.py" "$work/$name" "$run" >"$work/compare" 2>&1; then
      echo "$name: $ranks ranks bit-identical to one ($(($(wc -l <"$run/diagnostics.csv") - 1)) diagnostics rows)"
    else
      echo "$name on $ranks ranks: DIFFERENT from one process"
      echo "  first differing diagnostics row (one process, then $ranks ranks):"
      diff <(tail -n +2 "$work/$name/diagnostics.csv") <(tail -n +2 "$run/diagnostics.csv") |
        grep '^[<>]' | sed -n '1p;/^>/{p;q}' || true
      "$py" "$src/tests/mpi/compare_runs.py" "$work/$name" "$run" 2>&1 | grep -v identical | head -5 || true
      failed=1
    fi
  done
done
exit $failed
