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
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy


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


def _find(data, sub, start=0):
    """bytes.find with C++'s npos for 'not found' (an index past every other)."""
    at = data.find(sub, start)
    return at if at >= 0 else len(data) + (1 << 62)


_LEADING_NUMBER = re.compile(rb"\s*([+-]?(?:inf(?:inity)?|nan|(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?))", re.I)


_VTK_TYPES = {b"Int8", b"UInt8", b"Int16", b"UInt16", b"Int32", b"UInt32", b"Int64", b"UInt64", b"Float32",
              b"Float64", b"String", b"Char", b"Bit", b"IdType"}


def _tag_attribute(tag, name):
    """An attribute of an XML tag as VTK's parser reads it: name="value" after white space
    ("versionheader_type" is not "header_type"); b"" when absent."""
    key = name + b'="'
    at = tag.find(key)
    while at >= 0:
        if at > 0 and tag[at - 1:at].isspace():
            begin = at + len(key)
            end = tag.find(b'"', begin)
            return tag[begin:end if end >= 0 else len(tag)]
        at = tag.find(key, at + 1)
    return b""


def _echoed(raw):
    """Bytes of a file quoted in a message: control characters and non-ASCII bytes as '?'
    (as the C++ tools' echoed()), so the message stays one readable line."""
    if isinstance(raw, str):
        raw = raw.encode("utf-8", "replace")
    return "".join(chr(b) if 0x20 <= b < 0x7f else "?" for b in raw[:80])


def check_vtu_headers(path, text=None):
    """Refuses, before VTK reads it, a VTU whose headers would make VTK allocate what the file
    cannot hold or divide by zero (VTK trusts them: a damaged file is an abort, a SIGSEGV or a
    SIGFPE, not an error). The same checks as intusph-sph's reader (check_appended_headers in
    sph/io/vtu_io.cpp; test_post checks that both refuse the same files): negative counts or
    counts the file cannot hold, offsets that are not positions in the file; compressed data
    appended raw (intusph's layout) must start with '_', and every
    block header must lie inside the file with a non-zero block size and no block beyond
    zlib's largest expansion (1032:1); every array of a type VTK reads, with no more
    components than the file can hold."""
    if text is None:
        with open(path, "rb") as f:
            text = f.read()
    marker = _find(text, b'<AppendedData encoding="raw">')
    head_end = min(marker, len(text))
    tag_begin = min(_find(text, b"<VTKFile"), head_end)
    file_tag = text[tag_begin:min(_find(text, b">", tag_begin), head_end)]

    def attribute(name):
        return _tag_attribute(file_tag, name)

    def refuse(cause):
        raise PostError(f"{path}: not a readable particle file ({cause})")

    largest_count = 1.0
    for name in (b"NumberOfPoints", b"NumberOfCells", b"NumberOfTuples"):
        key = name + b'="'
        at = text.find(key)
        while 0 <= at < head_end:
            m = _LEADING_NUMBER.match(text, at + len(key))
            count = float(m.group(1)) if m else 0.0
            if not count >= 0:  # a negative count is a SIGSEGV in VTK
                refuse(f"{name.decode()} is negative")
            if count > 43.0 * len(text) + 1000.0:
                refuse(f"{name.decode()} is more than the file can hold")
            largest_count = max(largest_count, count)
            at = text.find(key, at + 1)
    for element in (b"<DataArray", b"<Array"):
        at = text.find(element)
        while 0 <= at < head_end:
            tag = text[at:min(_find(text, b">", at), head_end)]
            kind = _tag_attribute(tag, b"type")
            if kind not in _VTK_TYPES:
                refuse(f"an array of unknown type '{_echoed(kind[:20])}'")
            components = _tag_attribute(tag, b"NumberOfComponents")
            m = _LEADING_NUMBER.match(components) if components else None
            count = float(m.group(1)) if m else (0.0 if components else 1.0)
            if not count >= 1:  # a negative count aborted VTK
                refuse(f"an array of {_echoed(components[:20])} components")
            if count * largest_count > 1032.0 * len(text) + 1000.0:
                refuse(f"an array of {_echoed(components[:20])} components is more than the file can hold")
            at = text.find(element, at + 1)
    # Every offset a number in digits ("-inf" crashed VTK), within the file, and larger than
    # the one before (arrays whose data overlap crashed it too).
    offsets = []
    at = text.find(b'offset="')
    while 0 <= at < head_end:
        m = re.match(rb'[ \t\n\r]*(\d{1,19})"', text[at + 8:min(at + 48, head_end)])
        if not m:
            refuse("an array's offset is not a number")
        offsets.append(int(m.group(1)))
        if offsets[-1] > len(text):
            refuse("truncated: an array's data lies past the end of the file")
        if len(offsets) > 1 and offsets[-1] <= offsets[-2]:
            refuse("two arrays' data overlap: their offsets do not increase")
        at = text.find(b'offset="', at + 1)
    if not attribute(b"compressor"):
        return largest_count  # not compressed: VTK reads it as it is
    if marker >= len(text) or _find(text, b'format="binary"') < head_end:
        # Compressed and base64-encoded (VTK's and ParaView's default): its block headers
        # cannot be checked before VTK decodes them. intusph-sph refuses such a file as
        # input; here, where the file is one a user saved, it is read as VTK reads it.
        return largest_count
    data = marker + len(b'<AppendedData encoding="raw">')
    while data < len(text) and text[data:data + 1] in (b" ", b"\t", b"\n", b"\r"):
        data += 1
    if data >= len(text) or text[data:data + 1] != b"_":
        refuse("its appended data does not start with '_'")
    base, size = data + 1, len(text)
    w = 8 if attribute(b"header_type") == b"UInt64" else 4  # VTK's default: UInt32

    def word(at):
        if at > size or size - at < w:
            refuse("truncated appended data")
        return int.from_bytes(text[at:at + w], "little")

    for k, offset in enumerate(offsets):
        data_end = base + offsets[k + 1] if k + 1 < len(offsets) else size
        if offset > size - base:
            refuse("a data block's size is corrupt")
        header = base + offset
        blocks, block_size, last_size = word(header), word(header + w), word(header + 2 * w)
        if blocks > (size - header) // w or block_size == 0 or block_size > (1 << 30) or last_size > block_size:
            refuse("a data block's size is corrupt")
        if blocks == 0:
            if last_size != 0:  # VTK would read block 0 from a null buffer
                refuse("a data block's size is corrupt")
        else:
            sizes = [word(header + 3 * w + w * b) for b in range(blocks)]
            largest = max(sizes)
            expanded = 1032 * largest + 64
            if (largest > size or sum(sizes) > size or (blocks > 1 and block_size > expanded)
                    or (last_size if last_size > 0 else block_size) > expanded
                    or header + 3 * w + w * blocks + sum(sizes) > data_end):
                refuse("a data block's size is corrupt")
    return largest_count


