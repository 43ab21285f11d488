"""The subcommands: each reads the run (runs), computes (metrics), writes its CSV, draws its
figure (plots) and prints its numbers. No figure code lives here."""
import glob
import math
import os

import numpy as np

from . import analytic_figures, plots
from .runs import PostError, _check_particle_file, _echoed, _sphysics_file, periodic_period_x, read_grid, analytic_array, analytic_header, analytic_rows, case_name, conduction_setting, drop_geometry, hydrostatic_setting, orifice_setting, out_dir, phase_names, point3, read_indat, read_params, read_part, read_sphysics_log, read_vtu, snapshots, write_csv
from .api import Table
from .runs import write_text
from .metrics import inactive_rows, plate_top, pressure_jump, rayleigh_hemisphere, rayleigh_plesset_speed


def compare_sphysics(run, reference, box=None, threshold=1e-4, check=False, output=None):
    """Compares RUNDIR/sphysics (written with --sphysics-output) with an original SPHysics run
    in `reference`, snapshot by snapshot: position, velocity, density and pressure differences,
    step counts, times and deactivated particles. `threshold` is the tolerance as a fraction of
    `box` (default the reference INDAT's larger side); with `check`, raises PostError unless
    every snapshot agrees. Writes compare_sphysics.csv and .png; returns one dict per snapshot
    (the CSV's columns)."""
    ours_dir = os.path.join(run, "sphysics")
    if not os.path.isdir(ours_dir):
        raise PostError(f"{ours_dir}: not found (run intusph-sph with --sphysics-output)")
    ref = reference
    indat = read_indat(ref)
    box = box or max(indat["vlx"], indat["vlz"])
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
    limit = threshold * box  # the tolerance in metres
    # A particle that crossed a periodic seam in one code and not (yet) in the other is one
    # period apart: positions are compared through their nearest periodic image.
    ipart = _sphysics_file(ref, "IPART") if indat["periodic_x"] else None
    period = periodic_period_x(indat, read_part(ipart, 7)) if ipart else None

    def gap_x(xa, xb):
        d = xa - xb
        return d - period * np.round(d / period) if period else d

    for name in names:
        a = read_part(os.path.join(ours_dir, name), 7)
        b = read_part(_sphysics_file(ref, name), 7)
        if a.shape != b.shape:
            raise PostError(f"{name}: {a.shape[0]} rows here, {b.shape[0]} in {ref}")
        fluid = np.arange(nb, a.shape[0])
        lost_a = inactive_rows(our_lost, our_order, name) if our_log else set(fluid[(a[nb:, 2] == 0) & (a[nb:, 3] == 0)])
        lost_b = inactive_rows(ref_lost, ref_order, name) if ref_log else set(fluid[(b[nb:, 2] == 0) & (b[nb:, 3] == 0)])
        active = np.array(sorted(set(fluid) - lost_a - lost_b), dtype=int)
        dpos_all = np.hypot(gap_x(a[nb:, 0], b[nb:, 0]), a[nb:, 1] - b[nb:, 1])
        dpos = np.hypot(gap_x(a[active, 0], b[active, 0]), a[active, 1] - b[active, 1])
        dvel = np.hypot(a[active, 2] - b[active, 2], a[active, 3] - b[active, 3])
        drho = np.abs(a[:, 4] - b[:, 4])
        dp = np.abs(a[:, 5] - b[:, 5])
        it_a, t_a = our_snaps.get(name, (-1, float("nan")))
        it_b, t_b = ref_snaps.get(name, (-1, float("nan")))
        flags = []
        if it_a >= 0 and it_b >= 0 and it_a != it_b:
            flags.append("step")
        # The printed times are rounded: only a gap of half a mean step or more means the
        # snapshots belong to different steps.
        if it_b > 0 and np.isfinite(t_a) and abs(t_a - t_b) > 0.5 * t_b / it_b:
            flags.append("time")
        if lost_a != lost_b:
            flags.append("deactivated")
        worst = int(active[np.argmax(dpos)]) if len(active) else -1
        rows.append([name, it_a, it_b, t_a, t_b, dpos.max() if len(active) else 0.0,
                     math.sqrt(np.mean(dpos ** 2)) if len(active) else 0.0, dpos_all.max(),
                     dvel.max() if len(active) else 0.0, drho.max(), dp.max(), len(lost_a), len(lost_b),
                     len(lost_a ^ lost_b), " ".join(flags)])
        if first is None and len(active) and dpos.max() > limit:
            first = (name, worst, a, b)
    d = out_dir(output, run)
    header = ["file", "itime", "itime_reference", "time_s", "time_reference_s", "max_dx_m", "rms_dx_m",
              "max_dx_all_m", "max_du_m_s", "max_drho", "max_dp_Pa", "inactive", "inactive_reference",
              "inactive_differing", "mismatch"]
    write_csv(os.path.join(d, "compare_sphysics.csv"), header, rows)
    plots.compare_sphysics(rows, limit, threshold, box, os.path.basename(os.path.normpath(ref)),
                           os.path.join(d, "compare_sphysics.png"))
    for r in rows:
        mark = f"  MISMATCH: {r[14]}" if r[14] else ""
        print(f"{r[0]:>10}  step {r[1]}/{r[2]}  t = {r[4]:.6f} s  max|dx| {r[5]:.3e} m (all rows {r[7]:.3e})  "
              f"rms {r[6]:.3e} m  max|du| {r[8]:.3e} m/s  max|drho| {r[9]:.3e}  max|dp| {r[10]:.3e} Pa  "
              f"inactive {r[11]}/{r[12]}{mark}")
    if first is not None:
        name, row, a, b = first
        print(f"first divergence past {limit:.3g} m: {name}, IPART row {row + 1} "
              f"({np.hypot(gap_x(a[row, 0], b[row, 0]), a[row, 1] - b[row, 1]):.3e} m apart); "
              f"it and its neighbours within 2h = {2 * indat['h']:.4g} m in the original:")
        r2 = gap_x(b[:, 0], b[row, 0]) ** 2 + (b[:, 1] - b[row, 1]) ** 2
        near = np.argsort(r2)[: int(np.sum(r2 < (2 * indat["h"]) ** 2))]
        print("    row  kind       x_ref        z_ref    |dx| (m)    |du| (m/s)   rho_ref    drho       p_ref       dp")
        for j in near:
            print(f"  {j + 1:5d}  {'fluid' if j >= nb else 'wall ':5s}  {b[j, 0]:11.6f}  {b[j, 1]:11.6f}  "
                  f"{math.hypot(gap_x(a[j, 0], b[j, 0]), a[j, 1] - b[j, 1]):10.3e}  {math.hypot(a[j, 2] - b[j, 2], a[j, 3] - b[j, 3]):10.3e}  "
                  f"{b[j, 4]:9.3f}  {a[j, 4] - b[j, 4]:9.2e}  {b[j, 5]:10.2f}  {a[j, 5] - b[j, 5]:9.2e}")
    if check:
        failures = []
        worst = max(r[5] for r in rows)
        if worst > limit:
            failures.append(f"largest active-particle difference {worst:.3e} m exceeds {limit:.3e} m")
        steps = [(r[1], r[2]) for r in rows if r[0] == "EPART" and r[1] >= 0 and r[2] >= 0]
        for ours, theirs in steps:
            if abs(ours - theirs) > 0.01 * theirs:
                failures.append(f"step count {ours} against {theirs} (more than 1 % apart)")
        lost = [r[0] for r in rows if r[13] > 0]
        if lost:
            failures.append("deactivated particles differ in " + ", ".join(lost))
        if failures:
            raise PostError(f"{run} against {ref}: " + "; ".join(failures))
        print(f"agrees with {ref}: every stored snapshot within {limit:.3g} m, same deactivated particles")
    return [dict(zip(header, r)) for r in rows]


