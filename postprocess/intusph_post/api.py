"""The Python API: a run directory as one object.

    import intusph_post
    run = intusph_post.open_run("runs/dambreak_2d")
    run.params["smoothing_length"]          # params.yaml as Python values
    t = run.diagnostics["time"]             # numpy array; run.diagnostics.unit("time") == "s"
    last = run.snapshots[-1].read()         # every point array of the last VTU, rows in id order
    last["pressure"], last["x"]

Every CSV the solver writes names its unit at the end of each column's name (`time_s`,
`p_max_Pa`, `rho_min_kg_m3`); a Table is read by the full name or by the name without its unit,
so `diagnostics["time"]` works on runs written before the units were added too.
"""
import csv
import json
import os

import numpy as np

from .runs import PostError, load_yaml, read_vtu, snapshots

# Column-name endings and the units they stand for (longest first when matched).
UNIT_SUFFIXES = {
    "kg_m3": "kg/m^3",
    "W_per_mK": "W/(m K)",
    "m_s": "m/s",
    "m2": "m^2",
    "m3": "m^3",
    "kg": "kg",
    "Pa": "Pa",
    "min": "min",
    "mm": "mm",
    "J": "J",
    "C": "C",
    "s": "s",
    "m": "m",
}


def split_unit(name):
    """(base, unit) of a column name: 'p_max_Pa' -> ('p_max', 'Pa'); no unit -> (name, '')."""
    for suffix in sorted(UNIT_SUFFIXES, key=len, reverse=True):
        if name.endswith("_" + suffix) and len(name) > len(suffix) + 1:
            return name[: -len(suffix) - 1], UNIT_SUFFIXES[suffix]
    return name, ""


class Table:
    """A CSV of a run: one numpy array per column (numbers as float, text as str), the
    units read from the column names, and the file's leading '#' lines in `comments`."""

    def __init__(self, path):
        self.path = path
        self.comments = []
        with open(path, newline="") as f:
            lines = f.read().splitlines()
        while lines and lines[0].startswith("#"):
            self.comments.append(lines.pop(0)[1:].strip())
        if not lines:
            raise PostError(f"{path}: no header line")
        reader = csv.reader(lines)
        self.names = next(reader)
        rows = [r for r in reader if len(r) == len(self.names)]  # a run still going may end mid-row
        self._columns = {}
        for k, name in enumerate(self.names):
            values = [r[k] for r in rows]
            try:
                self._columns[name] = np.array([float(v) for v in values])
            except ValueError:
                self._columns[name] = np.array(values, dtype=str)
        self._by_base = {}
        for name in self.names:
            self._by_base.setdefault(split_unit(name)[0], name)

    def column_name(self, key):
        """The column's name as written, from its full name or its name without the unit."""
        if key in self._columns:
            return key
        if key in self._by_base:
            return self._by_base[key]
        raise KeyError(f"{self.path}: no column '{key}' (columns: {', '.join(self.names)})")

    def __getitem__(self, key):
        return self._columns[self.column_name(key)]

    def __contains__(self, key):
        return key in self._columns or key in self._by_base

    def __len__(self):
        return len(self._columns[self.names[0]]) if self.names else 0

    def unit(self, key):
        """The unit of a column ('' for counts, ratios and names)."""
        return split_unit(self.column_name(key))[1]

    @property
    def units(self):
        return {name: split_unit(name)[1] for name in self.names}

    def __repr__(self):
        return f"Table({self.path!r}: {len(self)} rows, columns {', '.join(self.names)})"


class Snapshot:
    """One output time of a run: its time (s) and file (.vtu, or .pvtu over the ranks' pieces).
    read() returns every point array, the positions as 'x' (n x 3, y = 0 in 2-D)."""

    def __init__(self, time, path):
        self.time, self.path = time, path

    def read(self):
        return read_vtu(self.path)

    def __repr__(self):
        return f"Snapshot(t={self.time:g} s, {os.path.basename(self.path)})"


class Run:
    """A run directory: what intusph-gen wrote (params.yaml, case.yaml) and what intusph-sph
    wrote (diagnostics.csv, bubble.csv, bubbles.csv, bubble_events.csv, summary.json, the
    snapshots). An output the run does not have is None (an empty list for snapshots)."""

    def __init__(self, path):
        self.path = path
        params = os.path.join(path, "params.yaml")
        if not os.path.isfile(params):
            raise PostError(f"{path}: not a run directory (no params.yaml; make one with intusph-gen)")
        self.params = load_yaml(params)
        if not isinstance(self.params, dict):
            raise PostError(f"{params}: not an intusph run's parameters")
        case = os.path.join(path, "case.yaml")
        self.case = load_yaml(case) if os.path.isfile(case) else None

    def _table(self, name):
        path = os.path.join(self.path, name)
        return Table(path) if os.path.isfile(path) else None

    @property
    def name(self):
        return self.params.get("case") or os.path.basename(os.path.normpath(self.path))

    @property
    def dimension(self):
        return int(self.params["dimension"])

    @property
    def phase_names(self):
        """Phase id -> name."""
        return {int(ph["id"]): ph["name"] for ph in self.params.get("phases", [])}

    @property
    def diagnostics(self):
        """diagnostics.csv: one row per recorded step (time_s, dt_s, energies, extremes, ...)."""
        return self._table("diagnostics.csv")

    @property
    def bubble(self):
        """bubble.csv: the tracked bubble of a gas-insertion run (radii, centre, gas mass)."""
        return self._table("bubble.csv")

    @property
    def bubbles(self):
        """bubbles.csv: the census of a bubble-gas run, one row per bubble per output."""
        return self._table("bubbles.csv")

    @property
    def bubble_events(self):
        """bubble_events.csv: nucleation, coalescence, bursting and collapse of a bubble-gas run."""
        return self._table("bubble_events.csv")

    @property
    def summary(self):
        """summary.json as a dict (steps, wall time, end state), or None before the run ends."""
        path = os.path.join(self.path, "summary.json")
        if not os.path.isfile(path):
            return None
        try:
            with open(path) as f:
                return json.load(f)
        except ValueError as e:
            raise PostError(f"{path}: not valid JSON ({e})")

    @property
    def snapshots(self):
        """The output times listed in output/particles.pvd, in time order."""
        if not os.path.isfile(os.path.join(self.path, "output", "particles.pvd")):
            return []
        return [Snapshot(t, p) for t, p in snapshots(self.path)]

    def snapshot_at(self, time):
        """The snapshot nearest a time (s)."""
        snaps = self.snapshots
        if not snaps:
            raise PostError(f"{self.path}: no snapshots (output/particles.pvd)")
        return min(snaps, key=lambda s: abs(s.time - time))

    def __repr__(self):
        return f"Run({self.path!r}: {self.name}, {self.dimension}-D, {len(self.snapshots)} snapshots)"


def open_run(path):
    """The run directory at `path` as a Run (raises PostError if it is not one)."""
    return Run(path)
