#!/usr/bin/env bash
# tests/paraview/paraview_test.sh BIN_DIR SOURCE_DIR: intusph's outputs opened in real ParaView
# (Debian's pvpython, under Xvfb). A one-process run and a 2-rank .pvtu run of a 2-D static
# drop are read and rendered by postprocess/paraview/intusph_view.py; check_paraview.py then
# compares what ParaView read with the run itself (times, arrays and their types, point
# counts, phase names) and looks for both phases' colours in the screenshots.
# ParaView's Python modules: pvpython on PATH, or the unpacked python3-paraview that
# .ci/install-deps puts in /opt/intusph-paraview (INTUSPH_PARAVIEW_ROOT elsewhere).
set -euo pipefail
source "$(dirname "$0")/../mpi/common.sh"
pv_root=${INTUSPH_PARAVIEW_ROOT:-/opt/intusph-paraview}
if [ -x "$pv_root/usr/bin/pvpython3.11" ]; then
  pvpython=("$pv_root/usr/bin/pvpython3.11")
  export INTUSPH_PARAVIEW_PYTHONPATH=$pv_root/usr/lib/python3/dist-packages
elif command -v pvpython >/dev/null; then
  pvpython=(pvpython)
else
  echo "paraview_test: no pvpython (run .ci/install-deps, which installs Debian's ParaView)" >&2
  exit 1
fi
command -v xvfb-run >/dev/null || { echo "paraview_test: no xvfb-run (package xvfb)" >&2; exit 1; }
case=$src/cases/static_drop_water_water_2d_dxR025/case.yaml
sets=(--set time.end=0.004 --set time.output_interval=0.002)
"$bin/intusph-gen" "$case" "${sets[@]}" -o "$work/one" >/dev/null
"$bin/intusph-sph" "$work/one" --quiet
"$bin/intusph-gen" "$case" "${sets[@]}" -o "$work/two" >/dev/null
"${mpi[@]}" -np 2 "$bin/intusph-sph" "$work/two" --quiet
for run in one two; do
  xvfb-run -a "${pvpython[@]}" "$src/postprocess/paraview/intusph_view.py" "$work/$run" \
    --describe "$work/$run.json" --screenshot "$work/$run.png" --resolution 600,450
done
"$py" "$(dirname "$0")/check_paraview.py" "$work/one" "$work/one.json" "$work/one.png" \
  "$work/two" "$work/two.json" "$work/two.png"