def laplace(runs, sigma=None, radius=None, centre=None, phase=None, fraction=0.5, output=None):
    """Pressure jump of static drops or bubbles against Young-Laplace, and the L2 norm of the
    central row's profile (thesis 6.2), one row per run in `runs`. The drop's phase, sigma,
    centre and radius come from each run unless given; the average is over the last
    `fraction` of the snapshots. Writes laplace.csv, laplace_profiles.csv and laplace.png;
    returns {"rows": one dict per run (the CSV's columns), "order": the least-squares order of
    the L2 norm in dx/R, or None for one run}."""
    rows, profiles = [], []
    for run in runs:
        prm = read_params(run)
        h = float(prm.get("smoothing_length", "nan"))
        dx = float(prm.get("spacing", "nan"))
        g = drop_geometry(run, phase)
        # The arguments override what the run says (a drop the case does not describe).
        sigma_run = sigma if sigma is not None else g["sigma"]
        R = radius if radius is not None else g["radius"]
        c = g["centre"]
        if centre is not None:
            if len(centre) not in (g["dimension"], 3):
                raise PostError(f"--centre: expected {g['dimension']} comma-separated numbers, got {len(centre)}")
            c = np.array(centre) if len(centre) == 3 else point3(centre, g["dimension"])
        if sigma_run is None:
            raise PostError(f"{run}: no surface tension for phase '{g['phase']}' in params.yaml; give --sigma")
        if R is None or c is None:
            raise PostError(f"{run}/case.yaml: no circle or sphere of phase '{g['phase']}'; give --radius and --centre")
        print(f"{run}: drop '{g['phase']}', R = {R:g} m at ({', '.join(f'{v:g}' for v in c)}), "
              f"sigma = {sigma_run:g} N/m" + (" (from the run)" if sigma is None and radius is None else ""))
        m = pressure_jump(run, c, R, h, dx, fraction, g["domain_min"], g["domain_max"])
        theory = (2.0 if m["dim3"] else 1.0) * sigma_run / R
        # Thesis 6.2: L2 = sqrt(mean(((P_i - P_i,theory) / P_max)^2)) over the row through the
        # centre, P_theory the Young-Laplace step on the measured ambient level (the mean
        # exterior pressure, so a uniform drift of both phases is no error) and P_max its
        # maximum. The profile is time-averaged first: acoustic ringing is not the error of
        # the surface-tension model.
        x, prof = m["x"], m["pressure"]
        ambient = prof[np.abs(x) > R + 2 * h].mean() if np.any(np.abs(x) > R + 2 * h) else 0.0
        exact = np.where(np.abs(x) < R, ambient + theory, ambient)
        p_max = np.abs(exact).max()
        l2 = math.sqrt(np.mean(((prof - exact) / p_max) ** 2))
        rows.append([run, dx / R, m["jump"], theory, (m["jump"] - theory) / theory, l2, m["speed"],
                     m["times"][0], m["times"][-1]])
        profiles.append((dx / R, x / R, (prof - ambient), theory))
        print(f"{run}: dx/R {dx / R:.3g}  jump {m['jump']:.4g} Pa  theory {theory:.4g} Pa  "
              f"error {100 * (m['jump'] - theory) / theory:+.1f} %  L2 {l2:.3g}  max|u| {m['speed']:.3g} m/s  "
              f"(averaged over t = {m['times'][0]:.4g}-{m['times'][-1]:.4g} s)")
    order = None
    if len(rows) > 1:
        r = np.array([row[1] for row in rows])
        e = np.array([row[5] for row in rows])
        order = np.polyfit(np.log(r), np.log(e), 1)[0]
        print(f"L2 convergence order (least-squares slope over dx/R {r.min():g}-{r.max():g}): {order:.2f}")
    d = out_dir(output, runs[0])
    header = ["run", "dx_over_R", "jump_Pa", "young_laplace_Pa", "relative_error", "L2_norm", "max_speed_m_s",
              "average_from_s", "average_to_s"]
    write_csv(os.path.join(d, "laplace.csv"), header, rows)
    write_text(os.path.join(d, "laplace_profiles.csv"), "dx_over_R,x_over_R,pressure_minus_ambient_Pa\n" + "".join(
        f"{ratio:g},{a:.6g},{b:.6g}\n" for ratio, xr, pr, _ in profiles for a, b in zip(xr, pr)))
    title = ", ".join(dict.fromkeys(case_name(run) for run in runs)) + ": Young-Laplace pressure jump"
    plots.laplace(profiles, rows, title, os.path.join(d, "laplace.png"))
    return {"rows": [dict(zip(header, r)) for r in rows], "order": None if order is None else float(order)}


