#!/usr/bin/python3
"""intusph-post: pictures and numbers from intusph runs.

Subcommands (each writes CSV and PNG into --output, default RUNDIR/post):
  compare-sphysics RUNDIR REFDIR   field-by-field differences against an original SPHysics run
  laplace RUNDIR...                pressure jump of static drops / bubbles against Young-Laplace
                                   (drop phase, sigma, centre, radius read from each run)
  orifice RUNDIR                   bubble at a submerged orifice: volume above the plate, height, radius
  profile RUNDIR --line z --at X   a field along a line, with the hydrostatic curve
  front RUNDIR --data CSV          dam-break front against experimental data
  slice RUNDIR --plane y=0.023     particle images of a slice, coloured by phase or a field
  radius RUNDIR [--analytic CSV]   bubble radius and growth rate against intusph-analytic, dt history
  film RUNDIR [--phases 1,2]       two growing bubbles: melt film on the line of centres, contact, merging
  decay RUNDIR [--re 100]          Taylor-Green kinetic-energy decay against exp(-16 pi^2 t / Re)
  analytic FILE.csv                plot a CSV of intusph-analytic (radius, steel temperature, ...)
  report [--quick]                 run the coarse validation suite, write report/index.html + .md

Runs under Debian's /usr/bin/python3 (numpy, matplotlib, vtk, yaml).
"""
import argparse
import csv
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import vtk  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402


class PostError(Exception):
    pass


# ---------------------------------------------------------------- reading runs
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


def read_vtu(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid is None or grid.GetPoints() is None:
        raise PostError(f"{path}: not a readable particle file")
    data = grid.GetPointData()
    out = {"x": vtk_to_numpy(grid.GetPoints().GetData())}
    for name in ("velocity", "density", "pressure", "mass", "phase", "kind"):
        array = data.GetArray(name)
        if array is None:
            raise PostError(f"{path}: missing point array '{name}'")
        out[name] = vtk_to_numpy(array)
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


def out_dir(args, run):
    path = args.output or os.path.join(run, "post")
    os.makedirs(path, exist_ok=True)
    return path


def write_csv(path, header, rows):
    tmp = path + ".part"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    os.replace(tmp, path)


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path + ".part.png", dpi=120)
    plt.close(fig)
    os.replace(path + ".part.png", path)


# ---------------------------------------------------------------- compare-sphysics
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
    return {"vlx": float(v[18]), "vlz": float(v[20]), "h": float(v[24]), "np": int(v[25]), "nb": int(v[26])}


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


def _inactive_rows(deactivated, order, name):
    """Rows shown inactive in snapshot `name`: deactivated in or before it."""
    k = order.index(name) if name in order else len(order)
    return {row for row, where in deactivated if where in order and order.index(where) <= k}


def compare_sphysics(args):
    ours_dir = os.path.join(args.run, "sphysics")
    if not os.path.isdir(ours_dir):
        raise PostError(f"{ours_dir}: not found (run intusph-sph with --sphysics-output)")
    ref = args.reference
    indat = read_indat(ref)
    box = args.box or max(indat["vlx"], indat["vlz"])
    nb = indat["nb"]
    names = sorted({n[:9] for n in os.listdir(ref) if n.startswith("PART_")})
    names += ["EPART"] if _sphysics_file(ref, "EPART") else []
    names = [n for n in names if os.path.exists(os.path.join(ours_dir, n))]
    if not names:
        raise PostError(f"no PART files in common between {ours_dir} and {ref}")
    ref_log = _sphysics_file(ref, "sph.out") or _sphysics_file(ref, "run_stdout.log")
    our_log = _sphysics_file(ours_dir, "sph.out")
    ref_snaps, ref_lost = read_sphysics_log(ref_log) if ref_log else ({}, [])
    our_snaps, our_lost = read_sphysics_log(our_log) if our_log else ({}, [])
    ref_order = sorted(ref_snaps, key=lambda n: ref_snaps[n][0])
    our_order = sorted(our_snaps, key=lambda n: our_snaps[n][0])
    rows, first = [], None
    threshold = args.threshold * box
    for name in names:
        a = read_part(os.path.join(ours_dir, name), 7)
        b = read_part(_sphysics_file(ref, name), 7)
        if a.shape != b.shape:
            raise PostError(f"{name}: {a.shape[0]} rows here, {b.shape[0]} in {ref}")
        fluid = np.arange(nb, a.shape[0])
        lost_a = _inactive_rows(our_lost, our_order, name) if our_log else set(fluid[(a[nb:, 2] == 0) & (a[nb:, 3] == 0)])
        lost_b = _inactive_rows(ref_lost, ref_order, name) if ref_log else set(fluid[(b[nb:, 2] == 0) & (b[nb:, 3] == 0)])
        active = np.array(sorted(set(fluid) - lost_a - lost_b), dtype=int)
        dpos_all = np.hypot(a[nb:, 0] - b[nb:, 0], a[nb:, 1] - b[nb:, 1])
        dpos = np.hypot(a[active, 0] - b[active, 0], a[active, 1] - b[active, 1])
        dvel = np.hypot(a[active, 2] - b[active, 2], a[active, 3] - b[active, 3])
        drho = np.abs(a[:, 4] - b[:, 4])
        dp = np.abs(a[:, 5] - b[:, 5])
        it_a, t_a = our_snaps.get(name, (-1, float("nan")))
        it_b, t_b = ref_snaps.get(name, (-1, float("nan")))
        flags = []
        if it_a >= 0 and it_b >= 0 and it_a != it_b:
            flags.append("step")
        # The clocks are summed in REAL*4 there and double here: only a gap of half a mean
        # step or more means the snapshots belong to different steps.
        if it_b > 0 and np.isfinite(t_a) and abs(t_a - t_b) > 0.5 * t_b / it_b:
            flags.append("time")
        if lost_a != lost_b:
            flags.append("deactivated")
        worst = int(active[np.argmax(dpos)]) if len(active) else -1
        rows.append([name, it_a, it_b, t_a, t_b, dpos.max() if len(active) else 0.0,
                     math.sqrt(np.mean(dpos ** 2)) if len(active) else 0.0, dpos_all.max(),
                     dvel.max() if len(active) else 0.0, drho.max(), dp.max(), len(lost_a), len(lost_b),
                     len(lost_a ^ lost_b), " ".join(flags)])
        if first is None and len(active) and dpos.max() > threshold:
            first = (name, worst, a, b)
    d = out_dir(args, args.run)
    write_csv(os.path.join(d, "compare_sphysics.csv"),
              ["file", "itime", "itime_reference", "time_s", "time_reference_s", "max_dx_m", "rms_dx_m",
               "max_dx_all_m", "max_du_m_s", "max_drho", "max_dp_Pa", "inactive", "inactive_reference",
               "inactive_differing", "mismatch"], rows)
    t = [r[4] if np.isfinite(r[4]) else r[3] for r in rows]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.semilogy(t, [max(r[5], 1e-12) for r in rows], "o-", label="max |position difference|, active particles")
    ax.semilogy(t, [max(r[6], 1e-12) for r in rows], "s--", label="rms, active particles")
    if any(r[7] > r[5] for r in rows):
        ax.semilogy(t, [max(r[7], 1e-12) for r in rows], "x:", label="max, all fluid rows")
    ax.axhline(threshold, color="k", lw=0.8, ls=":", label=f"{args.threshold:g} of the {box:g} m box")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("fluid particle position difference (m)")
    ax.set_title(f"intusph-sph against the original SPHysics 2-D: {os.path.basename(os.path.normpath(ref))}")
    ax.legend(fontsize=8)
    save(fig, os.path.join(d, "compare_sphysics.png"))
    for r in rows:
        mark = f"  MISMATCH: {r[14]}" if r[14] else ""
        print(f"{r[0]:>10}  step {r[1]}/{r[2]}  t = {r[4]:.6f} s  max|dx| {r[5]:.3e} m (all rows {r[7]:.3e})  "
              f"rms {r[6]:.3e} m  max|du| {r[8]:.3e} m/s  max|drho| {r[9]:.3e}  max|dp| {r[10]:.3e} Pa  "
              f"inactive {r[11]}/{r[12]}{mark}")
    if first is not None:
        name, row, a, b = first
        print(f"first divergence past {threshold:.3g} m: {name}, IPART row {row + 1} "
              f"({np.hypot(a[row, 0] - b[row, 0], a[row, 1] - b[row, 1]):.3e} m apart); "
              f"it and its neighbours within 2h = {2 * indat['h']:.4g} m in the original:")
        r2 = (b[:, 0] - b[row, 0]) ** 2 + (b[:, 1] - b[row, 1]) ** 2
        near = np.argsort(r2)[: int(np.sum(r2 < (2 * indat["h"]) ** 2))]
        print("    row  kind       x_ref        z_ref    |dx| (m)    |du| (m/s)   rho_ref    drho       p_ref       dp")
        for j in near:
            print(f"  {j + 1:5d}  {'fluid' if j >= nb else 'wall ':5s}  {b[j, 0]:11.6f}  {b[j, 1]:11.6f}  "
                  f"{math.hypot(a[j, 0] - b[j, 0], a[j, 1] - b[j, 1]):10.3e}  {math.hypot(a[j, 2] - b[j, 2], a[j, 3] - b[j, 3]):10.3e}  "
                  f"{b[j, 4]:9.3f}  {a[j, 4] - b[j, 4]:9.2e}  {b[j, 5]:10.2f}  {a[j, 5] - b[j, 5]:9.2e}")
    if args.check:
        failures = []
        worst = max(r[5] for r in rows)
        if worst > threshold:
            failures.append(f"largest active-particle difference {worst:.3e} m exceeds {threshold:.3e} m")
        steps = [(r[1], r[2]) for r in rows if r[0] == "EPART" and r[1] >= 0 and r[2] >= 0]
        for ours, theirs in steps:
            if abs(ours - theirs) > 0.01 * theirs:
                failures.append(f"step count {ours} against {theirs} (more than 1 % apart)")
        lost = [r[0] for r in rows if r[13] > 0]
        if lost:
            failures.append("deactivated particles differ in " + ", ".join(lost))
        if failures:
            raise PostError(f"{args.run} against {ref}: " + "; ".join(failures))
        print(f"agrees with {ref}: every stored snapshot within {threshold:.3g} m, same deactivated particles")


