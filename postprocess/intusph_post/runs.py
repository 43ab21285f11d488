"""Reading runs: snapshots and VTU files, params.yaml and the run's case.yaml (the geometry and
phases every tool reads from the run, never a default that fits one case), the SPHysics text
formats, and writing CSV and PNG outputs."""
import csv
import os
import re
import shlex
import xml.etree.ElementTree as ET

import math

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


class PostError(Exception):
    """Bad input: a run, file or option this tool cannot use (exit status 2)."""


class OutputError(PostError):
    """An output that could not be written: an unwritable folder, a full disk (exit status 4)."""


# VTK reports a damaged file on stderr through its own coloured log line; the readers below
# catch the message instead and raise it as one PostError line.
vtk.vtkObject.GlobalWarningDisplayOff()
if hasattr(vtk, "vtkLogger"):
    vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_OFF)


class _VtkErrors:
    """Collects the error messages a VTK object raises (ErrorEvent) while it runs."""

    def __init__(self, obj):
        self.messages = []
        obj.AddObserver("ErrorEvent", self)
        obj.AddObserver("WarningEvent", self)

    def __call__(self, caller, event, data=None):
        self.messages.append(str(data or event))

    __call__.CallDataType = "string0"  # VTK passes the message text to the observer

    def first_line(self):
        text = next((m for m in self.messages if m.strip()), "")
        # VTK's text reads "ERROR: In ..., line N\nvtkXMLReader (0x...): the message": keep the message.
        lines = [line.strip() for line in text.splitlines() if line.strip()]
        message = lines[-1] if lines else text
        return message.split("): ", 1)[-1][:160]


def snapshots(run):
    """(time, path) of every VTU in RUNDIR/output/particles.pvd."""
    pvd = os.path.join(run, "output", "particles.pvd")
    if not os.path.exists(pvd):
        raise PostError(f"{pvd}: not found (run intusph-sph on {run} first)")
    try:
        root = ET.parse(pvd).getroot()
        found = [(float(d.get("timestep")), os.path.join(run, "output", d.get("file"))) for d in root.iter("DataSet")]
    except (ET.ParseError, TypeError, ValueError) as e:
        raise PostError(f"{pvd}: not a readable PVD file ({e})")
    if not found:
        raise PostError(f"{pvd}: lists no snapshots")
    return found


def read_grid(path):
    """The particles of a snapshot: a .vtu, or a distributed run's .pvtu over its pieces."""
    if not os.path.isfile(path):
        raise PostError(f"{path}: not found")
    reader = vtk.vtkXMLPUnstructuredGridReader() if path.endswith(".pvtu") else vtk.vtkXMLUnstructuredGridReader()
    errors = _VtkErrors(reader)
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if errors.messages or grid is None or grid.GetPoints() is None:
        cause = errors.first_line() or "truncated or damaged"
        raise PostError(f"{path}: not a readable particle file ({cause})")
    return grid


def read_vtu(path):
    """Points ('x', n x 3) and every point array of a snapshot, rows in id order (the pieces
    of a .pvtu come in rank order, so they are put back in the one-file order)."""
    grid = read_grid(path)
    data = grid.GetPointData()
    out = {"x": vtk_to_numpy(grid.GetPoints().GetData())}
    for name in ("velocity", "density", "pressure", "mass", "phase", "kind"):
        array = data.GetArray(name)
        if array is None:
            raise PostError(f"{path}: missing point array '{name}'")
        out[name] = vtk_to_numpy(array)
    for k in range(data.GetNumberOfArrays()):  # every other array: id, free_surface, temperature, ...
        array = data.GetArray(k)
        if array is not None and array.GetName() and array.GetName() not in out:
            out[array.GetName()] = vtk_to_numpy(array)
    ids = data.GetArray("id")
    if ids is not None:
        ids = vtk_to_numpy(ids)
        if len(ids) > 1 and (ids[1:] < ids[:-1]).any():
            order = ids.argsort(kind="stable")
            out = {k: v[order] for k, v in out.items()}
    return out


def read_params(run):
    """The few params.yaml values post-processing needs (flat keys), without a YAML library."""
    path = os.path.join(run, "params.yaml")
    values = {}
    if os.path.exists(path):
        for line in open(path):
            if ":" in line and not line.startswith(" "):
                key, _, value = line.partition(":")
                values[key.strip()] = value.strip()
    return values


def case_name(run):
    """The case a run directory holds (params.yaml's `case`), for figure titles."""
    name = read_params(run).get("case", "")
    return name or os.path.basename(os.path.normpath(run))