def profile(run, at, line="z", field="pressure", time=None, width=0.5, hydrostatic=None, erfc=False, output=None):
    """A field (pressure, density, speed, temperature) along a line through the domain at
    `at` (the other coordinates, comma-separated), at `time` (default the last output), with the
    hydrostatic line (`hydrostatic`: a surface height, or "case") or the half-space erfc
    solution (`erfc`) beside it. Writes profile_FIELD_LINE.csv and .png; returns the rows
    (coordinate, value[, reference])."""
    snaps = snapshots(run)
    t, path = min(snaps, key=lambda s: abs(s[0] - time)) if time is not None else snaps[-1]
    p = read_vtu(path)
    axis = "xyz".index(line)
    others = [a for a in range(3) if a != axis and (a != 1 or np.ptp(p["x"][:, 1]) > 0)]  # 2-D: x-z
    prm = read_params(run)
    h = float(prm.get("smoothing_length", "0.01"))
    sel = p["kind"] == 0
    at_values = [float(v) for v in at.split(",")]
    for k, a in enumerate(others[: len(at_values)]):
        sel &= np.abs(p["x"][:, a] - at_values[k]) < width * h
    if not sel.any():
        raise PostError(f"{path}: no fluid particles within {width} h of the line {line} at {at}")
    s = p["x"][sel, axis]
    order = np.argsort(s)
    if field not in p and field != "speed":
        raise PostError(f"{path}: no point array '{field}' (a thermal run writes the temperature)")
    values = p[field][sel][order] if field != "speed" else np.linalg.norm(p["velocity"][sel], axis=1)[order]
    d = out_dir(output, run)
    z = s[order]
    reference = None  # the curve drawn beside the profile (erfc or hydrostatic)
    header = [line + "_m", field + ("_C" if field == "temperature" else "")]
    if erfc and field != "temperature":
        raise PostError("--erfc is the temperature's reference: use it with --field temperature")
    if erfc and hydrostatic is not None:
        raise PostError("--erfc and --hydrostatic draw different references: give one")
    if erfc:
        # The half-space from the held face: the reference and its L2 error in the jump.
        c = conduction_setting(run, line)
        if t <= 0:
            raise PostError(f"{path}: the erfc reference needs t > 0 (this snapshot is at t = {t:g} s)")
        depth = c["direction"] * (z - c["face"])
        reference = c["T0"] + (c["T_wall"] - c["T0"]) * np.array(
            [math.erfc(d / (2.0 * math.sqrt(c["alpha"] * t))) for d in depth])
        header.append("erfc_C")
        l2 = math.sqrt(np.mean((values - reference) ** 2)) / abs(c["T_wall"] - c["T0"])
        print(f"{run}: erfc reference Tw {c['T_wall']:g} C, T0 {c['T0']:g} C, alpha {c['alpha']:.4g} m^2/s "
              f"({c['phase']}), from the face at {c['face']:g} m; L2 error {100 * l2:.3g} % of the jump")
    if hydrostatic is not None and not erfc:
        # rho0 (the walls' phase) and |g| from the run; H from the command line, or the
        # case's hydrostatic_surface when --hydrostatic is given without a value.
        setting = hydrostatic_setting(run, need_surface=hydrostatic == "case")
        H = setting["surface"] if hydrostatic == "case" else hydrostatic
        reference = setting["rho0"] * setting["g"] * np.clip(H - z, 0, None)
        header.append("hydrostatic_Pa")
        print(f"{run}: hydrostatic line rho0 {setting['rho0']:g} kg/m^3, |g| {setting['g']:g} m/s^2, H {H:g} m")
    rows = [[a, b] + ([c] if reference is not None else []) for a, b, c in
            zip(z, values, reference if reference is not None else z)]
    write_csv(os.path.join(d, f"profile_{field}_{line}.csv"), header, rows)
    plots.profile(z, values, t, reference, line, field,
                  "T0 + (Tw - T0) erfc(s / 2 sqrt(alpha t))" if erfc else "rho0 g (H - z)",
                  f"{case_name(run)}: {field} along {line} at {at}",
                  os.path.join(d, f"profile_{field}_{line}.png"))
    print(f"profile of {field} along {line} at {at}: {len(rows)} particles, t = {t:.4g} s")
    return rows


