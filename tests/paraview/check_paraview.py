"""Checks what ParaView read and drew (intusph_view.py --describe / --screenshot) against the
run itself, read with the intusph_post API: argv = (RUNDIR DESCRIBE.json SCREENSHOT.png)..."""
import ast
import json
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "postprocess"))
import intusph_post  # noqa: E402
from matplotlib import image  # noqa: E402

macro = os.path.join(here, "..", "..", "postprocess", "paraview", "intusph_view.py")
colours = next(ast.literal_eval(node.value) for node in ast.parse(open(macro).read()).body
               if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", "") == "PHASE_COLOURS")
# ParaView's names for the VTK types the solver writes.
expected_types = {"velocity": "double", "density": "double", "pressure": "double", "mass": "double",
                  "phase": "int", "kind": "unsigned char", "id": "long long", "free_surface": "int"}
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


args = sys.argv[1:]
for k in range(0, len(args), 3):
    run_dir, described, picture = args[k:k + 3]
    run = intusph_post.open_run(run_dir)
    seen = json.load(open(described))
    label = os.path.basename(run_dir) + (" (.pvtu, 2 ranks)" if run.snapshots[0].path.endswith(".pvtu") else " (.vtu)")
    times = [s.time for s in run.snapshots]
    check(np.allclose(seen["times"], times, rtol=1e-12, atol=0), f"{label}: ParaView's times {seen['times']} are the PVD's")
    check(np.allclose(seen["time_values"], times, rtol=1e-12, atol=0), f"{label}: each file's TimeValue field is its time")
    counts = [len(s.read()["id"]) for s in run.snapshots]
    check(seen["points"] == counts, f"{label}: point counts {seen['points']} (the files hold {counts})")
    for name, vtk_type in expected_types.items():
        check(seen["point_arrays"].get(name) == vtk_type,
              f"{label}: point array {name} read as {seen['point_arrays'].get(name)} (expected {vtk_type})")
    check(seen["field_arrays"].get("phase_names") == "string" and seen["field_arrays"].get("TimeValue") == "double",
          f"{label}: field arrays {seen['field_arrays']}")
    names = [run.phase_names[i] for i in sorted(run.phase_names)]
    check(seen["phase_names"] == names, f"{label}: phase names {seen['phase_names']} (params.yaml: {names})")
    rgb = image.imread(picture)[:, :, :3]
    for phase, name in enumerate(names):
        share = float(np.mean(np.all(np.abs(rgb - np.array(colours[phase])) < 0.04, axis=2)))
        check(share > 0.005, f"{label}: {100 * share:.1f} % of the screenshot in phase '{name}''s colour")
if failures:
    print(f"check_paraview: {len(failures)} failed")
    sys.exit(1)
print("check_paraview: every check passed")