# ---------------------------------------------------------------- laplace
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


def pressure_jump(run, centre, radius, h, dx, fraction, domain_min, domain_max):
    """Mean interior minus mean exterior pressure (particles within 2h of the interface and of
    the walls left out), averaged over the last `fraction` of the snapshots, with the central
    line's pressure profile averaged over the same snapshots in bins of one spacing."""
    snaps = snapshots(run)
    snaps = snaps[int(len(snaps) * (1 - fraction)):] or snaps[-1:]
    jumps, speeds = [], []
    c = np.asarray(centre, dtype=float)
    edges = np.arange(domain_min[0] - c[0], domain_max[0] - c[0] + 0.5 * dx, dx)
    line_sum, line_count = np.zeros(len(edges) - 1), np.zeros(len(edges) - 1)
    dim3 = False
    for t, path in snaps:
        p = read_vtu(path)
        fluid = p["kind"] == 0
        x = p["x"]
        dim3 = np.ptp(x[:, 1]) > 0
        d = np.linalg.norm(x - c, axis=1)
        inside = fluid & (d < radius - 2 * h)
        away = np.ones(len(x), dtype=bool)  # more than 2h from the walls
        for a in (0, 1, 2) if dim3 else (0, 2):
            away &= (x[:, a] > domain_min[a] + 2 * h) & (x[:, a] < domain_max[a] - 2 * h)
        outside = fluid & (d > radius + 2 * h) & away
        if not inside.any() or not outside.any():
            raise PostError(f"{path}: no particles inside or outside the drop away from the interface")
        p_in, p_out = p["pressure"][inside].mean(), p["pressure"][outside].mean()
        jumps.append(p_in - p_out)
        # Thesis 6.2's "particles in the horizontal direction": the row through the centre.
        line = fluid & (np.abs(x[:, 2] - c[2]) < 0.6 * h)
        if dim3:
            line &= np.abs(x[:, 1] - c[1]) < 0.6 * h
        line &= (x[:, 0] > domain_min[0] + 2 * h) & (x[:, 0] < domain_max[0] - 2 * h)  # off the walls
        k = np.digitize(x[line, 0] - c[0], edges) - 1
        ok = (k >= 0) & (k < len(line_sum))
        np.add.at(line_sum, k[ok], p["pressure"][line][ok])
        np.add.at(line_count, k[ok], 1)
        speeds.append(np.linalg.norm(p["velocity"][fluid], axis=1).max())
    used = line_count > 0
    centres = 0.5 * (edges[1:] + edges[:-1])[used]
    profile = line_sum[used] / line_count[used]
    return dict(jump=float(np.mean(jumps)), jumps=jumps, x=centres, pressure=profile,
                speed=float(speeds[-1]), dim3=dim3, times=[t for t, _ in snaps])


def laplace(args):
    rows, profiles = [], []
    for run in args.runs:
        prm = read_params(run)
        h = float(prm.get("smoothing_length", "nan"))
        dx = float(prm.get("spacing", "nan"))
        g = drop_geometry(run, args.phase)
        # The command line overrides what the run says (a drop the case does not describe).
        sigma = args.sigma if args.sigma is not None else g["sigma"]
        radius = args.radius if args.radius is not None else g["radius"]
        centre = g["centre"]
        if args.centre is not None:
            if len(args.centre) not in (g["dimension"], 3):
                raise PostError(f"--centre: expected {g['dimension']} comma-separated numbers, got {len(args.centre)}")
            centre = np.array(args.centre) if len(args.centre) == 3 else point3(args.centre, g["dimension"])
        if sigma is None:
            raise PostError(f"{run}: no surface tension for phase '{g['phase']}' in params.yaml; give --sigma")
        if radius is None or centre is None:
            raise PostError(f"{run}/case.yaml: no circle or sphere of phase '{g['phase']}'; give --radius and --centre")
        print(f"{run}: drop '{g['phase']}', R = {radius:g} m at ({', '.join(f'{v:g}' for v in centre)}), "
              f"sigma = {sigma:g} N/m" + (" (from the run)" if args.sigma is None and args.radius is None else ""))
        m = pressure_jump(run, centre, radius, h, dx, args.fraction, g["domain_min"], g["domain_max"])
        theory = (2.0 if m["dim3"] else 1.0) * sigma / radius
        # Thesis 6.2: L2 = sqrt(mean(((P_i - P_i,theory) / P_max)^2)) over the row through the
        # centre, P_theory the Young-Laplace step on the measured ambient level (the mean
        # exterior pressure, so a uniform drift of both phases is no error) and P_max its
        # maximum. The profile is time-averaged first: acoustic ringing is not the error of
        # the surface-tension model.
        x, prof = m["x"], m["pressure"]
        ambient = prof[np.abs(x) > radius + 2 * h].mean() if np.any(np.abs(x) > radius + 2 * h) else 0.0
        exact = np.where(np.abs(x) < radius, ambient + theory, ambient)
        p_max = np.abs(exact).max()
        l2 = math.sqrt(np.mean(((prof - exact) / p_max) ** 2))
        rows.append([run, dx / radius, m["jump"], theory, (m["jump"] - theory) / theory, l2, m["speed"],
                     m["times"][0], m["times"][-1]])
        profiles.append((dx / radius, x / radius, (prof - ambient), theory))
        print(f"{run}: dx/R {dx / radius:.3g}  jump {m['jump']:.4g} Pa  theory {theory:.4g} Pa  "
              f"error {100 * (m['jump'] - theory) / theory:+.1f} %  L2 {l2:.3g}  max|u| {m['speed']:.3g} m/s  "
              f"(averaged over t = {m['times'][0]:.4g}-{m['times'][-1]:.4g} s)")
    if len(rows) > 1:
        r = np.array([row[1] for row in rows])
        e = np.array([row[5] for row in rows])
        order = np.polyfit(np.log(r), np.log(e), 1)[0]
        print(f"L2 convergence order (least-squares slope over dx/R {r.min():g}-{r.max():g}): {order:.2f}")
    d = out_dir(args, args.runs[0])
    write_csv(os.path.join(d, "laplace.csv"),
              ["run", "dx_over_R", "jump_Pa", "young_laplace_Pa", "relative_error", "L2_norm", "max_speed_m_s",
               "average_from_s", "average_to_s"], rows)
    with open(os.path.join(d, "laplace_profiles.csv"), "w") as f:
        f.write("dx_over_R,x_over_R,pressure_minus_ambient_Pa\n")
        for ratio, xr, pr, _ in profiles:
            for a, b in zip(xr, pr):
                f.write(f"{ratio:g},{a:.6g},{b:.6g}\n")
    fig, (a0, a1, a2) = plt.subplots(1, 3, figsize=(15, 4))
    for ratio, xr, pr, theory in profiles:
        a0.plot(xr, pr, ".-", ms=3, lw=0.8, label=f"SPH, dx/R = {ratio:g}")
    if profiles:
        xs = np.linspace(profiles[0][1].min(), profiles[0][1].max(), 400)
        a0.plot(xs, np.where(np.abs(xs) < 1, profiles[0][3], 0.0), "k--", label="Young-Laplace")
    a0.set_xlabel("x / R (central line)")
    a0.set_ylabel("pressure - ambient (Pa), time-averaged")
    a0.legend(fontsize=8)
    r = np.array([row[1] for row in rows])
    a1.plot(r, [row[2] for row in rows], "o", label="SPH")
    a1.axhline(rows[0][3], color="k", ls="--", label="Young-Laplace")
    a1.set_xlabel("dx / R")
    a1.set_ylabel("pressure jump (Pa)")
    a1.legend()
    a2.loglog(r, [row[5] for row in rows], "o-", label="L2 norm (6.2)")
    if len(r):
        ref = rows[0][5]
        a2.loglog(r, ref * (r / r[0]), "k:", label="first order")
        a2.loglog(r, ref * (r / r[0]) ** 2, "k--", label="second order")
    a2.set_xticks(r)
    a2.set_xticklabels([f"{v:g}" for v in r])
    a2.minorticks_off()
    a2.set_xlabel("dx / R")
    a2.set_ylabel("L2 norm of pressure, central line")
    a2.legend()
    fig.suptitle(", ".join(dict.fromkeys(case_name(run) for run in args.runs)) + ": Young-Laplace pressure jump")
    save(fig, os.path.join(d, "laplace.png"))