def front(run, data, output=None):
    """The dam-break front (the mean x of the three foremost fluid particles) against the
    measured front in the CSV `data` (time_s, front_x_m). Writes front.csv and front.png;
    returns the largest difference (m) up to the run's end."""
    times, fronts = [], []
    for t, path in snapshots(run):
        p = read_vtu(path)
        x = np.sort(p["x"][p["kind"] == 0, 0])
        times.append(t)
        fronts.append(x[-3:].mean())
    measured = np.loadtxt(data, delimiter=",", skiprows=1, ndmin=2)
    d = out_dir(output, run)
    ours = np.interp(measured[:, 0], times, fronts)
    write_csv(os.path.join(d, "front.csv"), ["time_s", "front_m", "experiment_m"],
              [[a, b, c] for a, b, c in zip(measured[:, 0], ours, measured[:, 1])])
    plots.front(times, fronts, measured, os.path.basename(data), f"{case_name(run)}: dam-break front",
                os.path.join(d, "front.png"))
    mask = measured[:, 0] <= times[-1]
    worst = float(np.abs(ours[mask] - measured[mask, 1]).max())
    print(f"largest front difference {worst:.3f} m up to t = {times[-1]:.3g} s")
    return worst


def film(run, phases="1,2", output=None):
    """Two growing bubbles (phase ids `phases`, "A,B"): the melt film on their line of centres,
    the time they touch and whether they merged. Writes film.csv and film.png; returns
    (contact time or nan, merged)."""
    a_phase, b_phase = (int(v) for v in phases.split(","))
    dx = float(read_params(run)["spacing"])
    rows = []
    for t, path in snapshots(run):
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
    d = out_dir(output, run)
    write_csv(os.path.join(d, "film.csv"), ["time_s", "gap_mm", "melt_particles_in_film"], rows)
    t = np.array([r[0] for r in rows])
    count = np.array([r[2] for r in rows])
    contact = next((r[0] for r in rows if r[2] == 0), None)
    plots.film(t, [r[1] for r in rows], count, f"{case_name(run)}: melt film between the bubbles",
               os.path.join(d, "film.png"))
    if contact is None:
        print(f"the melt film holds: {count[-1]} particles on the line of centres at t = {t[-1]:.3g} s")
        return None, False
    merged = bool((count[t >= contact] == 0).all())
    verdict = ("they merge: no melt returns between them" if merged
               else "the film re-forms after contact (the interface holds)")
    print(f"the bubbles touch at t = {contact:.3g} s (film drained); {verdict} up to t = {t[-1]:.3g} s")
    return contact, merged


def decay(run, re=100.0, output=None):
    """Taylor-Green kinetic-energy decay (diagnostics.csv) against exp(-16 pi^2 t / Re): the
    fitted velocity decay rate. Writes decay.csv and decay.png; returns (rate, 8 pi^2 / re)."""
    path = os.path.join(run, "diagnostics.csv")
    if not os.path.exists(path):
        raise PostError(f"{path}: no diagnostics.csv (is {run} a run directory that has run?)")
    diag = Table(path)
    t, ke = diag["time"], diag["kinetic_energy"]
    if len(t) < 3 or ke[0] <= 0:
        raise PostError(f"{path}: needs at least three rows and a moving initial state")
    theory = 8.0 * math.pi ** 2 / re
    rate = -np.polyfit(t, 0.5 * np.log(ke), 1)[0]
    d = out_dir(output, run)
    write_csv(os.path.join(d, "decay.csv"), ["time_s", "ke_over_ke0", "theory"],
              [[a, b, math.exp(-2 * theory * a)] for a, b in zip(t, ke / ke[0])])
    plots.decay(t, ke / ke[0], rate, theory, re, f"{case_name(run)}: kinetic-energy decay",
                os.path.join(d, "decay.png"))
    print(f"velocity decay rate {rate:.4f} 1/s, theory 8 pi^2 / Re = {theory:.4f} ({100 * (rate / theory - 1):+.2f} %)")
    return rate, theory


