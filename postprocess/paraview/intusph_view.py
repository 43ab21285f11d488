"""intusph_view.py: an intusph run in ParaView, coloured by phase name.

    pvpython intusph_view.py RUNDIR [--time T] [--screenshot PNG] [--describe JSON]
    paraview --script=intusph_view.py      (then RUNDIR from INTUSPH_RUN; or Python Shell > Run Script)

Loads RUNDIR/output/particles.pvd (one .vtu or a distributed run's .pvtu per output time),
draws the particles as discs one spacing across (params.yaml's `spacing`), coloured by phase
with the phase names of the files' `phase_names` field data as categories, writes the time in
a corner, and looks at a 2-D run along y (its x-z plane). --screenshot PNG renders the time
asked for (default the last) to PNG; --describe JSON writes what ParaView read: the times,
the point and field arrays with their types, the point count of each time and the phase
names, so that a script can check it.

ParaView's Python modules: Debian's python3-paraview. Where it cannot be installed beside
python3-vtk9 (they conflict, and intusph builds against the latter), unpack it in a folder and
name that folder's dist-packages in INTUSPH_PARAVIEW_PYTHONPATH: it is put first on sys.path.
"""
import argparse
import json
import os
import sys

for _path in reversed([p for p in os.environ.get("INTUSPH_PARAVIEW_PYTHONPATH", "").split(os.pathsep) if p]):
    sys.path.insert(0, _path)

from paraview import servermanager  # noqa: E402
from paraview.simple import (AnnotateTime, ColorBy, GetActiveViewOrCreate, GetAnimationScene,  # noqa: E402
                             GetColorTransferFunction, GetScalarBar, OpenDataFile, Render,
                             SaveScreenshot, Show, UpdatePipeline)

# Phase colours (ColorBrewer Set1 without the yellow): distinct on a white background.
PHASE_COLOURS = [(0.216, 0.494, 0.722), (0.894, 0.102, 0.110), (0.302, 0.686, 0.290),
                 (0.596, 0.306, 0.639), (1.000, 0.498, 0.000), (0.651, 0.337, 0.157)]


def run_spacing(run):
    """params.yaml's spacing and dimension, read without a YAML library (pvpython has none)."""
    values = {}
    with open(os.path.join(run, "params.yaml")) as f:
        for line in f:
            if ":" in line and not line.startswith(" "):
                key, _, value = line.partition(":")
                values[key.strip()] = value.strip()
    try:
        return float(values["spacing"]), int(values["dimension"])
    except (KeyError, ValueError):
        raise SystemExit(f"intusph_view: {run}/params.yaml: no spacing or dimension (not an intusph run?)")


def field_strings(dataset, name):
    array = dataset.GetFieldData().GetAbstractArray(name)
    if array is None:
        return []
    return [array.GetValue(k) for k in range(array.GetNumberOfValues())]


def open_run(run):
    pvd = os.path.join(run, "output", "particles.pvd")
    if not os.path.isfile(pvd):
        raise SystemExit(f"intusph_view: {pvd}: not found (run intusph-sph on {run} first)")
    return OpenDataFile(pvd)


def fetch(reader, time):
    reader.UpdatePipeline(time)
    data = servermanager.Fetch(reader)
    # A .pvtu series comes back as a multiblock of pieces with some readers: use the first leaf.
    while data is not None and data.IsA("vtkMultiBlockDataSet") and data.GetNumberOfBlocks() > 0:
        data = data.GetBlock(0)
    return data


def describe(reader, times):
    out = {"times": list(times), "points": [], "point_arrays": {}, "field_arrays": {}, "phase_names": [],
           "time_values": []}
    for t in times:
        data = fetch(reader, t)
        out["points"].append(int(data.GetNumberOfPoints()))
        values = data.GetFieldData().GetArray("TimeValue")
        out["time_values"].append(float(values.GetValue(0)) if values is not None else None)
        if t == times[-1]:
            pd, fd = data.GetPointData(), data.GetFieldData()
            for k in range(pd.GetNumberOfArrays()):
                a = pd.GetArray(k)
                out["point_arrays"][a.GetName()] = a.GetDataTypeAsString()
            for k in range(fd.GetNumberOfArrays()):
                a = fd.GetAbstractArray(k)
                out["field_arrays"][a.GetName()] = a.GetDataTypeAsString()
            out["phase_names"] = field_strings(data, "phase_names")
    return out


def show(run, reader, time, spacing, dimension):
    view = GetActiveViewOrCreate("RenderView")
    view.ViewTime = time
    if hasattr(view, "UseColorPaletteForBackground"):  # ParaView 5.10 and later
        view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0
    display = Show(reader, view)
    display.SetRepresentationType("Point Gaussian")
    display.ShaderPreset = "Plain circle"
    display.GaussianRadius = 0.5 * spacing
    ColorBy(display, ("POINTS", "phase"))
    names = field_strings(fetch(reader, time), "phase_names")
    lut = GetColorTransferFunction("phase")
    lut.InterpretValuesAsCategories = 1
    annotations, colours = [], []
    for k, name in enumerate(names or ["phase 0"]):
        annotations += [str(k), name]
        colours += list(PHASE_COLOURS[k % len(PHASE_COLOURS)])
    lut.Annotations = annotations
    lut.IndexedColors = colours
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.Title = "phase"
    clock = AnnotateTime(Format="t = {time:.4g} s")
    clock_display = Show(clock, view)
    clock_display.Color = [0, 0, 0]
    clock_display.WindowLocation = "Upper Left Corner"
    view.ResetCamera()
    if dimension == 2:  # the x-z plane, z up
        focal = view.CameraFocalPoint
        view.CameraPosition = [focal[0], focal[1] - 10.0, focal[2]]
        view.CameraViewUp = [0, 0, 1]
        view.CameraParallelProjection = 1
        view.ResetCamera()
    Render(view)
    return view


def main(argv=None):
    parser = argparse.ArgumentParser(prog="intusph_view.py", description=__doc__.splitlines()[0])
    parser.add_argument("run", nargs="?", default=os.environ.get("INTUSPH_RUN"),
                        help="run directory (default: $INTUSPH_RUN)")
    parser.add_argument("--time", type=float, help="time to show (s); default the last output")
    parser.add_argument("--screenshot", help="render to this PNG and exit")
    parser.add_argument("--resolution", default="800,600", help="screenshot size W,H (default 800,600)")
    parser.add_argument("--describe", help="write the times, arrays and point counts ParaView read as JSON")
    args = parser.parse_args(argv)
    if not args.run:
        parser.error("give RUNDIR (or set INTUSPH_RUN)")
    spacing, dimension = run_spacing(args.run)
    reader = open_run(args.run)
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    time = times[-1] if args.time is None else min(times, key=lambda t: abs(t - args.time))
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = time
    if args.describe:
        with open(args.describe, "w") as f:
            json.dump(describe(reader, times), f, indent=1)
    view = show(args.run, reader, time, spacing, dimension)
    if args.screenshot:
        w, h = (int(v) for v in args.resolution.split(","))
        SaveScreenshot(args.screenshot, view, ImageResolution=[w, h])
        print(f"intusph_view: {args.run} at t = {time:.4g} s -> {args.screenshot}")
    return 0


if __name__ == "__main__":
    # Returning, not sys.exit(): an exit from inside the script makes pvpython tear its render
    # window down after the X display, a GLXBadContext error and exit status 1 under Xvfb.
    main(sys.argv[1:] if "--" not in sys.argv else sys.argv[sys.argv.index("--") + 1:])