# ---------------------------------------------------------------- profile
def profile(args):
    snaps = snapshots(args.run)
    t, path = min(snaps, key=lambda s: abs(s[0] - args.time)) if args.time is not None else snaps[-1]
    p = read_vtu(path)
    axis = "xyz".index(args.line)
    others = [a for a in range(3) if a != axis and (a != 1 or np.ptp(p["x"][:, 1]) > 0)]  # 2-D: x-z
    prm = read_params(args.run)
    h = float(prm.get("smoothing_length", "0.01"))
    sel = p["kind"] == 0
    at = [float(v) for v in args.at.split(",")]
    for k, a in enumerate(others[: len(at)]):
        sel &= np.abs(p["x"][:, a] - at[k]) < args.width * h
    if not sel.any():
        raise PostError(f"{path}: no fluid particles within {args.width} h of the line {args.line} at {args.at}")
    s = p["x"][sel, axis]
    order = np.argsort(s)
    values = p[args.field][sel][order] if args.field != "speed" else np.linalg.norm(p["velocity"][sel], axis=1)[order]
    d = out_dir(args, args.run)
    rows = [[a, b] for a, b in zip(s[order], values)]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(s[order], values, ".", ms=4, label=f"SPH, t = {t:.3g} s")
    if args.hydrostatic is not None:
        H = args.hydrostatic
        ax.plot(s[order], 1000.0 * 9.81 * np.clip(H - s[order], 0, None), "k-", label="rho0 g (H - z)")
        rows = [[a, b, 1000.0 * 9.81 * max(H - a, 0)] for a, b in zip(s[order], values)]
    write_csv(os.path.join(d, f"profile_{args.field}_{args.line}.csv"),
              [args.line + "_m", args.field] + (["hydrostatic_Pa"] if args.hydrostatic is not None else []), rows)
    ax.set_xlabel(f"{args.line} (m)")
    units = {"pressure": " (Pa)", "density": " (kg/m^3)", "speed": " (m/s)"}
    ax.set_ylabel(args.field + units.get(args.field, ""))
    ax.set_title(f"{case_name(args.run)}: {args.field} along {args.line} at {args.at}")
    ax.legend()
    save(fig, os.path.join(d, f"profile_{args.field}_{args.line}.png"))
    print(f"profile of {args.field} along {args.line} at {args.at}: {len(rows)} particles, t = {t:.4g} s")


# ---------------------------------------------------------------- front
def front(args):
    times, fronts = [], []
    for t, path in snapshots(args.run):
        p = read_vtu(path)
        x = np.sort(p["x"][p["kind"] == 0, 0])
        times.append(t)
        fronts.append(x[-3:].mean())
    data = np.loadtxt(args.data, delimiter=",", skiprows=1, ndmin=2)
    d = out_dir(args, args.run)
    ours = np.interp(data[:, 0], times, fronts)
    write_csv(os.path.join(d, "front.csv"), ["time_s", "front_m", "experiment_m"], [[a, b, c] for a, b, c in zip(data[:, 0], ours, data[:, 1])])
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(times, fronts, "-", label="intusph-sph")
    ax.plot(data[:, 0], data[:, 1], "o", label=os.path.basename(args.data))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("front position (m)")
    ax.set_title(f"{case_name(args.run)}: dam-break front")
    ax.legend()
    save(fig, os.path.join(d, "front.png"))
    mask = data[:, 0] <= times[-1]
    print(f"largest front difference {np.abs(ours[mask] - data[mask, 1]).max():.3f} m up to t = {times[-1]:.3g} s")


# ---------------------------------------------------------------- two bubbles
def film(args):
    a_phase, b_phase = (int(v) for v in args.phases.split(","))
    h = float(read_params(args.run)["smoothing_length"])
    dx = float(read_params(args.run)["spacing"])
    rows = []
    for t, path in snapshots(args.run):
        p = read_vtu(path)
        fluid = p["kind"] == 0
        ph = p["phase"]
        a = p["x"][fluid & (ph == a_phase)]
        b = p["x"][fluid & (ph == b_phase)]
        if len(a) == 0 or len(b) == 0:
            raise PostError(f"{path}: phases {a_phase} and {b_phase} both need particles")
        ca, cb = a.mean(axis=0), b.mean(axis=0)
        axis = (cb - ca) / np.linalg.norm(cb - ca)
        def along(x):
            rel = x - ca
            s_ = rel @ axis
            off = np.linalg.norm(rel - np.outer(s_, axis), axis=1)
            return s_, off
        sa, oa = along(a)
        sb, ob = along(b)
        band = dx  # a strip one spacing either side of the line of centres
        edge_a = sa[oa < band].max()
        edge_b = sb[ob < band].min()
        melt = p["x"][fluid & (ph != a_phase) & (ph != b_phase)]
        sm, om = along(melt)
        in_film = (om < band) & (sm > edge_a) & (sm < edge_b)
        rows.append([t, 1e3 * (edge_b - edge_a), int(in_film.sum())])
    d = out_dir(args, args.run)
    write_csv(os.path.join(d, "film.csv"), ["time_s", "gap_mm", "melt_particles_in_film"], rows)
    t = np.array([r[0] for r in rows])
    count = np.array([r[2] for r in rows])
    contact = next((r[0] for r in rows if r[2] == 0), None)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(t, [r[1] for r in rows], "-o", ms=3, label="gap between the gas fronts (mm)")
    ax.plot(t, count, "-s", ms=3, label="melt particles in the film")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("gap (mm); particles")
    ax.set_title(f"{case_name(args.run)}: melt film between the bubbles")
    ax.legend()
    save(fig, os.path.join(d, "film.png"))
    if contact is None:
        print(f"the melt film holds: {count[-1]} particles on the line of centres at t = {t[-1]:.3g} s")
        return None, False
    merged = bool((count[t >= contact] == 0).all())
    verdict = ("they merge: no melt returns between them" if merged
               else "the film re-forms after contact (the interface holds)")
    print(f"the bubbles touch at t = {contact:.3g} s (film drained); {verdict} up to t = {t[-1]:.3g} s")
    return contact, merged