def slice_images(run, plane="y=0", times=None, field="phase", output=None):
    """Particle images of the slice `plane` ("y=0.023") at `times` (comma-separated,
    default the last output), coloured by phase (with the phase names) or a field. Writes
    slice.png and returns its path."""
    axis_name, _, value = plane.partition("=")
    axis = "xyz".index(axis_name)
    value = float(value)
    prm = read_params(run)
    h = float(prm.get("smoothing_length", "0.01"))
    snaps = snapshots(run)
    wanted = [float(t) for t in times.split(",")] if times else [s[0] for s in snaps[-1:]]
    chosen = [min(snaps, key=lambda s: abs(s[0] - t)) for t in wanted]
    in_plane = [a for a in range(3) if a != axis]
    d = out_dir(output, run)
    names = phase_names(run)
    frames = []
    for t, path in chosen:
        p = read_vtu(path)
        sel = np.abs(p["x"][:, axis] - value) < 0.5 * h if np.ptp(p["x"][:, axis]) > 0 else np.ones(len(p["kind"]), bool)
        x, y = p["x"][sel, in_plane[0]], p["x"][sel, in_plane[1]]
        if field == "phase":
            wall = p["kind"][sel] > 0
            groups = [("walls", wall)]
            for phase in sorted(set(p["phase"][sel][~wall].tolist())):
                groups.append((names.get(int(phase), f"phase {int(phase)}"), ~wall & (p["phase"][sel] == phase)))
            frames.append((t, x, y, groups))
        else:
            frames.append((t, x, y, p[field][sel]))
    plots.slices(frames, field, ("xyz"[in_plane[0]], "xyz"[in_plane[1]]),
                 f"{case_name(run)}: {field}, plane {plane} m", os.path.join(d, "slice.png"))
    print(f"slice {plane} at t = {', '.join(f'{t:.3g}' for t, _ in chosen)} s -> {os.path.join(d, 'slice.png')}")
    return os.path.join(d, "slice.png")


def orifice(run, phase=None, plate=None, dp=None, orifice_radius=None, rho=None, sigma=None, output=None):
    """A bubble at a submerged orifice: the gas volume above the plate, its height and
    hemisphere radius over time, and with `dp` (the gas overpressure, Pa) the Rayleigh-Plesset
    hemisphere and growth speed. The gas phase, liquid density, sigma and orifice radius come
    from the run unless given. Writes orifice.csv and orifice.png; returns one dict per output
    (the CSV's columns)."""
    prm = read_params(run)
    dx = float(prm.get("spacing", "nan"))
    setting = orifice_setting(run, phase)
    # The command line overrides what the run says.
    rho = setting["rho"] if rho is None else rho
    sigma = setting["sigma"] if sigma is None else sigma
    orifice_radius = setting["orifice_radius"] if orifice_radius is None else orifice_radius
    if dp is not None and None in (rho, sigma, orifice_radius):
        raise PostError(f"{run}: the Rayleigh-Plesset curve needs the liquid's rho0, sigma and the orifice radius; "
                        "the run does not hold them all: give --rho, --sigma, --orifice-radius")
    gas_id = setting["gas_id"]
    print(f"{run}: gas '{setting['gas']}'" + (f" under '{setting['liquid']}' (rho0 {rho:g} kg/m^3, "
          f"sigma {sigma:g} N/m)" if setting["liquid"] else "") +
          (f", orifice radius {1e3 * orifice_radius:g} mm" if orifice_radius else ""))
    snaps = snapshots(run)
    if not snaps:
        raise PostError(f"{run}: no snapshots in output/")
    top = plate_top(read_vtu(snaps[0][1]), dx) if plate is None else plate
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
        if dp is not None and before[6] > orifice_radius:
            now[8] = (now[6] - before[6]) / (now[0] - before[0])
            now[9] = rayleigh_plesset_speed(orifice_radius, dp, rho, sigma, 0.5 * (now[6] + before[6]))
    d = out_dir(output, run)
    header = ["time_s", "gas_particles_above", "gas_volume_m3", "height_m", "centroid_height_m",
              "sphere_equivalent_radius_m", "hemisphere_equivalent_radius_m", "max_gas_speed_m_s",
              "growth_speed_m_s", "rayleigh_plesset_speed_m_s"]
    write_csv(os.path.join(d, "orifice.csv"), header, rows)
    a = np.array(rows)
    rayleigh = None
    if dp is not None:
        fine = np.linspace(0, a[:, 0].max(), 200)
        rayleigh = (fine, rayleigh_hemisphere(orifice_radius, dp, rho, sigma, fine),
                    f"Rayleigh-Plesset hemisphere, dp = {dp / 1e3:.0f} kPa")
    plots.orifice(a, rayleigh, f"{case_name(run)}: bubble at a submerged orifice, dx = {1e3 * dx:g} mm "
                  f"(plate top z = {1e3 * top:.1f} mm)", os.path.join(d, "orifice.png"))
    for r in rows:
        line = (f"t = {1e3 * r[0]:7.3f} ms  gas above {r[1]:6d}  V {1e6 * r[2]:8.3f} cm^3  height {1e3 * r[3]:6.2f} mm  "
                f"R_hemi {1e3 * r[6]:6.2f} mm  max gas speed {r[7]:7.1f} m/s")
        if not math.isnan(r[8]):
            line += f"  dR/dt {r[8]:6.2f} m/s (Rayleigh-Plesset at equal radius: {r[9]:.2f}, {100 * (r[8] / r[9] - 1):+.0f} %)"
        print(line)
    return [dict(zip(header, r)) for r in rows]