def phase_names(run):
    """Phase id -> name from params.yaml's phases list (without a YAML library)."""
    names, current = {}, None
    path = os.path.join(run, "params.yaml")
    if os.path.exists(path):
        for line in open(path):
            text = line.strip()
            if text.startswith("- name:"):
                current = text.split(":", 1)[1].strip()
            elif text.startswith("id:") and current is not None:
                names[int(text.split(":", 1)[1])] = current
                current = None
    return names


def out_dir(output, run):
    """Where a command writes: `output`, or RUNDIR/post by default (made if missing)."""
    path = output or os.path.join(run, "post")
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as e:
        raise OutputError(f"{path}: cannot make the output folder ({e.strerror})")
    if not os.access(path, os.W_OK):
        raise OutputError(f"{path}: the output folder is not writable")
    return path


def write_text(path, text):
    """Writes a file through a temporary name, renamed into place when complete: a failed
    write (a full disk) leaves the earlier file and raises OutputError."""
    tmp = path + ".part"
    try:
        with open(tmp, "w", newline="") as f:
            f.write(text)
        os.replace(tmp, path)
    except OSError as e:
        try:
            os.remove(tmp)
        except OSError:
            pass
        raise OutputError(f"{path}: cannot write ({e.strerror})")


def write_csv(path, header, rows):
    import io
    buffer = io.StringIO()
    w = csv.writer(buffer)
    w.writerow(header)
    w.writerows(rows)
    write_text(path, buffer.getvalue())


def analytic_header(path):
    """What an intusph-analytic CSV says about itself in its '#' lines: kind (the subcommand),
    first (the command's own first line, after 'intusph-analytic KIND: '), lines (every
    comment line after its '# '), command (the command line of the provenance line) and
    options (that command line's --flag value pairs)."""
    lines = []
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            lines.append(line[1:].strip())
    info = {"kind": "", "first": "", "lines": lines, "command": "", "options": {}}
    for line in lines:
        m = re.match(r"intusph-analytic (\S+?): (.*)", line)
        if m and not info["kind"]:
            info["kind"], info["first"] = m.group(1), m.group(2)
        m = re.match(r"provenance: .*?; command: (.*?); inputs: ", line)
        if m:
            info["command"] = m.group(1)
    try:
        words = shlex.split(info["command"])
    except ValueError:
        words = info["command"].split()
    if not info["kind"] and len(words) > 1 and words[0].endswith("intusph-analytic"):
        info["kind"] = words[1]
    for k, word in enumerate(words):
        if word.startswith("--"):
            value = words[k + 1] if k + 1 < len(words) and not words[k + 1].startswith("--") else True
            info["options"][word] = value
    return info


def analytic_kind(path):
    """The intusph-analytic command that wrote a CSV: from its first line, or its provenance."""
    return analytic_header(path)["kind"]


def analytic_array(source):
    """An intusph-analytic CSV's numbers as a 2-D array: its '#' lines (the command's own
    lines and the provenance line) and the column header skipped. source is a path or the
    CSV's lines."""
    if isinstance(source, str):
        with open(source) as f:
            lines = f.read().splitlines()
    else:
        lines = list(source)
    body = [line for line in lines if line and not line.startswith("#")]
    return np.loadtxt(body[1:], delimiter=",", ndmin=2)


def analytic_rows(path):
    """An intusph-analytic CSV as dict rows (its '#' header lines skipped)."""
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def group_by(rows, key):
    groups = {}
    for r in rows:
        groups.setdefault(r[key], []).append(r)
    return groups


def column(rows, name):
    return np.array([float(r[name]) for r in rows])


def _sphysics_file(folder, name):
    """folder/name, or folder/name.gz where the data are stored compressed (None if neither)."""
    for candidate in (os.path.join(folder, name), os.path.join(folder, name + ".gz")):
        if os.path.exists(candidate):
            return candidate
    return None


def _open_text(path):
    import gzip
    return gzip.open(path, "rt") if path.endswith(".gz") else open(path)


def read_part(path, columns):
    rows = np.loadtxt(path, ndmin=2)
    if rows.shape[1] != columns:
        raise PostError(f"{path}: expected {columns} columns, found {rows.shape[1]}")
    return rows


def read_indat(folder):
    """The INDAT values compare-sphysics needs: box, particle counts and h."""
    path = _sphysics_file(folder, "INDAT")
    if path is None:
        raise PostError(f"{folder}: no INDAT (the reference folder must hold the run's INDAT)")
    v = _open_text(path).read().split()
    if len(v) < 47:
        raise PostError(f"{path}: {len(v)} values, expected 47")
    return {"vlx": float(v[18]), "vlz": float(v[20]), "h": float(v[24]), "np": int(v[25]), "nb": int(v[26]),
            "periodic_x": int(float(v[5])) == 1, "lattice": int(float(v[8])), "dx": float(v[21])}