# ---------------------------------------------------------------- Taylor-Green decay
def decay(args):
    path = os.path.join(args.run, "diagnostics.csv")
    if not os.path.exists(path):
        raise PostError(f"{path}: no diagnostics.csv (is {args.run} a run directory that has run?)")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["time"]) for r in rows])
    ke = np.array([float(r["kinetic_energy"]) for r in rows])
    if len(t) < 3 or ke[0] <= 0:
        raise PostError(f"{path}: needs at least three rows and a moving initial state")
    theory = 8.0 * math.pi ** 2 / args.re
    rate = -np.polyfit(t, 0.5 * np.log(ke), 1)[0]
    d = out_dir(args, args.run)
    write_csv(os.path.join(d, "decay.csv"), ["time_s", "ke_over_ke0", "theory"],
              [[a, b, math.exp(-2 * theory * a)] for a, b in zip(t, ke / ke[0])])
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.semilogy(t, ke / ke[0], "-", label=f"intusph-sph (velocity rate {rate:.4f} 1/s)")
    ax.semilogy(t, np.exp(-2 * theory * t), "--", label=f"exp(-16 pi^2 t / Re), Re = {args.re:g}")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("kinetic energy / initial")
    ax.set_title(f"{case_name(args.run)}: kinetic-energy decay")
    ax.legend()
    save(fig, os.path.join(d, "decay.png"))
    print(f"velocity decay rate {rate:.4f} 1/s, theory 8 pi^2 / Re = {theory:.4f} ({100 * (rate / theory - 1):+.2f} %)")
    return rate, theory


# ---------------------------------------------------------------- slice
def slice_images(args):
    axis_name, _, value = args.plane.partition("=")
    axis = "xyz".index(axis_name)
    value = float(value)
    prm = read_params(args.run)
    h = float(prm.get("smoothing_length", "0.01"))
    snaps = snapshots(args.run)
    wanted = [float(t) for t in args.times.split(",")] if args.times else [s[0] for s in snaps[-1:]]
    chosen = [min(snaps, key=lambda s: abs(s[0] - t)) for t in wanted]
    plane = [a for a in range(3) if a != axis]
    fig, axes = plt.subplots(1, len(chosen), figsize=(3.6 * len(chosen) + 1.2, 3.8), squeeze=False)
    d = out_dir(args, args.run)
    names = phase_names(args.run)
    palette = plt.get_cmap("tab10")
    units = {"pressure": "pressure (Pa)", "density": "density (kg/m^3)"}
    sc = None
    for ax, (t, path) in zip(axes[0], chosen):
        p = read_vtu(path)
        sel = np.abs(p["x"][:, axis] - value) < 0.5 * h if np.ptp(p["x"][:, axis]) > 0 else np.ones(len(p["kind"]), bool)
        x, y = p["x"][sel, plane[0]], p["x"][sel, plane[1]]
        if args.field == "phase":
            # One colour per named phase, walls grey: a categorical legend, not a colour bar.
            wall = p["kind"][sel] > 0
            ax.scatter(x[wall], y[wall], c="0.6", s=2, label="walls")
            for k, phase in enumerate(sorted(set(p["phase"][sel][~wall].tolist()))):
                mine = ~wall & (p["phase"][sel] == phase)
                ax.scatter(x[mine], y[mine], color=palette(k % 10), s=2, label=names.get(int(phase), f"phase {int(phase)}"))
        else:
            sc = ax.scatter(x, y, c=p[args.field][sel], s=2, cmap="viridis")
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:.3g} s")
        ax.set_xlabel(f"{'xyz'[plane[0]]} (m)")
        ax.set_ylabel(f"{'xyz'[plane[1]]} (m)")
    if args.field == "phase":
        axes[0][-1].legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), markerscale=4, fontsize=8, frameon=False)
    else:
        fig.colorbar(sc, ax=axes[0].tolist(), label=units.get(args.field, args.field))
    fig.suptitle(f"{case_name(args.run)}: {args.field}, plane {args.plane} m", y=1.03)
    fig.savefig(os.path.join(d, "slice.png.part.png"), dpi=120, bbox_inches="tight")
    plt.close(fig)
    os.replace(os.path.join(d, "slice.png.part.png"), os.path.join(d, "slice.png"))
    print(f"slice {args.plane} at t = {', '.join(f'{t:.3g}' for t, _ in chosen)} s -> {os.path.join(d, 'slice.png')}")


# ---------------------------------------------------------------- orifice
def plate_top(p, dx):
    """The upper face of the orifice plate: the highest boundary layer that lies inside the
    container walls and above the floor (the plate is the only such wall)."""
    x, wall = p["x"], p["kind"] > 0
    lo, hi = x[wall].min(axis=0), x[wall].max(axis=0)
    inner = wall & np.all((x[:, :2] > lo[:2] + 2.5 * dx) & (x[:, :2] < hi[:2] - 2.5 * dx), axis=1) & (x[:, 2] > lo[2] + 2.5 * dx)
    if not inner.any():
        raise PostError("no orifice plate found (boundary particles inside the container above its floor)")
    return x[inner, 2].max()


def rayleigh_hemisphere(r0, dp, rho, sigma, t):
    """Rayleigh-Plesset growth of a gas hemisphere on a wall from radius r0 at rest, its
    pressure dp above the far liquid (inviscid, unbounded liquid: the wall is a mirror plane,
    so the hemisphere grows as half a free sphere): R R'' + 1.5 R'^2 = (dp - 2 sigma / R) / rho."""
    R, V, out, dt_max = r0, 0.0, [], 1e-7
    tt = 0.0
    for target in t:
        while tt < target - 1e-15:
            dt = min(dt_max, target - tt)
            acc = lambda R_, V_: ((dp - 2 * sigma / R_) / rho - 1.5 * V_ * V_) / R_
            k1v, k1r = acc(R, V), V
            k2v, k2r = acc(R + 0.5 * dt * k1r, V + 0.5 * dt * k1v), V + 0.5 * dt * k1v
            k3v, k3r = acc(R + 0.5 * dt * k2r, V + 0.5 * dt * k2v), V + 0.5 * dt * k2v
            k4v, k4r = acc(R + dt * k3r, V + dt * k3v), V + dt * k3v
            R += dt * (k1r + 2 * k2r + 2 * k3r + k4r) / 6
            V += dt * (k1v + 2 * k2v + 2 * k3v + k4v) / 6
            tt += dt
        out.append(R)
    return np.array(out)


def rayleigh_plesset_speed(r0, dp, rho, sigma, R):
    """The hemisphere's growth speed at radius R: Rayleigh-Plesset integrated once,
    R'^2 = 2 dp / (3 rho) (1 - (r0/R)^3) - 2 sigma / (rho R) (1 - (r0/R)^2)."""
    a = r0 / R
    return math.sqrt(max(0.0, 2 * dp / (3 * rho) * (1 - a ** 3) - 2 * sigma / (rho * R) * (1 - a * a)))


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