def radius(run, analytic=None, output=None):
    """The tracked bubble's interface and volume radii (bubble.csv) against an analytic CSV
    (`analytic`, from intusph-analytic patel), and the time-step history. Writes radius.csv,
    radius.png and time_step.png; returns the rows (time, interface radius, volume radius[,
    analytic radius])."""
    path = os.path.join(run, "bubble.csv")
    if not os.path.exists(path):
        raise PostError(f"{path}: not found (the case needs track_bubble)")
    data = Table(path)
    t = data["time"]
    d = out_dir(output, run)
    r_interface, r_volume = data["radius_interface"], data["radius_volume"]
    rows = [[a, b, c] for a, b, c in zip(t, r_interface, r_volume)]
    header = ["time_s", "radius_interface_m", "radius_volume_m"]
    ref = None
    if analytic:
        ref = analytic_array(analytic)
        theory = np.interp(t, ref[:, 0], ref[:, 1])
        rows = [r + [th] for r, th in zip(rows, theory)]
        header.append("radius_analytic_m")
    plots.radius(t, r_interface, r_volume, ref, f"{case_name(run)}: bubble radius and growth rate",
                 os.path.join(d, "radius.png"))
    write_csv(os.path.join(d, "radius.csv"), header, rows)
    diag = Table(os.path.join(run, "diagnostics.csv"))
    plots.time_step(diag["time"], diag["dt"], f"{case_name(run)}: time step", os.path.join(d, "time_step.png"))
    print(f"bubble radius at t = {t[-1]:.4g} s: interface {1e3 * rows[-1][1]:.4f} mm, volume {1e3 * rows[-1][2]:.4f} mm")
    return rows


def analytic_plot(csv_path, columns=None, output=None):
    """The figure of a CSV written by intusph-analytic, chosen by the command that wrote it
    (its provenance line), optionally of `columns` only. Writes FILE.png beside the CSV (or into
    `output`) and returns its path."""
    """Figures for intusph-analytic CSV: the thesis's Chapter 3-4 figure types by command."""
    info = analytic_header(csv_path)
    rows = analytic_rows(csv_path)
    if not rows:
        raise PostError(f"{csv_path}: no data rows")
    header = list(rows[0].keys())
    d = output or os.path.dirname(os.path.abspath(csv_path))
    os.makedirs(d, exist_ok=True)
    image = os.path.join(d, os.path.splitext(os.path.basename(csv_path))[0] + ".png")
    columns = columns.split(",") if columns else None
    try:
        analytic_figures.figure(info, rows, columns, image)
    except KeyError as e:
        raise PostError(f"{csv_path}: no column '{e.args[0]}' (columns: {', '.join(header)})")
    print(f"{csv_path} -> {image}")
    return image


def merge(run):
    """A distributed run's snapshots (.pvtu over output/pieces/) rewritten in the one-process
    layout: one PART_nnnn.vtu per snapshot, rows in id order, and particles.pvd listing them.
    The pieces stay; a run already in that layout is left as it is. Holds the run's lock."""
    with run_lock(run, "intusph-post merge"):
        return _merge(run)


def run_lock(run, tool):
    """The run directory's lock (RUNDIR/.intusph-lock, flock), as intusph-sph and intusph-gen
    take it: a context manager; a second writer gets PostError naming the holder."""
    import contextlib
    import fcntl

    @contextlib.contextmanager
    def held():
        try:
            f = open(os.path.join(run, ".intusph-lock"), "a+")
        except OSError:  # not a folder, or read-only: the write itself will say so
            yield
            return
        try:
            try:
                fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                f.seek(0)
                who = f.read().strip()[:80] or "another process"
                raise PostError(f"{run}: in use by {who}, which is writing into it; wait until it ends")
            f.seek(0)
            f.truncate()
            f.write(f"{tool} (pid {os.getpid()})\n")
            f.flush()
            yield
        finally:
            f.close()
    return held()