def periodic_period_x(indat, initial):
    """The original's period along x (getdata_2D): from the smallest boundary x to the largest
    plus vnorm_mass dx (1 on SC, 0.5 on BCC), in REAL*4; None when x is not periodic or there
    are no boundary rows. initial: the run's IPART rows (x in the first column)."""
    nb = indat["nb"]
    if not indat["periodic_x"] or nb == 0:
        return None
    x = initial[:nb, 0].astype(np.float32)
    vnorm = np.float32(0.5 if indat["lattice"] == 2 else 1.0)
    top = np.float32(x.max() + vnorm * np.float32(indat["dx"]))
    return float(top) - float(x.min())


def read_sphysics_log(path):
    """Snapshots and deactivations from an SPHysics log (the original's sph.out or
    run_stdout.log, or intusph's sphysics/sph.out, which copies its lines).

    Returns ({name: (itime, time)}, [(row, name of the first snapshot that shows it inactive)]).
    """
    snapshots, deactivated, pending, name, itime = {}, [], [], None, None
    for line in _open_text(path):
        words = line.split()
        if not words:
            continue
        if words[0].startswith("PART_") and len(words) == 1:
            name = words[0]
        elif line.strip().startswith("In poute_2D, itime ="):
            itime = int(words[-1])
            name = name or "EPART"
        elif line.strip().startswith("time, dt") and name is not None and itime is not None:
            snapshots[name] = (itime, float(words[2]))
            deactivated += [(row, name) for row in pending]
            pending, name, itime = [], None, None
        elif line.strip().startswith("Particle out of limits:"):
            pending.append(int(words[4]) - 1)  # the log counts rows from 1
    return snapshots, deactivated


def load_yaml(path):
    """A YAML file of a run (params.yaml, case.yaml) as Python values."""
    import yaml  # Debian's python3-yaml
    try:
        with open(path) as f:
            return yaml.safe_load(f)
    except OSError as e:
        raise PostError(f"{path}: cannot read ({e.strerror})")
    except yaml.YAMLError as e:
        raise PostError(f"{path}: not valid YAML ({str(e).splitlines()[0]})")


def point3(values, dimension):
    """A case's point ([x, z] in 2-D) in VTU coordinates (x, y, z)."""
    v = [float(a) for a in values]
    return np.array([v[0], 0.0, v[1]] if dimension == 2 else v)


def drop_geometry(run, phase=None):
    """The drop (or bubble) of a static-drop run, read from the run itself: its phase (the
    surface-tension partner of the phase the walls follow, unless named), sigma of that pair
    from params.yaml, the centre and radius of its circle or sphere in the run's case.yaml,
    and the domain box. Raises PostError naming what is missing."""
    prm = load_yaml(os.path.join(run, "params.yaml"))
    if not isinstance(prm, dict) or "phases" not in prm:
        raise PostError(f"{run}/params.yaml: not an intusph run's parameters")
    dim = int(prm["dimension"])
    pairs = prm.get("surface_tension") or []
    if phase is None:
        wall = (prm.get("boundary") or {}).get("phase")
        partners = [n for pair in pairs for n in pair["phases"] if n != wall]
        if len(set(partners)) != 1:
            raise PostError(f"{run}/params.yaml: cannot tell the drop's phase from the surface-tension pairs; "
                            "name it with --phase")
        phase = partners[0]
    sigmas = [float(pair["sigma"]) for pair in pairs if phase in pair["phases"]]
    case_file = os.path.join(run, "case.yaml")
    case = load_yaml(case_file) if os.path.exists(case_file) else {}
    shapes = [r for r in (case or {}).get("fluid", []) if r.get("phase") == phase and ("circle" in r or "sphere" in r)]
    geometry = dict(phase=phase, dimension=dim, sigma=sigmas[0] if len(sigmas) == 1 else None,
                    centre=None, radius=None,
                    domain_min=point3(prm["domain"]["min"], dim), domain_max=point3(prm["domain"]["max"], dim))
    if len(shapes) == 1:
        shape = shapes[0].get("circle") or shapes[0].get("sphere")
        geometry["centre"], geometry["radius"] = point3(shape["centre"], dim), float(shape["radius"])
    return geometry