def orifice(args):
    prm = read_params(args.run)
    dx = float(prm.get("spacing", "nan"))
    setting = orifice_setting(args.run, args.phase)
    # The command line overrides what the run says.
    for key in ("rho", "sigma", "orifice_radius"):
        if getattr(args, key) is None:
            setattr(args, key, setting[key])
    if args.dp is not None and None in (args.rho, args.sigma, args.orifice_radius):
        raise PostError(f"{args.run}: the Rayleigh-Plesset curve needs the liquid's rho0, sigma and the orifice radius; "
                        "the run does not hold them all: give --rho, --sigma, --orifice-radius")
    gas_id = setting["gas_id"]
    print(f"{args.run}: gas '{setting['gas']}'" + (f" under '{setting['liquid']}' (rho0 {args.rho:g} kg/m^3, "
          f"sigma {args.sigma:g} N/m)" if setting["liquid"] else "") +
          (f", orifice radius {1e3 * args.orifice_radius:g} mm" if args.orifice_radius else ""))
    snaps = snapshots(args.run)
    if not snaps:
        raise PostError(f"{args.run}: no snapshots in output/")
    top = plate_top(read_vtu(snaps[0][1]), dx) if args.plate is None else args.plate
    rows = []
    for t, path in snaps:
        p = read_vtu(path)
        gas = (p["kind"] == 0) & (p["phase"] == gas_id)
        above = gas & (p["x"][:, 2] > top + 0.25 * dx)  # above the plate's top particle layer
        volume = float((p["mass"][above] / p["density"][above]).sum())
        height = float(p["x"][above, 2].max() - top + 0.5 * dx) if above.any() else 0.0
        centroid = float(p["x"][above, 2].mean() - top) if above.any() else 0.0
        speed = float(np.linalg.norm(p["velocity"][gas], axis=1).max()) if gas.any() else 0.0
        rows.append([t, int(above.sum()), volume, height, centroid, (3 * volume / (4 * math.pi)) ** (1 / 3),
                     (3 * volume / (2 * math.pi)) ** (1 / 3), speed, float("nan"), float("nan")])
    # Growth speed between outputs against Rayleigh-Plesset at the same (mean) radius: the SPH
    # bubble starts flat in the orifice, so equal radius is the fair comparison, not equal time.
    for k in range(1, len(rows)):
        before, now = rows[k - 1], rows[k]
        if args.dp is not None and before[6] > args.orifice_radius:
            now[8] = (now[6] - before[6]) / (now[0] - before[0])
            now[9] = rayleigh_plesset_speed(args.orifice_radius, args.dp, args.rho, args.sigma, 0.5 * (now[6] + before[6]))
    d = out_dir(args, args.run)
    write_csv(os.path.join(d, "orifice.csv"),
              ["time_s", "gas_particles_above", "gas_volume_m3", "height_m", "centroid_height_m",
               "sphere_equivalent_radius_m", "hemisphere_equivalent_radius_m", "max_gas_speed_m_s",
               "growth_speed_m_s", "rayleigh_plesset_speed_m_s"], rows)
    a = np.array(rows)
    t = a[:, 0]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.plot(1e3 * t, 1e6 * a[:, 2], "o-", ms=3, label="gas volume above the plate")
    a1.set_xlabel("time (ms)")
    a1.set_ylabel("volume (cm^3)")
    a1.legend(loc="upper left")
    a2.plot(1e3 * t, 1e3 * a[:, 3], "o-", ms=3, label="height above the plate")
    a2.plot(1e3 * t, 1e3 * a[:, 6], "s--", ms=3, label="hemisphere-equivalent radius")
    a2.plot(1e3 * t, 1e3 * a[:, 5], "^:", ms=3, label="sphere-equivalent radius")
    if args.dp is not None:
        fine = np.linspace(0, t.max(), 200)
        a2.plot(1e3 * fine, 1e3 * rayleigh_hemisphere(args.orifice_radius, args.dp, args.rho, args.sigma, fine), "k-",
                lw=1, label=f"Rayleigh-Plesset hemisphere, dp = {args.dp / 1e3:.0f} kPa")
    a2.set_xlabel("time (ms)")
    a2.set_ylabel("length (mm)")
    a2.legend(fontsize=8)
    fig.suptitle(f"{case_name(args.run)}: bubble at a submerged orifice, dx = {1e3 * dx:g} mm "
                 f"(plate top z = {1e3 * top:.1f} mm)")
    save(fig, os.path.join(d, "orifice.png"))
    for r in rows:
        line = (f"t = {1e3 * r[0]:7.3f} ms  gas above {r[1]:6d}  V {1e6 * r[2]:8.3f} cm^3  height {1e3 * r[3]:6.2f} mm  "
                f"R_hemi {1e3 * r[6]:6.2f} mm  max gas speed {r[7]:7.1f} m/s")
        if not math.isnan(r[8]):
            line += f"  dR/dt {r[8]:6.2f} m/s (Rayleigh-Plesset at equal radius: {r[9]:.2f}, {100 * (r[8] / r[9] - 1):+.0f} %)"
        print(line)


# ---------------------------------------------------------------- radius
def radius(args):
    path = os.path.join(args.run, "bubble.csv")
    if not os.path.exists(path):
        raise PostError(f"{path}: not found (the case needs track_bubble)")
    data = np.genfromtxt(path, delimiter=",", names=True)
    t = np.atleast_1d(data["time"])
    d = out_dir(args, args.run)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.plot(t, 1e3 * np.atleast_1d(data["radius_interface"]), "o-", ms=3, label="SPH, interface particles")
    a1.plot(t, 1e3 * np.atleast_1d(data["radius_volume"]), "s--", ms=3, label="SPH, volume-equivalent")
    rows = [[a, b, c] for a, b, c in zip(t, np.atleast_1d(data["radius_interface"]), np.atleast_1d(data["radius_volume"]))]
    header = ["time_s", "radius_interface_m", "radius_volume_m"]
    if args.analytic:
        ref = np.loadtxt(args.analytic, delimiter=",", skiprows=2, ndmin=2)
        a1.plot(ref[:, 0], 1e3 * ref[:, 1], "k-", label="analytic (intusph-analytic patel)")
        theory = np.interp(t, ref[:, 0], ref[:, 1])
        rows = [r + [th] for r, th in zip(rows, theory)]
        header.append("radius_analytic_m")
    a1.set_xlabel("time (s)")
    a1.set_ylabel("bubble radius (mm)")
    a1.legend()
    if len(t) > 1:
        rate = np.gradient(np.atleast_1d(data["radius_volume"]), t)
        a2.plot(t, 1e3 * rate, "s--", ms=3, label="SPH, volume-equivalent")
        if args.analytic:
            a2.plot(ref[:, 0], 1e3 * ref[:, 3], "k-", label="analytic")
    a2.set_xlabel("time (s)")
    a2.set_ylabel("growth rate dR/dt (mm/s)")
    a2.legend()
    fig.suptitle(f"{case_name(args.run)}: bubble radius and growth rate")
    save(fig, os.path.join(d, "radius.png"))
    write_csv(os.path.join(d, "radius.csv"), header, rows)
    # The time-step history (Figure 6.21 analogue).
    diag = np.genfromtxt(os.path.join(args.run, "diagnostics.csv"), delimiter=",", names=True, dtype=None, encoding=None)
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.semilogy(diag["time"], diag["dt"], "-")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("time step (s)")
    ax.set_title(f"{case_name(args.run)}: time step")
    save(fig, os.path.join(d, "time_step.png"))
    print(f"bubble radius at t = {t[-1]:.4g} s: interface {1e3 * rows[-1][1]:.4f} mm, volume {1e3 * rows[-1][2]:.4f} mm")


# ---------------------------------------------------------------- analytic
def _analytic_kind(path):
    with open(path) as f:
        first = f.readline()
    words = first.split()
    return words[2].rstrip(":") if len(words) > 2 and words[1] == "intusph-analytic" else ""


def _rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def _by(rows, key):
    groups = {}
    for r in rows:
        groups.setdefault(r[key], []).append(r)
    return groups


def _col(rows, name):
    return np.array([float(r[name]) for r in rows])


