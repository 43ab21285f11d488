#!/usr/bin/env bash
# tests/python_package_test.sh BIN_DIR SOURCE_DIR: `pip install ./postprocess` works offline with
# Debian's setuptools (into a venv that sees Debian's numpy, matplotlib, yaml and vtk), and the
# installed package opens a dam-break run from another folder: the README's promise.
set -euo pipefail
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$src/postprocess" "$work/postprocess" # pip builds in the source folder: not in the checkout
rm -rf "$work/postprocess/intusph_post/__pycache__"
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
"$work/venv/bin/pip" install --quiet --no-build-isolation --no-index "$work/postprocess"
cd "$work"
"$bin/intusph-gen" --from-sphysics "$src/cases/dambreak_2d/Case1.txt" -o runs/dambreak_2d > /dev/null
"$bin/intusph-sph" runs/dambreak_2d --steps 3 --quiet
"$work/venv/bin/python" - <<'PY'
import os
import intusph_post
assert intusph_post.__file__.startswith(os.path.join(os.getcwd(), "venv")), intusph_post.__file__
run = intusph_post.open_run("runs/dambreak_2d")
assert run.summary["steps"] == 3, run.summary
assert list(run.diagnostics["step"]) == [0, 1, 2, 3] and run.diagnostics.unit("time") == "s"
last = run.snapshots[-1].read()
assert len(last["id"]) == run.summary["particles"]["total"], run.summary["particles"]
print(f"python package: {run}; last snapshot {len(last['id'])} particles, arrays {', '.join(sorted(last))}")
PY
"$work/venv/bin/intusph-post" --help > /dev/null
echo "python package: pip install ./postprocess and open_run work"