def _check_particle_file(path):
    """A .vtu's headers; a .pvtu's pieces: each a regular file inside the .pvtu's own folder
    (a Source that leaves it, names a device or is missing is refused, as VTK would read
    whatever it names) whose headers pass. Returns the pieces' paths (none for a .vtu)."""
    if not path.endswith(".pvtu"):
        check_vtu_headers(path)
        return []
    try:
        sources = [p.get("Source") for p in ET.parse(path).getroot().iter("Piece")]
    except ET.ParseError as e:
        raise PostError(f"{path}: not a readable PVTU file ({e})")
    folder = os.path.realpath(os.path.dirname(os.path.abspath(path)))
    pieces = []
    for source in sources:
        shown = _echoed(source or "")
        if not source:
            raise PostError(f"{path}: a Piece without a Source file")
        piece = os.path.realpath(os.path.join(folder, source))
        if os.path.isabs(source) or os.path.commonpath([folder, piece]) != folder:
            raise PostError(f"{path}: piece '{shown}' leaves the snapshot's folder")
        if not os.path.isfile(piece):
            raise PostError(f"{path}: piece '{shown}' is not a file (missing, or a folder or device)")
        check_vtu_headers(piece)
        pieces.append(piece)
    if not pieces:
        raise PostError(f"{path}: lists no pieces")
    return pieces


def read_grid(path):
    """The particles of a snapshot: a .vtu, or a distributed run's .pvtu over its pieces (in
    the order it lists them). A .pvtu's pieces are read one by one and joined here, not by
    VTK's parallel reader, which trusts the .pvtu's own headers (a damaged one crashed it)."""
    if not os.path.isfile(path):
        raise PostError(f"{path}: not found")
    pieces = _check_particle_file(path)
    if not path.endswith(".pvtu"):
        return _read_vtu_file(path)
    grids = [_read_vtu_file(p) for p in pieces]
    layout = [_array_layout(g, p) for g, p in zip(grids, pieces)]
    for p, l in zip(pieces[1:], layout[1:]):
        if l != layout[0]:
            raise PostError(f"{p}: its point arrays differ from those of {os.path.basename(pieces[0])}")
    out = vtk.vtkUnstructuredGrid()
    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(np.concatenate([vtk_to_numpy(g.GetPoints().GetData()) for g in grids]), deep=1))
    out.SetPoints(points)
    n = points.GetNumberOfPoints()
    cells = vtk.vtkCellArray()
    cells.SetData(numpy_to_vtk(np.arange(n + 1, dtype=np.int64), deep=1, array_type=vtk.VTK_TYPE_INT64),
                  numpy_to_vtk(np.arange(n, dtype=np.int64), deep=1, array_type=vtk.VTK_TYPE_INT64))
    out.SetCells(vtk.VTK_VERTEX, cells)
    for name, kind, _ in layout[0]:
        joined = numpy_to_vtk(np.concatenate([vtk_to_numpy(g.GetPointData().GetArray(name)) for g in grids]),
                              deep=1, array_type=kind)
        joined.SetName(name)
        out.GetPointData().AddArray(joined)
    out.GetFieldData().ShallowCopy(grids[0].GetFieldData())
    return out


def _array_layout(grid, path):
    """(name, VTK type, components) of every point array of a piece; only numeric arrays."""
    data = grid.GetPointData()
    layout = []
    for k in range(data.GetNumberOfArrays()):
        array = data.GetArray(k)
        if array is None or not array.GetName():
            raise PostError(f"{path}: a point array that is not numeric, or has no name")
        layout.append((array.GetName(), array.GetDataType(), array.GetNumberOfComponents()))
    return layout


def _read_vtu_file(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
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