def analytic_plot(args):
    """Figures for intusph-analytic CSV: the thesis's Chapter 3-4 figure types by command."""
    kind = _analytic_kind(args.csv)
    rows = _rows(args.csv)
    if not rows:
        raise PostError(f"{args.csv}: no data rows")
    header = list(rows[0].keys())
    d = args.output or os.path.dirname(os.path.abspath(args.csv))
    os.makedirs(d, exist_ok=True)
    image = os.path.join(d, os.path.splitext(os.path.basename(args.csv))[0] + ".png")
    if kind == "conductivity" and not args.columns:  # Figures 4.1-4.3
        fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
        for rate, group in _by(rows, "rate_C_per_min").items():
            T = _col(group, "temperature_C")
            for ax, name in zip(axes, ("expansion_ratio", "apparent_W_per_mK", "effective_W_per_mK")):
                ax.plot(T, _col(group, name), label=f"{float(rate):g} C/min")
        for ax, label in zip(axes, ("expansion ratio (Fig. 4.1)", "apparent conductivity W/mK (Fig. 4.2)",
                                    "effective conductivity W/mK (Fig. 4.3)")):
            ax.set_xlabel("temperature (C)")
            ax.set_ylabel(label)
        axes[2].set_yscale("log")
        axes[0].legend()
    elif kind in ("tables", "calibrate") and not args.columns:  # Tables 3.1-3.5 side by side
        fig, ax = plt.subplots(figsize=(6.4, 5.2))
        measured = _col(rows, "measured_E")
        series = [("thesis_E", "thesis", "s")] + ([("zhang_E", "Zhang et al.", "^")] if "zhang_E" in header else [])
        series += [("ours_E", "ours", "o")] if kind == "tables" else [("default_E", "ours, default", "x"),
                                                                        ("calibrated_E", "ours, calibrated", "o")]
        for name, label, marker in series:
            ax.plot(measured, _col(rows, name), marker, label=label, alpha=0.8)
        top = max(max(_col(rows, n).max() for n, _, _ in series), measured.max()) * 1.2
        ax.plot([1, top], [1, top], "k--", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("measured expansion ratio")
        ax.set_ylabel("predicted expansion ratio")
        ax.legend()
    elif kind == "parametric" and not args.columns:  # Figures 4.14-4.27 in one scatter
        fig, ax = plt.subplots(figsize=(6.4, 5.2))
        for fire, group in _by(rows, "fire").items():
            ax.plot(_col(group, "steel60_multilayer_C"), _col(group, "steel60_iso_lambda_C"), "o", label=fire)
        lim = [0, max(_col(rows, "steel60_multilayer_C").max(), _col(rows, "steel60_iso_lambda_C").max()) * 1.1]
        ax.plot(lim, lim, "k--", lw=0.8)
        ax.set_xlabel("steel at 60 min, multi-layer model (C)")
        ax.set_ylabel("steel at 60 min, ISO 834 conductivity (C)")
        ax.set_title("below the line: unsafe")
        ax.legend()
    elif kind == "insensitivity" and not args.columns:  # Figure 3.8
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        ax.semilogx(_col(rows, "bubbles"), _col(rows, "final_thickness_mm"), "o-")
        ax.set_xlabel("number of bubbles (nucleation sites)")
        ax.set_ylabel("final thickness (mm)")
    elif kind == "screen" and not args.columns:
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        times = [float(r["time_to_limit_min"]) for r in rows]
        ax.barh([r["name"] for r in rows][::-1], [t if t >= 0 else np.nan for t in times][::-1])
        ax.set_xlabel("time for the steel to reach the limit (min)")
    elif kind == "expansion" and "expansion_ratio" in header and header[0] == "time_s" and not args.columns:
        fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))  # Figures 3.10-3.26
        t = _col(rows, "time_s") / 60.0
        axes[0].plot(t, _col(rows, "expansion_ratio"))
        axes[0].set_ylabel("expansion ratio")
        for name in ("fire_C", "surface_C", "steel_C"):
            axes[1].plot(t, _col(rows, name), label=name[:-2])
        axes[1].set_ylabel("temperature (C)")
        axes[1].legend()
        for ax in axes:
            ax.set_xlabel("time (min)")
    else:
        data = np.array([[float(r[h]) for h in header] for r in rows])
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        x = data[:, 0] / (60.0 if header[0] == "time_s" and data[-1, 0] > 600 else 1.0)
        xlabel = "time (min)" if header[0] == "time_s" and data[-1, 0] > 600 else header[0].replace("_", " ")
        columns = args.columns.split(",") if args.columns else header[1:3 if header[1] == "gas_C" else 2]
        for name in columns:
            if name not in header:
                raise PostError(f"{args.csv}: no column '{name}' (columns: {', '.join(header)})")
            ax.plot(x, data[:, header.index(name)], label=name.replace("_", " "))
        ax.set_xlabel(xlabel)
        units = {"C": "temperature (C)", "m": "length (m)", "Pa": "pressure (Pa)"}
        ax.set_ylabel(units.get(columns[0].rsplit("_", 1)[-1], columns[0].replace("_", " ")))
        ax.legend()
    save(fig, image)
    print(f"{args.csv} -> {image}")


# ---------------------------------------------------------------- report
def _tool(bindir, name, *args):
    import subprocess
    result = subprocess.run([os.path.join(bindir, name)] + list(args), capture_output=True, text=True)
    if result.returncode != 0:
        raise PostError(f"{name} {' '.join(args)} failed: {result.stderr.strip() or result.stdout.strip()}")
    return result.stdout + result.stderr


def _hydrostatic_layer_error(run, H, h, t_from):
    """Worst time-averaged layer error against rho0 g (H - z), away from floor and surface by 2h."""
    lo, hi, layers = 2 * h, H - 2 * h, 8
    total, count = np.zeros(layers), np.zeros(layers)
    for t, path in snapshots(run):
        if t < t_from:
            continue
        p = read_vtu(path)
        z = p["x"][:, 2]
        sel = (p["kind"] == 0) & (z > lo) & (z < hi)
        k = np.minimum(layers - 1, ((z[sel] - lo) / (hi - lo) * layers).astype(int))
        err = p["pressure"][sel] - 1000.0 * 9.81 * (H - z[sel])
        np.add.at(total, k, err)
        np.add.at(count, k, 1)
    return float(np.max(np.abs(total / count)) / (1000.0 * 9.81 * H))


def _variant_run(bindir, cases, runs, case_name, run_name, overrides, *solver_args):
    """Generates cases/CASE with `intusph-gen --set KEY=VALUE` overrides into runs/RUN (the
    schema checks every one: a key that no longer exists stops the report) and runs the solver."""
    run = os.path.join(runs, run_name)
    sets = [a for key_value in overrides for a in ("--set", key_value)]
    _tool(bindir, "intusph-gen", os.path.join(cases, case_name, "case.yaml"), *sets, "-o", run)
    _tool(bindir, "intusph-sph", run, "--quiet", *solver_args)
    return run