def _merge(run):
    import xml.etree.ElementTree as ET
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    entries = snapshots(run)
    if not any(path.endswith(".pvtu") for _, path in entries):
        print(f"{run}: every snapshot is one .vtu already; nothing to merge")
        return len(entries)
    # Every piece is checked before anything is written: a piece copied under another
    # snapshot's name (its TimeValue is that snapshot's) or a particle in two pieces stops the
    # merge with one line, and the run is left as it was.
    output = os.path.realpath(os.path.join(run, "output"))
    for time, path in entries:
        inside = os.path.commonpath([output, os.path.realpath(path)]) == output
        if not path.endswith((".vtu", ".pvtu")) or not inside or not os.path.isfile(path):
            shown = _echoed(os.path.relpath(path, output))
            raise PostError(f"{output}/particles.pvd: lists '{shown}', which is not a snapshot file in output/; "
                            "nothing merged")
        if not path.endswith(".pvtu"):
            continue
        pieces = _check_particle_file(path)  # each inside the snapshot's folder, headers sound
        # Every piece of this snapshot on disk is listed: a piece left out of the .pvtu
        # would be particles silently lost from the merged snapshot.
        stem = os.path.basename(path)[: -len(".pvtu")]
        on_disk = {os.path.realpath(f) for f in glob.glob(os.path.join(os.path.dirname(path), "pieces", glob.escape(stem) + "_r*.vtu"))}
        if on_disk - set(pieces):
            left = sorted(os.path.basename(f) for f in on_disk - set(pieces))
            raise PostError(f"{path}: lists {len(set(pieces) & on_disk)} of the {len(on_disk)} pieces of this snapshot "
                            f"in pieces/ ({_echoed(left[0])} is not listed); nothing merged")
        seen = 0
        for piece in pieces:
            values = read_grid(piece).GetFieldData().GetArray("TimeValue")
            if values is not None and values.GetNumberOfTuples() != 1:
                raise PostError(f"{piece}: its TimeValue holds {values.GetNumberOfTuples()} values, not one; nothing merged")
            if values is not None and abs(values.GetValue(0) - time) > 1e-12 * max(1.0, abs(time)):
                raise PostError(f"{piece}: a piece of the snapshot at t = {time!r} s holds t = {values.GetValue(0)!r} s "
                                "(a piece of another snapshot?); nothing merged")
            seen += 1
        ids = read_grid(path).GetPointData().GetArray("id")
        if ids is not None:
            ids = vtk_to_numpy(ids)
            if len(np.unique(ids)) != len(ids):
                raise PostError(f"{path}: {len(ids) - len(np.unique(ids))} particle ids appear in more than one of its "
                                f"{seen} pieces; nothing merged")
    merged = []
    for time, path in entries:
        if not path.endswith(".pvtu"):
            merged.append((time, os.path.relpath(path, output)))
            continue
        grid = read_grid(path)
        n = grid.GetNumberOfPoints()
        data = grid.GetPointData()
        ids = data.GetArray("id")
        order = vtk_to_numpy(ids).argsort(kind="stable") if ids is not None else np.arange(n)
        out = vtk.vtkUnstructuredGrid()
        points = vtk.vtkPoints()
        points.SetData(numpy_to_vtk(vtk_to_numpy(grid.GetPoints().GetData())[order].copy(), deep=1))
        out.SetPoints(points)
        cells = vtk.vtkCellArray()
        offsets = numpy_to_vtk(np.arange(n + 1, dtype=np.int64), deep=1, array_type=vtk.VTK_TYPE_INT64)
        connectivity = numpy_to_vtk(np.arange(n, dtype=np.int64), deep=1, array_type=vtk.VTK_TYPE_INT64)
        cells.SetData(offsets, connectivity)
        out.SetCells(vtk.VTK_VERTEX, cells)
        for k in range(data.GetNumberOfArrays()):
            array = data.GetArray(k)
            values = vtk_to_numpy(array)[order].copy()
            copy = numpy_to_vtk(values, deep=1, array_type=array.GetDataType())
            copy.SetName(array.GetName())
            out.GetPointData().AddArray(copy)
        name = os.path.basename(path)[: -len(".pvtu")] + ".vtu"
        target = os.path.join(run, "output", name)
        writer = vtk.vtkXMLUnstructuredGridWriter()
        writer.SetFileName(target + ".part")
        writer.SetInputData(out)
        writer.SetDataModeToAppended()
        writer.EncodeAppendedDataOff()
        writer.SetCompressorTypeToZLib()
        writer.SetHeaderTypeToUInt64()
        if writer.Write() != 1:
            raise PostError(f"{target}: write failed")
        os.replace(target + ".part", target)
        merged.append((time, name))
    pvd = os.path.join(run, "output", "particles.pvd")
    root = ET.Element("VTKFile", type="Collection", version="0.1", byte_order="LittleEndian")
    collection = ET.SubElement(root, "Collection")
    for time, name in merged:
        ET.SubElement(collection, "DataSet", timestep=repr(time), group="", part="0", file=name)
    ET.ElementTree(root).write(pvd + ".part", xml_declaration=True)
    os.replace(pvd + ".part", pvd)
    print(f"{run}: {len(merged)} snapshots written as output/PART_nnnn.vtu; particles.pvd lists them")
    return len(merged)


