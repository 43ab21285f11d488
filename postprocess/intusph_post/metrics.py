"""Validation metrics as pure functions of runs and numbers (pressure jump, plate height,
Rayleigh-Plesset growth, hydrostatic error), shared by the subcommands and the report, and
checked by tests/test_post.py against independent readings."""
import math

import numpy as np

from .runs import PostError, hydrostatic_setting, read_vtu, snapshots


def inactive_rows(deactivated, order, name):
    """Rows shown inactive in snapshot `name`: deactivated in or before it."""
    k = order.index(name) if name in order else len(order)
    return {row for row, where in deactivated if where in order and order.index(where) <= k}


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


def hydrostatic_layer_error(run, t_from):
    """Worst time-averaged layer error against rho0 g (H - z), away from floor and surface by
    2h, as a fraction of rho0 g H. rho0 (the walls' phase), the magnitude of g, h, the floor (the domain's
    lower z) and the surface H (the fluid region's hydrostatic_surface in the run's case.yaml)
    are read from the run."""
    setting = hydrostatic_setting(run)
    rho0, g, h, floor, H = (setting[k] for k in ("rho0", "g", "h", "floor", "surface"))
    lo, hi, layers = floor + 2 * h, H - 2 * h, 8
    total, count = np.zeros(layers), np.zeros(layers)
    for t, path in snapshots(run):
        if t < t_from:
            continue
        p = read_vtu(path)
        z = p["x"][:, 2]
        sel = (p["kind"] == 0) & (z > lo) & (z < hi)
        k = np.minimum(layers - 1, ((z[sel] - lo) / (hi - lo) * layers).astype(int))
        err = p["pressure"][sel] - rho0 * g * (H - z[sel])
        np.add.at(total, k, err)
        np.add.at(count, k, 1)
    return float(np.max(np.abs(total / count)) / (rho0 * g * (H - floor)))


def chapter3_tables():
    """Tables 3.1-3.5 as (heating key, title, validation table?) in the reconstruction's
    default split: trained on slow, ISO 834 and cone 50, validated on fast and cone 65."""
    return [("slow", "Table 3.1, slow furnace", False), ("iso834", "Table 3.2, ISO 834 furnace", False),
            ("fast", "Table 3.3, fast furnace", True), ("cone50", "Table 3.4, cone 50 kW/m^2", False),
            ("cone65", "Table 3.5, cone 65 kW/m^2", True)]


def chapter3_scores(rows):
    """Mean absolute percentage errors of one table's rows (intusph-analytic tables CSV):
    ours and the thesis's against measured, and ours against the thesis's column."""
    def mape(predicted, reference):
        return 100.0 * float(np.mean([abs(float(r[predicted]) / float(r[reference]) - 1) for r in rows]))
    return dict(ours_measured=mape("ours_E", "measured_E"), thesis_measured=mape("thesis_E", "measured_E"),
                ours_thesis=mape("ours_E", "thesis_E"))


def drop_deformation(p, phase=1):
    """The quadrupole (I_xx - I_zz) / (I_xx + I_zz) of one phase's particles about their
    centroid, in the x-z plane: (a^2 - b^2) / (a^2 + b^2) for an ellipse of semi-axes a, b."""
    sel = (p["phase"] == phase) & (p["kind"] == 0)
    x, z = p["x"][sel, 0], p["x"][sel, 2]
    ixx, izz = np.mean((x - x.mean()) ** 2), np.mean((z - z.mean()) ** 2)
    return float((ixx - izz) / (ixx + izz))


def deformation_decay_rate(times, deformations):
    """The decay rate (1/s) of a deformation, fitted as exp(-rate t) by least squares on its log."""
    return float(-np.polyfit(np.asarray(times, float), np.log(np.asarray(deformations, float)), 1)[0])


def dft_trends(rows):
    """Per heating table of an intusph-analytic tables CSV: the least-squares slope of the
    expansion ratio against the DFT, ours and the thesis's column ({heating: (ours, thesis)})."""
    out = {}
    for heating in dict.fromkeys(r["heating"] for r in rows):
        sel = [r for r in rows if r["heating"] == heating]
        dft = np.array([float(r["dft_mm"]) for r in sel])
        if len(sel) < 2 or np.ptp(dft) == 0:
            continue
        out[heating] = tuple(float(np.polyfit(dft, [float(r[k]) for r in sel], 1)[0]) for k in ("ours_E", "thesis_E"))
    return out