def report_image(rows, path):
    """The report's table as one picture (matplotlib only, no browser): each case, its
    target, our number and pass or miss, misses in red beside the passes."""
    import textwrap
    wrap = lambda text, width: "\n".join(textwrap.wrap(str(text), width)) or "-"
    cells = [[wrap(c, 34), wrap(f, 9), wrap(t, 40), wrap(o, 26), "pass" if ok else "MISS"] for c, f, t, o, ok, _ in rows]
    lines = [max(cell.count("\n") + 1 for cell in row) for row in cells]
    # Heights in inches: one text line 0.17 in, so the table fits its rows exactly.
    heights = [0.3] + [0.17 * n + 0.1 for n in lines]
    table_height = sum(heights)
    fig = plt.figure(figsize=(13, table_height + 0.5))
    ax = fig.add_axes([0.01, 0.0, 0.98, table_height / (table_height + 0.5)])
    ax.axis("off")
    table = ax.table(cellText=cells, colLabels=["case", "thesis figure", "target", "ours", "result"],
                     colWidths=[0.28, 0.08, 0.34, 0.22, 0.08], bbox=[0, 0, 1, 1], cellLoc="left")
    table.auto_set_font_size(False)
    table.set_fontsize(8)
    for (r, c), cell in table.get_celld().items():
        cell.set_height(heights[r] / table_height)
        cell.PAD = 0.02
        if r == 0:
            cell.set_text_props(weight="bold")
            cell.set_facecolor("#dddddd")
        elif c == 4:
            ok = rows[r - 1][4]
            cell.set_facecolor("#d8f0d8" if ok else "#f5d0d0")
            cell.get_text().set_color("#060" if ok else "#a00")
    passed = sum(1 for r in rows if r[4])
    fig.suptitle(f"intusph validation report: {passed} pass, {len(rows) - passed} miss", fontsize=12)
    fig.savefig(path + ".part.png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    os.replace(path + ".part.png", path)


def report(args):
    bindir, cases, reference = args.bin, args.cases, args.reference
    out = args.output or "report"
    runs = os.path.join(out, "runs")
    os.makedirs(runs, exist_ok=True)
    rows = []  # (case, thesis figure, target, measured, pass, image)

    # 1. Side by side with the original SPHysics 2-D.
    ref = os.path.join(reference, "sphysics2d", "case1_dambreak")
    if os.path.isdir(ref):
        run = os.path.join(runs, "sphysics_case1")
        _tool(bindir, "intusph-gen", "--from-sphysics", os.path.join(ref, "Case1.txt"), "-o", run, "--format", "sphysics")
        _tool(bindir, "intusph-sph", run, "--sphysics-output", "--no-vtu", "--quiet")
        compare_sphysics(argparse.Namespace(run=run, reference=ref, box=None, threshold=1e-4, check=False, output=out))
        with open(os.path.join(out, "compare_sphysics.csv")) as f:
            last = list(csv.DictReader(f))[-1]
        worst = float(last["max_dx_m"])
        rows.append(("SPHysics Case 1, original vs intusph (t = 0.1 s)", "-", "largest position difference < 1e-4 of the 4 m box (4e-4 m)",
                     f"{worst:.2e} m", worst < 4e-4, "compare_sphysics.png"))

    # 2. Hydrostatic tank, 2-D (coarse).
    run = _variant_run(bindir, cases, runs, "hydrostatic_tank_2d", "hydrostatic_2d",
                       ["spacing=0.02"] + (["time.end=1.0"] if args.quick else []))
    end = 1.0 if args.quick else 2.0
    err = _hydrostatic_layer_error(run, 0.5, 1.3 * 0.02, end - 0.5)
    profile(argparse.Namespace(run=run, line="z", at="0.25", field="pressure", time=None, width=0.5, hydrostatic=0.5, output=out))
    rows.append(("Hydrostatic tank 2-D, dx = 0.02 m", "-", "within 2 % of rho0 g (H - z)", f"{100 * err:.2f} %", err < 0.02,
                 "profile_pressure_z.png"))

    # 3. Static drop, 2-D water-water, dx/R = 0.25.
    run = os.path.join(runs, "static_drop_2d")
    _tool(bindir, "intusph-gen", os.path.join(cases, "static_drop_water_water_2d_dxR025", "case.yaml"), "-o", run)
    _tool(bindir, "intusph-sph", run, "--quiet")
    laplace(argparse.Namespace(runs=[run], sigma=None, radius=None, centre=None, phase=None, fraction=0.5, output=out))
    with open(os.path.join(out, "laplace.csv")) as f:
        row = list(csv.DictReader(f))[0]
    rel = float(row["relative_error"])
    rows.append(("Static drop water-water 2-D, dx/R = 0.25 (Table 6.1)", "6.5", "jump sigma/R = 25 Pa within 12.5 %",
                 f"{float(row['jump_Pa']):.2f} Pa ({100 * rel:+.1f} %)", abs(rel) < 0.125, "laplace.png"))
    slice_images(argparse.Namespace(run=run, plane="y=0", times=None, field="phase", output=out))

    # 4. Appendix B, single bubble.
    radii = {}
    for gas in ("closed", "constant_pressure"):
        csv_path = os.path.join(out, f"patel_{gas}.csv")
        _tool(bindir, "intusph-analytic", "patel", "--gas", gas, "-o", csv_path)
        data = np.loadtxt(csv_path, delimiter=",", skiprows=2, ndmin=2)
        radii[gas] = data
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for gas, data in radii.items():
        ax.plot(data[:, 0], 1e3 * data[:, 1], label=gas.replace("_", " "))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("bubble radius (mm)")
    ax.set_title("Appendix B (Patel single bubble): radius against time")
    ax.legend()
    save(fig, os.path.join(out, "patel.png"))
    for gas, target in (("closed", 10.67), ("constant_pressure", 11.17)):
        r = 1e3 * radii[gas][-1, 1]
        rows.append((f"Appendix B, {gas.replace('_', ' ')} bubble at 0.05 s", "B.1", f"{target} mm within 0.1 %",
                     f"{r:.4f} mm", abs(r - target) / target < 1e-3, "patel.png"))

    # 5. Dam-break front (skipped in quick mode: a 0.7 s run).
    data = os.path.join(reference, "experimental", "dambreak_front_koshizuka_oka_1996.csv")
    if not args.quick and os.path.exists(data):
        run = os.path.join(runs, "dambreak")
        _tool(bindir, "intusph-gen", "--from-sphysics", os.path.join(cases, "dambreak_2d", "Case1.txt"), "-o", run)
        _tool(bindir, "intusph-sph", run, "--end", "0.7", "--quiet")
        front(argparse.Namespace(run=run, data=data, output=out))
        with open(os.path.join(out, "front.csv")) as f:
            worst = max(abs(float(r["front_m"]) - float(r["experiment_m"])) for r in csv.DictReader(f) if float(r["time_s"]) <= 0.7)
        rows.append(("Dam-break front vs Koshizuka & Oka (1996)", "-", "within 0.15 m (spread of SPH results)",
                     f"{worst:.3f} m", worst < 0.15, "front.png"))

    # 6. Taylor-Green vortex, Re = 100 (0.5 s in quick mode).
    run = _variant_run(bindir, cases, runs, "taylor_green_2d", "taylor_green_2d",
                       ["time.end=0.5"] if args.quick else [], "--no-vtu")
    rate, theory = decay(argparse.Namespace(run=run, re=100.0, output=out))
    rows.append(("Taylor-Green vortex 2-D, Re = 100, dx = 0.02", "-", f"velocity decay {theory:.4f} 1/s within 5 %",
                 f"{rate:.4f} 1/s ({100 * (rate / theory - 1):+.1f} %)", abs(rate / theory - 1) < 0.05, "decay.png"))

    # 7. Bubble growth by gas insertion, 2-D, dx/R = 0.2 (Figures 6.19-6.21 analogues).
    run = os.path.join(runs, "bubble_growth_2d")
    _tool(bindir, "intusph-gen", os.path.join(cases, "bubble_growth_2d_dxR020", "case.yaml"), "-o", run)
    _tool(bindir, "intusph-sph", run, "--no-vtu", "--quiet")
    bubble = np.genfromtxt(os.path.join(run, "bubble.csv"), delimiter=",", names=True)
    with open(os.path.join(run, "diagnostics.csv")) as f:
        inserted = float(list(csv.DictReader(f))[-1]["inserted_mass"])
    patel = os.path.join(out, "patel_growth_2d.csv")
    _tool(bindir, "intusph-analytic", "patel", "--gas", "mass_supply", "--gas-eos", "linear", "--gas-sound-speed", "30",
          "--gas-rho0", "1.9", "--Pa", "0", "--dimension", "2", "--R0", repr(float(bubble["radius_volume"][0])),
          "--gas-mass", repr(float(bubble["gas_mass"][0])), "--supply-mass", repr(inserted), "--supply-time", "0.05",
          "--eta", "10", "--sigma", "0.5", "--end", "0.05", "--every", "0.001", "-o", patel)
    radius(argparse.Namespace(run=run, analytic=patel, output=out))
    ref = np.loadtxt(patel, delimiter=",", skiprows=2, ndmin=2)
    window = (bubble["time"] >= 0.01 - 1e-9) & (bubble["time"] <= 0.05 + 1e-6)
    theory = np.interp(bubble["time"][window], ref[:, 0], ref[:, 1])
    worst = max(np.abs(bubble[name][window] / theory - 1).max() for name in ("radius_interface", "radius_volume"))
    rows.append(("Bubble growth 2-D by gas insertion, dx/R = 0.2 (Table 6.2)", "6.19-6.21",
                 "radius within 5 % of Patel (same gas EoS and supply), 0.01-0.05 s, no time shift",
                 f"{100 * worst:.2f} %", worst < 0.05, "radius.png"))

    # 8. Orifice bubble (Section 6.3), the coarse case, to 0.75 ms (skipped in quick mode).
    if not args.quick:
        run = os.path.join(runs, "orifice_coarse")
        _tool(bindir, "intusph-gen", os.path.join(cases, "orifice_bubble_3d_2mm_coarse", "case.yaml"), "-o", run)
        _tool(bindir, "intusph-sph", run, "--quiet")
        dp = 253312.5 - (101325 + 1000 * 9.81 * 0.030)  # reservoir over 1 atm + 30 mm of water
        orifice(argparse.Namespace(run=run, phase=None, plate=None, dp=dp, orifice_radius=None, rho=None, sigma=None,
                                   output=out))
        with open(os.path.join(out, "orifice.csv")) as f:
            last = list(csv.DictReader(f))[-1]
        speed, theory = float(last["growth_speed_m_s"]), float(last["rayleigh_plesset_speed_m_s"])
        rows.append(("Orifice bubble, 3-D, dx = 2 mm, 30 mm chambers (Section 6.3)", "6.14-6.16",
                     "hemisphere growth speed (0.5-0.75 ms) within 20 % of Rayleigh-Plesset at equal radius",
                     f"{speed:.2f} m/s against {theory:.2f} ({100 * (speed / theory - 1):+.0f} %)",
                     abs(speed / theory - 1) < 0.2, "orifice.png"))

    # Markdown and HTML twins.
    md = ["# intusph validation report", "", "| case | thesis figure | target | ours | result |", "|---|---|---|---|---|"]
    html = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>intusph validation report</title>",
            "<style>body{font-family:sans-serif;max-width:1000px;margin:auto}table{border-collapse:collapse}"
            "td,th{border:1px solid #999;padding:4px 8px}.pass{color:#060}.miss{color:#a00}img{max-width:100%}</style>",
            "</head><body><h1>intusph validation report</h1><table><tr><th>case</th><th>thesis figure</th>"
            "<th>target</th><th>ours</th><th>result</th></tr>"]
    for case_name, figure, target, ours, ok, image in rows:
        verdict = "pass" if ok else "miss"
        md.append(f"| {case_name} | {figure} | {target} | {ours} | {verdict} |")
        html.append(f"<tr><td>{case_name}</td><td>{figure}</td><td>{target}</td><td>{ours}</td>"
                    f"<td class='{verdict}'>{verdict}</td></tr>")
    html.append("</table>")
    md.append("")
    for image in dict.fromkeys(r[5] for r in rows):
        md.append(f"![{image}]({image})")
        html.append(f"<h2>{image}</h2><img src='{image}' alt='{image}'>")
    html.append("<h2>slice.png</h2><img src='slice.png' alt='slice'></body></html>")
    md.insert(2, "![the report at a glance](index.png)")
    md.insert(3, "")
    html.insert(2, "<img src='index.png' alt='the report at a glance'>")
    report_image(rows, os.path.join(out, "index.png"))
    open(os.path.join(out, "report.md"), "w").write("\n".join(md) + "\n")
    open(os.path.join(out, "index.html"), "w").write("\n".join(html) + "\n")
    for r in rows:
        print(f"{'pass' if r[4] else 'MISS'}  {r[0]}: {r[3]} (target {r[2]})")
    print(f"report: {os.path.join(out, 'index.html')} and report.md")