def expansion(run, bin_dir=None, no_analytic=False, output=None):
    """A coating run's expansion ratio E(t) (diagnostics.csv) against intusph-analytic's
    cells on the run's own inputs (heating rate, nuclei, melt tables, density, molar mass,
    sigma, dimension; both shell factors, unless `no_analytic`), with the bubble count and
    sizes over time and the layer at four times. `bin_dir` holds intusph-analytic (default:
    this toolkit's). Writes expansion.csv, expansion.png and expansion_snapshots.png; returns
    the rows as dicts (the CSV's columns)."""
    import subprocess
    import tempfile
    from .runs import load_yaml
    if bin_dir is None:
        from .cli import toolkit_layout
        bin_dir = toolkit_layout()[0]
    diag_path = os.path.join(run, "diagnostics.csv")
    if not os.path.exists(diag_path):
        raise PostError(f"{diag_path}: not found (not a run directory?)")
    diag = Table(diag_path)  # (a run still going may have half a row at the end: left out)
    if "expansion_ratio" not in diag:
        raise PostError(f"{diag_path}: no expansion_ratio column (the case needs bubble_gas)")
    t, E = diag["time"], diag["expansion_ratio"]
    prm = load_yaml(os.path.join(run, "params.yaml"))
    case = load_yaml(os.path.join(run, "case.yaml"))
    dim = int(prm["dimension"])
    thermal = prm.get("thermal") or {}
    walls = thermal.get("walls") or []
    wall = walls[0] if isinstance(walls, list) and walls else walls
    rate = float(wall.get("rate", 0)) if isinstance(wall, dict) and wall.get("type") == "rate" else 0.0
    T0 = float(thermal.get("initial_temperature", 20.0))
    coating = case.get("coating") or {}
    events = np.genfromtxt(os.path.join(run, "bubble_events.csv"), delimiter=",", names=True,
                           dtype=None, encoding=None, invalid_raise=False)
    kinds = np.atleast_1d(events["event"])
    nuclei = int((kinds == "nucleated").sum())
    width = 1.0
    lo, hi = prm["domain"]["min"], prm["domain"]["max"]
    for a in range(dim - 1):
        width *= float(hi[a]) - float(lo[a])
    dft = float(coating.get("dft", 0))
    radius = float((coating.get("nucleation") or {}).get("radius", 0))
    rows_ref = {}
    note = ""
    if rate > 0 and dft > 0 and nuclei > 0 and not no_analytic:
        density = nuclei / (width * dft)
        melt = prm["phases"][0]
        gas = prm["bubble_gas"]
        # intusph-analytic writes a row every 10 C: one row beyond the run's last temperature
        T_end = 10.0 * math.ceil((T0 + rate * t[-1] / 60.0) / 10.0 + 1.0)
        with tempfile.TemporaryDirectory() as tmp:
            coating_yaml = os.path.join(tmp, "coating.yaml")
            with open(coating_yaml, "w") as f:
                f.write(f"density: {melt['rho0']}\ngas_molar_mass: {gas['molar_mass']}\n"
                        f"gas_retained: {gas['gas_retained']}\nambient_pressure: {gas['ambient_pressure']}\n")
            sigma_csv = os.path.join(tmp, "sigma.csv")
            with open(sigma_csv, "w") as f:
                f.write(f"temperature_C,surface_tension_N_per_m\n20,{gas['sigma']}\n1000,{gas['sigma']}\n")
            command = [os.path.join(bin_dir, "intusph-analytic"), "expansion", "--heating-rate", str(rate),
                       "--T-end", f"{max(T_end, 21.0):.6g}", "--dimension", str(dim),
                       "--nucleation-density", f"{density:.9g}", "--R0", str(radius),
                       "--coating", coating_yaml, "--surface-tension", sigma_csv]
            visc = melt.get("viscosity", {}).get("eta_table")
            if visc:
                command += ["--viscosity", os.path.join(run, visc)]
            if gas.get("tga_table"):
                command += ["--tga", os.path.join(run, gas["tga_table"])]
            for shell in ("reciprocal", "printed"):
                try:
                    out = subprocess.run(command + ["--shell-factor", shell], capture_output=True, text=True)
                except OSError as e:
                    raise PostError(f"{command[0]}: cannot run ({e.strerror}); give --bin or --no-analytic")
                if out.returncode != 0:
                    raise PostError(f"intusph-analytic expansion failed: {out.stderr.strip().splitlines()[-1]}")
                data = analytic_array(out.stdout.splitlines())
                # The analytic heating starts at 20 C, the run at T0: the same temperature is
                # the same state, and E is taken relative to the cells at T0 (where the run's
                # nuclei start at the ambient pressure).
                ta = data[:, 1] - (T0 - 20.0) * 60.0 / rate
                rows_ref[shell] = (ta, data[:, 2] / np.interp(0.0, ta, data[:, 2]))
        note = f"{nuclei} nuclei, {density:.3g} per m^{dim}, R0 {radius:g} m, {rate:g} C/min from {T0:g} C"
    d = out_dir(output, run)
    header = ["time_s", "temperature_C", "expansion_ratio"]
    rows = [[a, T0 + rate * a / 60.0, b] for a, b in zip(t, E)]
    for shell, (ta, Ea) in rows_ref.items():
        header.append(f"analytic_{shell}")
        for r in rows:
            r.append(float(np.interp(r[0], ta, Ea)))
    write_csv(os.path.join(d, "expansion.csv"), header, rows)
    b = np.genfromtxt(os.path.join(run, "bubbles.csv"), delimiter=",", names=True, skip_header=1,
                      dtype=None, encoding=None, invalid_raise=False)
    bt = np.atleast_1d(b["time_s"]) if b.size else np.array([])
    br = np.atleast_1d(b["equivalent_radius_m"]) if b.size else np.array([])
    plots.coating_expansion(t, E, rows_ref, bt, br, f"{case_name(run)}: expansion ({note})" if note
                            else f"{case_name(run)}: expansion", os.path.join(d, "expansion.png"))
    # The layer at four times: the melt (coloured by its conversion to gas) and the voids.
    try:
        snaps = snapshots(run)
    except PostError:
        snaps = []
    if snaps:
        picks = sorted({min(range(len(snaps)), key=lambda k: abs(snaps[k][0] - f * snaps[-1][0]))
                        for f in (0.0, 1 / 3, 2 / 3, 1.0)})
        frames = []
        for k in picks:
            time, path = snaps[k]
            p = read_vtu(path)
            field = "conversion" if "conversion" in p else ("temperature" if "temperature" in p else "pressure")
            frames.append((time, p["x"], p["kind"], p[field], field))
        plots.coating_snapshots(frames, float(prm["spacing"]), f"{case_name(run)}: the layer",
                                os.path.join(d, "expansion_snapshots.png"))
    text = f"expansion ratio {E[-1]:.3g} at t = {t[-1]:.4g} s (largest {E.max():.3g})"
    for shell, (ta, Ea) in rows_ref.items():
        text += f"; analytic {shell} {float(np.interp(t[-1], ta, Ea)):.3g}"
    print(text)
    return [dict(zip(header, r)) for r in rows]