def orifice_setting(run, gas=None):
    """The orifice case's numbers, read from the run: the gas phase (the reservoir phase of
    params.yaml, unless named), the liquid (its surface-tension partner) with its rho0, sigma of
    the pair, and the orifice radius (the hole of the case's plate). Returns a dict; a value
    the run does not hold is None."""
    prm = load_yaml(os.path.join(run, "params.yaml"))
    if not isinstance(prm, dict) or "phases" not in prm:
        raise PostError(f"{run}/params.yaml: not an intusph run's parameters")
    phases = prm["phases"]
    by_name = {ph["name"]: ph for ph in phases}
    if gas is None:
        reservoirs = [ph["name"] for ph in phases if "reservoir_pressure" in ph]
        if len(reservoirs) != 1:
            raise PostError(f"{run}/params.yaml: cannot tell the gas phase (no single reservoir phase); name it with --phase")
        gas = reservoirs[0]
    elif str(gas).isdigit():
        gas = next((ph["name"] for ph in phases if int(ph["id"]) == int(gas)), None)
    if gas not in by_name:
        raise PostError(f"{run}/params.yaml: no phase '{gas}'")
    pairs = [pair for pair in (prm.get("surface_tension") or []) if gas in pair["phases"]]
    liquid = [n for n in pairs[0]["phases"] if n != gas][0] if len(pairs) == 1 else None
    case_file = os.path.join(run, "case.yaml")
    case = load_yaml(case_file) if os.path.exists(case_file) else {}
    holes = [plate["hole"]["radius"] for plate in ((case or {}).get("walls") or {}).get("plates", []) if "hole" in plate]
    return dict(gas=gas, gas_id=int(by_name[gas]["id"]), liquid=liquid,
                rho=float(by_name[liquid]["rho0"]) if liquid else None,
                sigma=float(pairs[0]["sigma"]) if len(pairs) == 1 else None,
                orifice_radius=float(holes[0]) if len(holes) == 1 else None)


def conduction_setting(run, line):
    """What the half-space conduction reference needs, from the run: the wall face the line
    starts at (the face of `axis` held at a constant temperature: its coordinate and the
    direction into the fluid), the wall and initial temperatures (C) and the diffusivity
    k / (rho0 c) of the one conducting phase."""
    prm = load_yaml(os.path.join(run, "params.yaml"))
    where = f"{run}/params.yaml"
    thermal = prm.get("thermal") or {}
    if not thermal.get("enabled"):
        raise PostError(f"{where}: not a thermal run (thermal.enabled is false)")
    phases = [ph for ph in prm["phases"] if float(ph.get("conductivity", 0)) > 0]
    if len(phases) != 1:
        raise PostError(f"{where}: the erfc reference needs one conducting phase, found {len(phases)}")
    ph = phases[0]
    dim = int(prm["dimension"])
    name = line
    axes = "xz" if dim == 2 else "xyz"
    if name not in axes:
        raise PostError(f"{where}: a {dim}-D run has no {name} axis (its axes: {', '.join(axes)})")
    index = axes.index(name)
    for side, sign, bound in (("-", 1.0, "min"), ("+", -1.0, "max")):
        for wall in thermal.get("walls") or []:
            if name + side in wall.get("faces", []) and wall.get("type") == "constant":
                return dict(face=float(prm["domain"][bound][index]), direction=sign,
                            T_wall=float(wall["value"]), T0=float(thermal["initial_temperature"]),
                            alpha=float(ph["conductivity"]) / (float(ph["rho0"]) * float(ph["heat_capacity"])),
                            phase=ph["name"])
    raise PostError(f"{where}: no thermal.walls entry holds the {name}- or {name}+ face at a constant temperature")


def hydrostatic_setting(run, need_surface=True):
    """What a hydrostatic comparison needs, from the run: rho0 of the walls' phase, the magnitude of g, h, the
    floor (the domain's lower z) and the surface H (the one hydrostatic_surface among the
    fluid regions of the run's case.yaml; None when not needed and absent)."""
    prm = load_yaml(os.path.join(run, "params.yaml"))
    case_file = os.path.join(run, "case.yaml")
    case = load_yaml(case_file) if os.path.exists(case_file) else {}
    surfaces = {float(r["hydrostatic_surface"]) for r in (case or {}).get("fluid", []) if "hydrostatic_surface" in r}
    if len(surfaces) != 1 and need_surface:
        raise PostError(f"{run}/case.yaml: expected one hydrostatic_surface among the fluid regions"
                        + (f", found {len(surfaces)}" if surfaces else ""))
    wall_phase = (prm.get("boundary") or {}).get("phase")
    rho0 = next((float(ph["rho0"]) for ph in prm["phases"] if ph["name"] == wall_phase), None)
    if rho0 is None:
        raise PostError(f"{run}/params.yaml: the boundary phase '{wall_phase}' is not among the phases")
    return dict(rho0=rho0, g=math.sqrt(sum(float(a) ** 2 for a in prm["gravity"])),
                h=float(prm["smoothing_length"]), floor=float(prm["domain"]["min"][-1]),
                surface=surfaces.pop() if len(surfaces) == 1 else None)