def toolkit_layout():
    """(bin, cases, reference) folders: $INTUSPH_SHARE (an installed share/intusph) if set;
    else an installed toolkit, PREFIX/share/intusph/python/ holding this file beside
    ../cases and ../reference, with the executables in PREFIX/bin; else a source checkout,
    postprocess/ beside cases/, tests/reference/ and build/bin/."""
    here = os.path.dirname(os.path.abspath(__file__))
    share = os.environ.get("INTUSPH_SHARE")
    if not share and os.path.basename(here) == "python" and os.path.isdir(os.path.join(here, "..", "cases")):
        share = os.path.join(here, "..")
    if share:
        share = os.path.abspath(share)
        return (os.path.abspath(os.path.join(share, "..", "..", "bin")), os.path.join(share, "cases"),
                os.path.join(share, "reference"))
    root = os.path.abspath(os.path.join(here, ".."))
    return os.path.join(root, "build", "bin"), os.path.join(root, "cases"), os.path.join(root, "tests", "reference")


def plane_argument(text):
    """--plane AXIS=VALUE, e.g. y=0.023."""
    axis, sep, value = text.partition("=")
    try:
        if sep and axis in ("x", "y", "z"):
            float(value)
            return text
    except ValueError:
        pass
    raise argparse.ArgumentTypeError(f"expected AXIS=VALUE with AXIS x, y or z (e.g. y=0.023), got '{text}'")


class OneLineParser(argparse.ArgumentParser):
    """Bad options are one line and exit status 2, as for the other intusph tools."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def main(argv=None):
    parser = OneLineParser(prog="intusph-post", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    c = sub.add_parser("compare-sphysics", help="differences against an original SPHysics run, per output time")
    c.add_argument("run")
    c.add_argument("reference")
    c.add_argument("--box", type=float, help="length scale of the tolerance (m); default: the larger box side of the reference INDAT")
    c.add_argument("--threshold", type=float, default=1e-4, help="agreement tolerance as a fraction of the box (default 1e-4)")
    c.add_argument("--check", action="store_true",
                   help="exit 2 unless every snapshot agrees within the tolerance, the step counts within 1 %% and the deactivated particles match")
    c.set_defaults(func=compare_sphysics)
    l = sub.add_parser("laplace", help="pressure jump and L2 norm for static drops / bubbles")
    l.add_argument("runs", nargs="+")
    l.add_argument("--sigma", type=float, help="surface tension (N/m); default: the drop's pair in params.yaml")
    l.add_argument("--radius", type=float, help="drop radius (m); default: the drop's circle or sphere in the run's case.yaml")
    l.add_argument("--centre", type=lambda s: [float(v) for v in s.split(",")],
                   help="drop centre x,z (2-D) or x,y,z (m); default: from the run's case.yaml")
    l.add_argument("--phase", help="the drop's phase name; default: the surface-tension partner of the wall phase")
    l.add_argument("--fraction", type=float, default=0.5, help="average over this last fraction of the snapshots")
    l.set_defaults(func=laplace)
    o = sub.add_parser("orifice", help="bubble at a submerged orifice: gas volume above the plate, height, radius")
    o.add_argument("run")
    o.add_argument("--phase", help="the gas phase (name or id); default: the run's reservoir phase")
    o.add_argument("--plate", type=float, help="z of the plate's upper face (m); found from the walls if left out")
    o.add_argument("--dp", type=float, help="gas overpressure over the liquid at the plate (Pa): adds the Rayleigh-Plesset hemisphere")
    o.add_argument("--orifice-radius", type=float, help="initial radius for the Rayleigh-Plesset curve (m); default: the plate's hole in the run's case.yaml")
    o.add_argument("--rho", type=float, help="liquid density (kg/m^3); default: rho0 of the gas's surface-tension partner")
    o.add_argument("--sigma", type=float, help="surface tension (N/m); default: that pair's sigma in params.yaml")
    o.set_defaults(func=orifice)
    p = sub.add_parser("profile", help="a field along a line through the domain")
    p.add_argument("run")
    p.add_argument("--line", choices=list("xyz"), default="z")
    p.add_argument("--at", required=True, help="the other coordinates of the line, e.g. 0.25 (2-D) or 0.1,0.1")
    p.add_argument("--field", default="pressure", choices=["pressure", "density", "speed"])
    p.add_argument("--time", type=float)
    p.add_argument("--width", type=float, default=0.5, help="half-width of the line, in h")
    p.add_argument("--hydrostatic", type=float, help="water depth H: draw rho0 g (H - z)")
    p.set_defaults(func=profile)
    f = sub.add_parser("front", help="dam-break front against experimental data")
    f.add_argument("run")
    f.add_argument("--data", required=True, help="CSV time_s,front_x_m")
    f.set_defaults(func=front)
    s = sub.add_parser("slice", help="particle images of a slice")
    s.add_argument("run")
    s.add_argument("--plane", default="y=0", type=plane_argument)
    s.add_argument("--times")
    s.add_argument("--field", default="phase", choices=["phase", "pressure", "density"])
    s.set_defaults(func=slice_images)
    ra = sub.add_parser("radius", help="bubble radius and growth rate (bubble.csv) against the analytic solution")
    ra.add_argument("run")
    ra.add_argument("--analytic", help="CSV from intusph-analytic patel to compare with")
    ra.set_defaults(func=radius)
    fi = sub.add_parser("film", help="two growing bubbles: melt film between them, time of contact, merging")
    fi.add_argument("run")
    fi.add_argument("--phases", default="1,2", help="the two bubble phases (ids, default 1,2)")
    fi.set_defaults(func=film)
    de = sub.add_parser("decay", help="Taylor-Green kinetic-energy decay (diagnostics.csv) against theory")
    de.add_argument("run")
    de.add_argument("--re", type=float, default=100.0, help="Reynolds number U L / nu")
    de.set_defaults(func=decay)
    an = sub.add_parser("analytic", help="plot a CSV written by intusph-analytic")
    an.add_argument("csv")
    an.add_argument("--columns", help="comma-separated columns against the first (default: the main one)")
    an.set_defaults(func=analytic_plot)
    bin_dir, cases_dir, reference_dir = toolkit_layout()
    r = sub.add_parser("report", help="run the coarse validation suite and write report/index.html and report.md")
    r.add_argument("--bin", default=bin_dir, help=f"where the intusph executables are (default {bin_dir})")
    r.add_argument("--cases", default=cases_dir, help=f"the shipped case folders (default {cases_dir})")
    r.add_argument("--reference", default=reference_dir,
                   help=f"the SPHysics and experimental reference data (default {reference_dir})")
    r.add_argument("--quick", action="store_true", help="shorter runs, no dam-break front")
    r.set_defaults(func=report)
    for p_ in (c, l, o, p, f, s, ra, fi, de, an, r):
        p_.add_argument("-o", "--output", help="directory for CSV and PNG (default RUNDIR/post; report: ./report)")
    args = parser.parse_args(argv)
    try:
        args.func(args)
    except PostError as e:
        print(f"intusph-post: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"intusph-post: error: {e}", file=sys.stderr)
        return 2
    except Exception as e:  # a run this tool cannot read: one line, never a traceback
        print(f"intusph-post: failed: {type(e).__name__}: {e}", file=sys.stderr)
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(main())
