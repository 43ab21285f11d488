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
command -v Xvfb >/dev/null || { echo "paraview_test: no Xvfb (package xvfb)" >&2; exit 1; }
# One X server for both runs, on a display nobody holds, up before the first client: back to
# back, xvfb-run -a could hand the second run a display whose previous server was still going
# away ("bad X server connection", about one run in three).
display=99
while [ -e "/tmp/.X$display-lock" ] || [ -e "/tmp/.X11-unix/X$display" ]; do display=$((display + 1)); done
Xvfb ":$display" -screen 0 1280x1024x24 -nolisten tcp > "$work/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 100); do [ -S "/tmp/.X11-unix/X$display" ] && break; sleep 0.1; done
[ -S "/tmp/.X11-unix/X$display" ] || { echo "paraview_test: Xvfb :$display did not start: $(cat "$work/xvfb.log")" >&2; exit 1; }
export DISPLAY=":$display"
case=$src/cases/static_drop_water_water_2d_dxR025/case.yaml
sets=(--set time.end=0.004 --set time.output_interval=0.002)
"$bin/intusph-gen" "$case" "${sets[@]}" -o "$work/one" >/dev/null
"$bin/intusph-sph" "$work/one" --quiet
"$bin/intusph-gen" "$case" "${sets[@]}" -o "$work/two" >/dev/null
"${mpi[@]}" -np 2 "$bin/intusph-sph" "$work/two" --quiet
# On this machine about one X connection in four fails at random ("bad X server connection",
# measured with plain XOpenDisplay against an idle Xvfb: 48 of 200): a run that fails so is
# tried again, up to five times; any other failure fails the test at once.
for run in one two; do
  for attempt in 1 2 3 4 5; do
    status=0
    "${pvpython[@]}" "$src/postprocess/paraview/intusph_view.py" "$work/$run" \
      --describe "$work/$run.json" --screenshot "$work/$run.png" --resolution 600,450 \
      > "$work/$run.log" 2>&1 || status=$?
    [ "$status" -eq 0 ] && break
    if ! grep -q "bad X server connection" "$work/$run.log" || [ "$attempt" -eq 5 ]; then
      grep -v "^ *[0-9][0-9]* *0x" "$work/$run.log" >&2
      echo "paraview_test: pvpython on $run failed (exit $status, attempt $attempt)" >&2
      exit 1
    fi
    echo "paraview_test: $run: no X connection (attempt $attempt), trying again"
  done
  cat "$work/$run.log"
done
"$py" "$(dirname "$0")/check_paraview.py" "$work/one" "$work/one.json" "$work/one.png" \
  "$work/two" "$work/two.json" "$work/two.png"
